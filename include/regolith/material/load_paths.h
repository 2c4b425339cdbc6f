// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <regolith/material/constitutive_model.h>

#include <ostream>
#include <string>
#include <vector>

namespace regolith::material
{
  /// The prescribed paths of the material-point driver.
  enum class PathType
  {
    uniaxial_strain,
    isotropic_compression,
    simple_shear,
    hugoniot
  };

  /// Settings of a path (subsection "Material point"), SI units.
  struct PathSettings
  {
    PathType     type             = PathType::uniaxial_strain;
    double       strain_rate      = 1e3; ///< 1/s
    double       maximum_strain   = 0.3; ///< 1 - rho0/rho, or shear gamma
    double       maximum_pressure = 0.;  ///< Pa; 0: no limit
    bool         release          = false;
    unsigned int n_steps          = 1000;
    double       confining_strain = 0.01; ///< simple shear pre-compression
    double       minimum_velocity = 100.; ///< Hugoniot, m/s
    double       maximum_velocity = 5000.;
    unsigned int n_points         = 50;
    bool         shock_velocity   = false; ///< velocities are U_s, not u_p
  };

  /// One row of the output.
  struct PathSample
  {
    double        time   = 0.; ///< s
    double        strain = 0.; ///< 1 - rho0/rho, or gamma in simple shear
    PointState    state;
    PointResponse response;
    double        work              = 0.; ///< stress work, J/kg
    double        particle_velocity = 0.; ///< Hugoniot only, m/s
    double        shock_velocity    = 0.; ///< Hugoniot only, m/s
  };

  /// Declares the path entries in the current subsection.
  void
  declare_path_parameters(dealii::ParameterHandler &prm);

  /// Reads them; @p path names the subsection in error messages.
  PathSettings
  parse_path_parameters(dealii::ParameterHandler &prm, const std::string &path);

  /**
   * Runs the path from @p initial: uniaxial strain (x) or isotropic
   * compression at a constant rate of 1 - rho0/rho up to the maximum strain
   * or pressure, optionally released until the normal stress (uniaxial) or
   * the pressure (isotropic) vanishes or the strain returns to 0; simple
   * shear v_x = gamma_dot y after an isotropic pre-compression; or the
   * Hugoniot for a range of particle (or shock) velocities.
   */
  std::vector<PathSample>
  run_path(const PathSettings      &settings,
           const ConstitutiveModel &model,
           const PointState        &initial);

  /// Prints a few lines (6 significant digits) about a finished path.
  void
  print_summary(std::ostream                  &out,
                const std::string             &file,
                const std::vector<PathSample> &rows);
} // namespace regolith::material
