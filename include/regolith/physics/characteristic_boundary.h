// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/tensor.h>
#include <deal.II/base/vectorization.h>

namespace regolith::physics
{
  /**
   * Exterior (ghost) state of a characteristic far-field boundary in
   * primitive variables. The jump from the interior state (rho, u, p, c) to
   * the far-field state (rho_r, u_r, p_r) is split into the waves of the
   * Euler equations linearized about the interior state (Thompson 1987,
   * J. Comput. Phys. 68:1; Toro 2009 §3.1): acoustic amplitudes
   * \f$\delta p \pm \rho c\,\delta u_n\f$ travelling with
   * \f$u_n \pm c\f$, and the entropy \f$\delta\rho - \delta p/c^2\f$ and
   * shear \f$\delta u_t\f$ waves travelling with \f$u_n\f$. Waves that enter
   * the domain (speed < 0 along the outward @p normal) take their amplitude
   * from the far field; waves that leave keep the interior's. So:
   * supersonic outflow gives the interior state, supersonic inflow the
   * far-field state, and subsonic boundaries prescribe the incoming
   * Riemann variable (pressure-like for an outflow at rest), which is
   * non-reflecting to linear order for normally incident waves. A uniform
   * state equal to the far field is its own ghost state.
   *
   * With @p subsonic_entropy_wave false the entropy and shear waves take the
   * far field only where every wave enters (supersonic inflow). Mixtures need
   * this: their ghost keeps the interior's composition, so a far-field
   * density of another composition (gas above a solid at the side of a
   * domain, where u_n = -0 at rest) would be imposed on the wrong material.
   */
  template <int dim, typename Number>
  inline void
  characteristic_ghost_state(const Number                         &rho,
                             const dealii::Tensor<1, dim, Number> &u,
                             const Number                         &p,
                             const Number                         &c,
                             const Number                         &rho_r,
                             const dealii::Tensor<1, dim, Number> &u_r,
                             const Number                         &p_r,
                             const dealii::Tensor<1, dim, Number> &normal,
                             Number                               &rho_g,
                             dealii::Tensor<1, dim, Number>       &u_g,
                             Number                               &p_g,
                             const bool subsonic_entropy_wave = true)
  {
    using dealii::compare_and_apply_mask;
    using dealii::SIMDComparison;
    const Number zero(0.), one(1.);

    const Number                         u_n       = u * normal;
    const Number                         d_p       = p_r - p;
    const dealii::Tensor<1, dim, Number> d_u       = u_r - u;
    const Number                         d_u_n     = d_u * normal;
    const Number                         impedance = rho * c;
    const Number                         inv_c2    = one / (c * c);

    // 1 where a wave enters the domain, 0 where it leaves.
    const auto entering = [&](const Number &speed) {
      return compare_and_apply_mask<SIMDComparison::less_than>(speed,
                                                               zero,
                                                               one,
                                                               zero);
    };
    const Number plus  = entering(u_n + c) * (d_p + impedance * d_u_n);
    const Number minus = entering(u_n - c) * (d_p - impedance * d_u_n);
    const Number slow  = entering(subsonic_entropy_wave ? u_n : u_n + c);

    const Number acoustic_p = Number(0.5) * (plus + minus);
    p_g                     = p + acoustic_p;
    rho_g = rho + acoustic_p * inv_c2 + slow * ((rho_r - rho) - d_p * inv_c2);
    const Number d_u_n_g = Number(0.5) * (plus - minus) / impedance;
    u_g                  = u + d_u_n_g * normal + slow * (d_u - d_u_n * normal);
  }
} // namespace regolith::physics
