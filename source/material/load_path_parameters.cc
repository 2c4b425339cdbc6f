// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/material/load_paths.h>

namespace regolith::material
{
  void
  declare_path_parameters(dealii::ParameterHandler &prm)
  {
    using dealii::Patterns::Bool;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    using dealii::Patterns::Selection;
    prm.declare_entry("Path",
                      "uniaxial strain",
                      Selection("uniaxial strain|isotropic compression|"
                                "simple shear|Hugoniot"),
                      "Prescribed path: uniaxial strain (compression along "
                      "x, optional release), isotropic compression, simple "
                      "shear v_x = gamma_dot y after an isotropic "
                      "pre-compression, or the shock Hugoniot.");
    prm.declare_entry("Strain rate",
                      "1e3",
                      Double(0.),
                      "Rate of the strain 1 - rho0/rho (compression paths) "
                      "or of the shear gamma, 1/s, > 0.");
    prm.declare_entry("Maximum strain",
                      "0.3",
                      Double(0.),
                      "Final compression 1 - rho0/rho, in (0, 1), or final "
                      "shear gamma, > 0 (simple shear).");
    prm.declare_entry("Maximum pressure",
                      "0",
                      Double(0.),
                      "Stop loading when the pressure reaches this, Pa, >= "
                      "0; 0: no limit.");
    prm.declare_entry("Release",
                      "false",
                      Bool(),
                      "Compression paths: after loading, release at the "
                      "same rate until the normal stress (uniaxial) or the "
                      "pressure (isotropic) vanishes or the strain is 0.");
    prm.declare_entry("Number of steps",
                      "1000",
                      Integer(1),
                      "Steps of the loading (and of the release), >= 1.");
    prm.declare_entry("Confining strain",
                      "0.01",
                      Double(0.),
                      "Simple shear: isotropic pre-compression 1 - rho0/rho "
                      "applied first, in [0, 1).");
    prm.declare_entry("Minimum velocity",
                      "100",
                      Double(0.),
                      "Hugoniot: smallest particle (or shock) velocity, m/s, "
                      "> 0.");
    prm.declare_entry("Maximum velocity",
                      "5000",
                      Double(0.),
                      "Hugoniot: largest particle (or shock) velocity, m/s, "
                      ">= Minimum velocity.");
    prm.declare_entry("Number of Hugoniot points",
                      "50",
                      Integer(1),
                      "Hugoniot: number of equally spaced velocities, >= 1.");
    prm.declare_entry("Hugoniot velocity",
                      "particle velocity",
                      Selection("particle velocity|shock velocity"),
                      "Hugoniot: whether the velocities are particle or shock "
                      "velocities.");
  }


  PathSettings
  parse_path_parameters(dealii::ParameterHandler &prm, const std::string &path)
  {
    PathSettings      s;
    const std::string type = prm.get("Path");
    s.type             = type == "uniaxial strain" ? PathType::uniaxial_strain :
                         type == "isotropic compression" ? PathType::isotropic_compression :
                         type == "simple shear" ? PathType::simple_shear :
                                                  PathType::hugoniot;
    s.strain_rate      = prm.get_double("Strain rate");
    s.maximum_strain   = prm.get_double("Maximum strain");
    s.maximum_pressure = prm.get_double("Maximum pressure");
    s.release          = prm.get_bool("Release");
    s.n_steps          = prm.get_integer("Number of steps");
    s.confining_strain = prm.get_double("Confining strain");
    s.minimum_velocity = prm.get_double("Minimum velocity");
    s.maximum_velocity = prm.get_double("Maximum velocity");
    s.n_points         = prm.get_integer("Number of Hugoniot points");
    s.shock_velocity   = prm.get("Hugoniot velocity") == "shock velocity";
    check_input(s.strain_rate > 0., path + "/Strain rate", "must be > 0 1/s");
    check_input(s.maximum_strain > 0. &&
                  (s.type == PathType::simple_shear || s.maximum_strain < 1.),
                path + "/Maximum strain",
                "must be in (0, 1) (or > 0 for simple shear)");
    check_input(s.confining_strain >= 0. && s.confining_strain < 1.,
                path + "/Confining strain",
                "must be in [0, 1)");
    check_input(s.minimum_velocity > 0.,
                path + "/Minimum velocity",
                "must be > 0 m/s");
    check_input(s.maximum_velocity >= s.minimum_velocity,
                path + "/Maximum velocity",
                "must be >= Minimum velocity");
    return s;
  }
} // namespace regolith::material
