// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/material/epsilon_alpha.h>
#include <regolith/material/p_alpha.h>

namespace regolith::material
{
  namespace
  {
    void
    declare_porosity_and_strength(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Initial porosity",
                        "0.4",
                        dealii::Patterns::Double(0., 1.),
                        "phi0, dimensionless, [0, 1); alpha0 = 1/(1 - phi0).");
      prm.declare_entry("Shear modulus",
                        "0",
                        dealii::Patterns::Double(0.),
                        "Solid shear modulus G in Pa, >= 0; G/alpha is used "
                        "(0: no strength).");
      prm.declare_entry("Yield strength",
                        "0",
                        dealii::Patterns::Double(0.),
                        "Solid von Mises yield stress in Pa, >= 0; Y/alpha "
                        "is used.");
    }
  } // namespace


  void
  PAlphaParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    declare_porosity_and_strength(prm);
    prm.declare_entry("Elastic limit pressure",
                      "5e6",
                      dealii::Patterns::Double(0.),
                      "P_e in Pa, >= 0: compaction starts above it "
                      "(regolith: 1-10 MPa).");
    prm.declare_entry("Full compaction pressure",
                      "0.5e9",
                      dealii::Patterns::Double(0.),
                      "P_s in Pa, > P_e: alpha = 1 above it (weak rubble "
                      "0.1-1 GPa, rock several GPa).");
    prm.declare_entry("Crush curve exponent",
                      "2",
                      dealii::Patterns::Double(0.),
                      "n of alpha = 1 + (alpha_e - 1)((P_s - P)/(P_s - "
                      "P_e))^n, dimensionless, > 0.");
  }


  void
  PAlphaParameters::parse_parameters(dealii::ParameterHandler &prm,
                                     const std::string        &path)
  {
    initial_porosity         = prm.get_double("Initial porosity");
    shear_modulus            = prm.get_double("Shear modulus");
    yield_strength           = prm.get_double("Yield strength");
    elastic_limit_pressure   = prm.get_double("Elastic limit pressure");
    full_compaction_pressure = prm.get_double("Full compaction pressure");
    exponent                 = prm.get_double("Crush curve exponent");
    check_input(initial_porosity >= 0. && initial_porosity < 1.,
                path + "/Initial porosity",
                "must be in [0, 1)");
    check_input(full_compaction_pressure > elastic_limit_pressure,
                path + "/Full compaction pressure",
                "must be > Elastic limit pressure");
    check_input(exponent > 0., path + "/Crush curve exponent", "must be > 0");
  }


  void
  EpsilonAlphaParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    declare_porosity_and_strength(prm);
    prm.declare_entry("Kappa",
                      "0.98",
                      dealii::Patterns::Double(0., 1.),
                      "Exponential compaction rate kappa, dimensionless, "
                      "(0, 1] (Collins et al. 2011: 0.98).");
    prm.declare_entry("Elastic volumetric strain",
                      "-1e-5",
                      dealii::Patterns::Double(-1., 0.),
                      "eps_e = ln(V/V0) at the onset of compaction, "
                      "dimensionless, (-1, 0].");
    prm.declare_entry("Transition distension",
                      "1",
                      dealii::Patterns::Double(1.),
                      "alpha_X where the power-law segment starts, >= 1 (1: "
                      "exponential segment only).");
    prm.declare_entry("Minimum porosity",
                      "0",
                      dealii::Patterns::Double(0., 1.),
                      "phi_min, dimensionless, [0, phi0]: alpha >= 1/(1 - "
                      "phi_min).");
  }


  void
  EpsilonAlphaParameters::parse_parameters(dealii::ParameterHandler &prm,
                                           const std::string        &path)
  {
    initial_porosity = prm.get_double("Initial porosity");
    shear_modulus    = prm.get_double("Shear modulus");
    yield_strength   = prm.get_double("Yield strength");
    kappa            = prm.get_double("Kappa");
    elastic_strain   = prm.get_double("Elastic volumetric strain");
    alpha_x          = prm.get_double("Transition distension");
    minimum_porosity = prm.get_double("Minimum porosity");
    check_input(initial_porosity >= 0. && initial_porosity < 1.,
                path + "/Initial porosity",
                "must be in [0, 1)");
    check_input(kappa > 0., path + "/Kappa", "must be in (0, 1]");
    check_input(minimum_porosity <= initial_porosity,
                path + "/Minimum porosity",
                "must be in [0, Initial porosity]");
    check_input(alpha_x < 1. / (1. - initial_porosity) || alpha_x == 1.,
                path + "/Transition distension",
                "must be 1 or in (1, alpha0)");
  }
} // namespace regolith::material
