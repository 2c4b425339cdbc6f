// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/vectorization.h>

#include <regolith/physics/conserved_state.h>

#include <string>

namespace regolith::physics
{
  /// The numerical fluxes a user can choose in the parameter file.
  enum class NumericalFlux
  {
    local_lax_friedrichs,
    hllc
  };

  NumericalFlux
  parse_numerical_flux(const std::string &name);

  /// "local Lax-Friedrichs|HLLC", for Patterns::Selection.
  std::string
  numerical_flux_names();


  /**
   * Local Lax–Friedrichs (Rusanov) flux,
   * \f$\hat F = \tfrac12 (F_- + F_+) n - \tfrac12 \lambda (w_+ - w_-)\f$,
   * \f$\lambda = \max(|u_-\cdot n| + c_-, |u_+\cdot n| + c_+)\f$.
   * Valid for any EOS: the wave speeds come from the EOS's sound speeds.
   */
  template <int dim, int n_comp, typename Number>
  inline dealii::Tensor<1, n_comp, Number>
  local_lax_friedrichs_flux(const dealii::Tensor<1, n_comp, Number> &w_m,
                            const dealii::Tensor<1, n_comp, Number> &w_p,
                            const Number                            &p_m,
                            const Number                            &p_p,
                            const Number                            &c_m,
                            const Number                            &c_p,
                            const dealii::Tensor<1, dim, Number>    &normal)
  {
    using std::abs;
    using std::max;
    const Number u_m    = velocity<dim>(w_m) * normal;
    const Number u_p    = velocity<dim>(w_p) * normal;
    const Number lambda = max(abs(u_m) + c_m, abs(u_p) + c_p);

    return Number(0.5) * (euler_normal_flux<dim>(w_m, p_m, normal) +
                          euler_normal_flux<dim>(w_p, p_p, normal)) +
           Number(0.5) * lambda * (w_m - w_p);
  }


  /**
   * The HLLC star state of side K (Toro 2009, eq. 10.39), written with the
   * pressure of the state rather than an EOS, so that it holds for any EOS.
   */
  template <int dim, int n_comp, typename Number>
  inline dealii::Tensor<1, n_comp, Number>
  hllc_star_state(const dealii::Tensor<1, n_comp, Number> &w,
                  const Number                            &p,
                  const Number                            &u_n,
                  const Number                            &s_k,
                  const Number                            &s_star,
                  const dealii::Tensor<1, dim, Number>    &normal)
  {
    const Number factor = (s_k - u_n) / (s_k - s_star);

    dealii::Tensor<1, n_comp, Number> w_star;
    w_star[0] = w[0] * factor;
    for (unsigned int d = 0; d < dim; ++d)
      w_star[1 + d] = factor * (w[1 + d] + w[0] * (s_star - u_n) * normal[d]);
    w_star[dim + 1] =
      factor *
      (w[dim + 1] + (s_star - u_n) * (w[0] * s_star + p / (s_k - u_n)));
    for (unsigned int k = dim + 2; k < n_comp; ++k)
      w_star[k] = w[k] * factor;
    return w_star;
  }


  /// The wave speeds of the HLLC flux: normal velocities, the Davis/Einfeldt
  /// estimates s_- and s_+ and the contact speed (Toro 2009, eq. 10.37).
  template <typename Number>
  struct HllcWaveSpeeds
  {
    Number u_m, u_p, s_m, s_p, s_star;
  };

  template <int dim, int n_comp, typename Number>
  inline HllcWaveSpeeds<Number>
  hllc_wave_speeds(const dealii::Tensor<1, n_comp, Number> &w_m,
                   const dealii::Tensor<1, n_comp, Number> &w_p,
                   const Number                            &p_m,
                   const Number                            &p_p,
                   const Number                            &c_m,
                   const Number                            &c_p,
                   const dealii::Tensor<1, dim, Number>    &normal)
  {
    HllcWaveSpeeds<Number> s;
    s.u_m               = velocity<dim>(w_m) * normal;
    s.u_p               = velocity<dim>(w_p) * normal;
    s.s_m               = std::min(s.u_m - c_m, s.u_p - c_p);
    s.s_p               = std::max(s.u_m + c_m, s.u_p + c_p);
    const Number mass_m = w_m[0] * (s.s_m - s.u_m);
    const Number mass_p = w_p[0] * (s.s_p - s.u_p);
    s.s_star =
      (p_p - p_m + mass_m * s.u_m - mass_p * s.u_p) / (mass_m - mass_p);
    return s;
  }


