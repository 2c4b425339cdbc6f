// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/material/constitutive_model.h>

namespace regolith::material
{
  /// A shocked state and the residuals of its jump conditions.
  struct HugoniotState
  {
    double        particle_velocity = 0.; ///< u_p, m/s
    double        shock_velocity    = 0.; ///< U_s, m/s
    double        normal_stress     = 0.; ///< -sigma_xx, Pa (compression > 0)
    PointState    state;                  ///< shocked state
    PointResponse response;               ///< its response
    /// Relative residuals of mass, momentum and energy conservation.
    double mass_residual = 0., momentum_residual = 0., energy_residual = 0.;
  };

  /**
   * Rankine–Hugoniot jump from @p initial (at rest) for a given particle
   * velocity (or shock velocity if @p given_shock_velocity):
   * \f$\rho_1 U_s = \rho_2 (U_s - u_p)\f$,
   * \f$P_{x2} - P_{x1} = \rho_1 U_s u_p\f$,
   * \f$e_2 - e_1 = \tfrac12 (P_{x1} + P_{x2})(v_1 - v_2)\f$, with
   * \f$P_x = -\sigma_{xx}\f$. For a trial specific volume v2 the energy
   * follows explicitly, \f$e_2 = e_1 + P_{x1}(v_1 - v_2) + u_p^2/2\f$; the
   * shocked state is the model's response to one uniaxial-strain step to
   * (rho2, e2) (rate-independent models make it path independent), and the
   * momentum residual is solved for v2: the first root below v1 is
   * bracketed on a geometric scan and refined by bisection to round-off.
   * Throws UnphysicalStateError if no root is found.
   */
  HugoniotState
  solve_hugoniot(const ConstitutiveModel &model,
                 const PointState        &initial,
                 double                   velocity,
                 bool                     given_shock_velocity = false);

  /**
   * The end state of a steady shock at particle velocity @p velocity from
   * @p initial (at rest) for a path-dependent model (breakage grows with
   * the inelastic strain, so the state behind a shock depends on the path
   * through it): the material is driven along the Rayleigh line in
   * @p n_steps uniaxial-strain steps, v from v1 to v2 with the energy of a
   * steady viscous shock, \f$e(v) = e_1 + P_{x1}(v_1 - v) + \tfrac12
   * j^2 (v_1 - v)^2\f$, \f$j = u_p/(v_1 - v_2)\f$ (Zel'dovich & Raizer
   * 1967, ch. VII), and v2 solves the momentum condition \f$P_{x2} =
   * P_{x1} + j^2 (v_1 - v_2)\f$ as in solve_hugoniot(), which it equals
   * for a path-independent model.
   */
  HugoniotState
  solve_steady_shock(const ConstitutiveModel &model,
                     const PointState        &initial,
                     double                   velocity,
                     unsigned int             n_steps = 200);
} // namespace regolith::material
