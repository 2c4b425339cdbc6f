// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace regolith::material
{
  /**
   * Parameters of the porous granular breakage model: the paper's Table 2
   * (defaults) plus the constants of the closure of PHYSICS_NOTES §3, all in
   * SI units. The functions built from them live in breakage_model.h.
   */
  struct BreakageParameters
  {
    // Table 2.
    double k0      = 800.e9; ///< Pa; not used by the closure (see doc)
    double g0      = 500.e9; ///< g of eq. (13), Pa
    double g0s     = 0.;     ///< high-pressure shear modulus, Pa
    double zeta    = 0.9;    ///< grading index (eqs. 9, 13), dimensionless
    double Ys0     = 2.e9;   ///< yield scale of eq. (11), Pa
    double m1      = 10.;    ///< eq. (12)
    double eps_vH  = 0.4;    ///< eq. (12), solid strain of the transition
    double eps_vc  = 0.004;  ///< inelastic strain at comminution onset
    double My      = 0.;     ///< eq. (11), dimensionless (see doc)
    double Myhi    = 50.;    ///< eq. (11), dimensionless (see doc)
    double phi_b   = 0.4;    ///< critical-state porosity at B = 0
    double phi_min = 0.05;   ///< smallest porosity
    double phi_max = 0.41;   ///< largest porosity
    double B0      = 0.;     ///< initial breakage
    double beta_B  = 13.;    ///< breakage rate
    double b       = 0.99;   ///< breakage limit
    double m       = 0.5;    ///< cap and critical-state exponent
    // Closure (PHYSICS_NOTES §3).
    double initial_porosity      = 0.4;   ///< phi0 in [phi_min, phi_max]
    double friction              = 0.6;   ///< granular friction mu_g
    double dilatancy_bound       = 0.5;   ///< k_d in (0, 1]
    double minimum_shear_modulus = 1e-6;  ///< G >= this times g0
    double pore_collapse_yield   = 0.5e9; ///< Y_m of the hollow-sphere cap, Pa

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm, const std::string &path);
  };
} // namespace regolith::material