  /**
   * HLLC flux (Toro, Spruce & Speares 1994; Toro 2009 §10.4) with the
   * Davis/Einfeldt wave-speed estimates
   * \f$S_- = \min(u_- - c_-, u_+ - c_+)\f$,
   * \f$S_+ = \max(u_- + c_-, u_+ + c_+)\f$ and the contact speed of
   * eq. 10.37. Transported quantities ride on the density.
   */
  template <int dim, int n_comp, typename Number>
  inline dealii::Tensor<1, n_comp, Number>
  hllc_flux(const dealii::Tensor<1, n_comp, Number> &w_m,
            const dealii::Tensor<1, n_comp, Number> &w_p,
            const Number                            &p_m,
            const Number                            &p_p,
            const Number                            &c_m,
            const Number                            &c_p,
            const dealii::Tensor<1, dim, Number>    &normal)
  {
    using dealii::compare_and_apply_mask;
    using dealii::SIMDComparison;

    const auto [u_m, u_p, s_m, s_p, s_star] =
      hllc_wave_speeds<dim>(w_m, w_p, p_m, p_p, c_m, c_p, normal);

    const auto f_m = euler_normal_flux<dim>(w_m, p_m, normal);
    const auto f_p = euler_normal_flux<dim>(w_p, p_p, normal);
    const auto f_star_m =
      f_m +
      s_m * (hllc_star_state<dim>(w_m, p_m, u_m, s_m, s_star, normal) - w_m);
    const auto f_star_p =
      f_p +
      s_p * (hllc_star_state<dim>(w_p, p_p, u_p, s_p, s_star, normal) - w_p);

    // Pick the region containing x/t = 0, lane by lane.
    const Number                      zero(0.);
    dealii::Tensor<1, n_comp, Number> flux;
    for (unsigned int k = 0; k < n_comp; ++k)
      {
        const Number right_of_contact =
          compare_and_apply_mask<SIMDComparison::greater_than>(s_p,
                                                               zero,
                                                               f_star_p[k],
                                                               f_p[k]);
        const Number left_of_contact =
          compare_and_apply_mask<SIMDComparison::greater_than_or_equal>(
            s_m,
            zero,
            f_m[k],
            f_star_m[k]);
        flux[k] = compare_and_apply_mask<SIMDComparison::greater_than_or_equal>(
          s_star,
          zero,
          left_of_contact,
          right_of_contact);
      }
    return flux;
  }


  /**
   * The normal flux that numerical_flux() gives a transported scalar equal
   * to 1 on both sides (its "velocity" u^ . n): (u_- + u_+) . n / 2 for
   * local Lax-Friedrichs, and for HLLC u_K . n outside the star region and
   * s_star (s_K - u_K)/(s_K - s_star) inside (Toro 2009, eq. 10.39 with
   * q = 1). A non-conservative product a div u whose face part uses it
   * vanishes discretely wherever a is the same constant as in the
   * conservative flux of a (Johnsen & Colonius 2006, JCP 219:715).
   */
  template <int dim, int n_comp, typename Number>
  inline Number
  unit_scalar_flux(const NumericalFlux                      type,
                   const dealii::Tensor<1, n_comp, Number> &w_m,
                   const dealii::Tensor<1, n_comp, Number> &w_p,
                   const Number                            &p_m,
                   const Number                            &p_p,
                   const Number                            &c_m,
                   const Number                            &c_p,
                   const dealii::Tensor<1, dim, Number>    &normal)
  {
    using dealii::compare_and_apply_mask;
    using dealii::SIMDComparison;
    if (type != NumericalFlux::hllc)
      return Number(0.5) * ((velocity<dim>(w_m) + velocity<dim>(w_p)) * normal);
    const auto [u_m, u_p, s_m, s_p, s_star] =
      hllc_wave_speeds<dim>(w_m, w_p, p_m, p_p, c_m, c_p, normal);
    const Number star_m = s_star * (s_m - u_m) / (s_m - s_star);
    const Number star_p = s_star * (s_p - u_p) / (s_p - s_star);
    const Number zero(0.);
    const Number right =
      compare_and_apply_mask<SIMDComparison::greater_than>(s_p,
                                                           zero,
                                                           star_p,
                                                           u_p);
    const Number left =
      compare_and_apply_mask<SIMDComparison::greater_than_or_equal>(s_m,
                                                                    zero,
                                                                    u_m,
                                                                    star_m);
    return compare_and_apply_mask<SIMDComparison::greater_than_or_equal>(s_star,
                                                                         zero,
                                                                         left,
                                                                         right);
  }


  /// Dispatches to the chosen flux; the branch is uniform over all lanes.
  template <int dim, int n_comp, typename Number>
  inline dealii::Tensor<1, n_comp, Number>
  numerical_flux(const NumericalFlux                      type,
                 const dealii::Tensor<1, n_comp, Number> &w_m,
                 const dealii::Tensor<1, n_comp, Number> &w_p,
                 const Number                            &p_m,
                 const Number                            &p_p,
                 const Number                            &c_m,
                 const Number                            &c_p,
                 const dealii::Tensor<1, dim, Number>    &normal)
  {
    if (type == NumericalFlux::hllc)
      return hllc_flux<dim>(w_m, w_p, p_m, p_p, c_m, c_p, normal);
    return local_lax_friedrichs_flux<dim>(w_m, w_p, p_m, p_p, c_m, c_p, normal);
  }
} // namespace regolith::physics
