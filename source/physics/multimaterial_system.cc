// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// MultiMaterialSystem's pointwise tests and bounds (admissibility, the
// limiter's margins, the wave-speed bound) and the THINC profile, compiled
// once per dimension and number of materials. The relaxation and the mean
// repairs are in multimaterial_relaxation.cc and multimaterial_repair.cc.
#include <regolith/physics/multimaterial_system.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "multimaterial_internal.h"

namespace regolith::physics
{
  namespace detail
  {
    // See multimaterial_internal.h.
    double
    resolved_fraction_of(const MaterialList &materials, const unsigned int m)
    {
      return materials.resolved_fraction(m);
    }
  } // namespace detail

  using detail::greater;
  using detail::resolved_fraction_of;
  using detail::select;

  namespace
  {
    using Number = VectorizedNumber;
  } // namespace


  template <int dim, int n_materials_, bool strength_>
  bool
  MultiMaterialSystem<dim, n_materials_, strength_>::is_admissible(
    const double *w) const
  {
    if (!(w[0] > 0.) || !std::isfinite(internal_energy(w)))
      return false;
    for (unsigned int m = 0; m < n_materials; ++m)
      {
        const double a_k = w[first_volume_fraction + m];
        const double m_k = w[first_partial_density + m];
        if (!std::isfinite(a_k) || !std::isfinite(m_k) ||
            !std::isfinite(w[first_partial_energy + m]))
          return false;
        if (a_k >= present_fraction() &&
            (!(m_k > 0.) || !materials.is_admissible(m,
                                                     m_k / a_k,
                                                     energy_of(m, w),
                                                     distension_of(m, w))))
          return false;
      }
    return true;
  }



  template <int dim, int n_materials_, bool strength_>
  typename MultiMaterialSystem<dim, n_materials_, strength_>::Margin
  MultiMaterialSystem<dim, n_materials_, strength_>::admissibility_margin(
    const double *w_mean) const
  {
    Margin margin;
    for (unsigned int m = 0; m < n_materials; ++m)
      {
        const double a_k = w_mean[first_volume_fraction + m];
        const double m_k = w_mean[first_partial_density + m];
        if (m_k > 0. && a_k >= present_fraction())
          {
            const double rho_k = m_k / a_k, e_k = energy_of(m, w_mean),
                         alpha = distension_of(m, w_mean);
            margin.energy[m] =
              1e-10 *
              std::abs(e_k -
                       materials.minimum_internal_energy(m, rho_k, alpha));
            margin.pressure_floor =
              std::min(margin.pressure_floor,
                       materials.pressure(m, rho_k, e_k, alpha));
          }
      }
    return margin;
  }



  template <int dim, int n_materials_, bool strength_>
  bool
  MultiMaterialSystem<dim, n_materials_, strength_>::is_inside(
    const double *w,
    const Margin &margin) const
  {
    // Present from half the presence fraction: the limiter's bisection
    // stops where a trace would become present with a polynomial's energy,
    // and the limited polynomial, evaluated again by the guard, must not
    // cross the guard's threshold by round-off (the 2D impact stopped at
    // 0.29 ms on steel at a = 1e-8 at a point, the mean admissible).
    for (unsigned int m = 0; m < n_materials; ++m)
      {
        const double a_k = w[first_volume_fraction + m];
        const double m_k = w[first_partial_density + m];
        if (!(a_k >= 0.5 * present_fraction()))
          continue;
        if (!(m_k > 0.))
          return false;
        const double rho_k = m_k / a_k, e_k = energy_of(m, w),
                     alpha = distension_of(m, w);
        if (!(e_k > materials.minimum_internal_energy(m, rho_k, alpha) +
                      margin.energy[m]) ||
            !(materials.pressure(m, rho_k, e_k, alpha) >=
              margin.pressure_floor))
          return false;
      }
    return true;
  }



  template <int dim, int n_materials_, bool strength_>
  double
  MultiMaterialSystem<dim, n_materials_, strength_>::linear_bounds_factor(
    const double *w_mean,
    const double *w) const
  {
    const double a_min = materials.minimum_volume_fraction;
    double       t     = 1.;
    for (unsigned int m = 0; m < n_materials; ++m)
      {
        const unsigned int ia = first_volume_fraction + m,
                           ir = first_partial_density + m;
        const double lower_a  = a_min;
        if (w[ia] < lower_a && w_mean[ia] > lower_a)
          t = std::min(t, (w_mean[ia] - lower_a) / (w_mean[ia] - w[ia]));
        const double lower_r =
          w_mean[ia] > 0. ? a_min * w_mean[ir] / w_mean[ia] : 0.;
        if (w[ir] < lower_r && w_mean[ir] > lower_r)
          t = std::min(t, (w_mean[ir] - lower_r) / (w_mean[ir] - w[ir]));
      }
    return t;
  }


  template <int dim, int n_materials_, bool strength_>
  void
  MultiMaterialSystem<dim, n_materials_, strength_>::raise_to_wave_speed_bound(
    const unsigned int n,
    Thermodynamics    &thermo,
    const Number *,
    Number *c) const
  {
    // Resolved materials only: the energy of an unresolved one is pinned
    // to the pressure of the others by relax() and repair_mean(), not kept
    // by the wave speed; its point values are ratios of polynomials far
    // from its mean (steel at 77 GPa at a point of a gas cell, where the
    // raised speed 1.5e7 m/s collapsed the time step of the 2D impact).
    static thread_local dealii::AlignedVector<Number> unraised;
    if (unraised.size() < n)
      unraised.resize(n);
    for (unsigned int m = 0; m < n_materials; ++m)
      {
        const Number a_resolved(resolved_fraction_of(materials, m));
        for (unsigned int q = 0; q < n; ++q)
          unraised[q] = thermo.c_k[m][q];
        materials.positivity_wave_speed(m,
                                        n,
                                        thermo.rho_k[m].data(),
                                        thermo.e_k[m].data(),
                                        thermo.p_k[m].data(),
                                        thermo.c_k[m].data(),
                                        thermo.distension(materials, m));
        for (unsigned int q = 0; q < n; ++q)
          {
            // a_k = Y_k rho / rho_k.
            const Number a_k =
              thermo.y_k[m][q] * thermo.rho[q] / thermo.rho_k[m][q];
            thermo.c_k[m][q] =
              dealii::compare_and_apply_mask<dealii::SIMDComparison::less_than>(
                a_k,
                a_resolved,
                unraised[q],
                std::min(thermo.c_k[m][q],
                         Number(materials.wave_speed_raise_limit) *
                           unraised[q]));
          }
      }
    frozen_sound_speed(n, thermo, c);
  }



  template <int dim, int n_materials_, bool strength_>
  void
  MultiMaterialSystem<dim, n_materials_, strength_>::frozen_sound_speed(
    const unsigned int    n,
    const Thermodynamics &thermo,
    Number               *c) const
  {
    for (unsigned int q = 0; q < n; ++q)
      {
        Number c2 = Number();
        for (unsigned int m = 0; m < n_materials; ++m)
          {
            // Present materials only (a trace's raised speed can be
            // anything); c_k == c_k is false for NaN.
            const Number c_k =
              dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
                thermo.present[m][q],
                Number(1.),
                thermo.c_k[m][q],
                Number(0.));
            // With strength, the longitudinal speed c_L^2 = c^2 + 4G/(3 rho)
            // where the solid carries stress (MaterialList::carries_stress():
            // not below its fragment density), G the point's.
            Number c_l2 = c_k * c_k;
            if constexpr (strength_)
              if (materials.shear_modulus(m) > 0.)
                c_l2 += dealii::compare_and_apply_mask<
                  dealii::SIMDComparison::greater_than_or_equal>(
                  thermo.rho_k[m][q],
                  Number(materials.fragment_densities[m]),
                  Number(4. / 3.) * thermo.G_k[m][q] / thermo.rho_k[m][q],
                  Number());
            c2 += dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
              c_k,
              c_k,
              thermo.y_k[m][q] * c_l2,
              Number(0.));
          }
        c[q] = std::sqrt(c2);
      }
  }



  template <int dim, int n_materials_, bool strength_>
  bool
  MultiMaterialSystem<dim, n_materials_, strength_>::interface_pair(
    const double *w_mean,
    unsigned int &a,
    unsigned int &b) const
  {
    // A material takes part by its volume or by its mass: steel at a volume
    // fraction of 1e-5 in a gas of 1e-3 kg/m^3 holds most of the mass.
    unsigned int count = 0;
    for (unsigned int m = 0; m < n_materials; ++m)
      {
        const double a_k = w_mean[first_volume_fraction + m],
                     y_k = w_mean[first_partial_density + m] /
                           w_mean[State::density];
        if (a_k > 1e-3 || (y_k > 1e-3 && a_k > present_fraction()))
          (count++ == 0 ? a : b) = m;
      }
    return count == 2 && w_mean[first_partial_density + a] > 0. &&
           w_mean[first_partial_density + b] > 0.;
  }



  template <int dim, int n_materials_, bool strength_>
  double
  MultiMaterialSystem<dim, n_materials_, strength_>::sharpened_profile_mean(
    const double      *w_mean,
    const unsigned int a,
    const unsigned int b) const
  {
    const double floor = present_fraction();
    const double sum =
      w_mean[first_volume_fraction + a] + w_mean[first_volume_fraction + b];
    return (w_mean[first_volume_fraction + a] - floor) / (sum - 2. * floor);
  }



  template <int dim, int n_materials_, bool strength_>
  void
  MultiMaterialSystem<dim, n_materials_, strength_>::sharpened_states(
    const double      *w_mean,
    const unsigned int a,
    const unsigned int b,
    const unsigned int n,
    const double      *phi,
    double            *states) const
  {
    const double floor = present_fraction();
    const double sum =
      w_mean[first_volume_fraction + a] + w_mean[first_volume_fraction + b];
    double u[dim], kinetic = 0., internal = 0.;
    for (unsigned int d = 0; d < dim; ++d)
      {
        u[d] = w_mean[State::first_momentum + d] / w_mean[State::density];
        kinetic += 0.5 * w_mean[State::density] * u[d] * u[d];
      }
    for (unsigned int m = 0; m < n_materials; ++m)
      internal += w_mean[first_partial_energy + m];
    // The energy no material holds (kinetic energy dissipated in the cell),
    // per unit mass: the same heating per kilogram everywhere in the cell.
    // (The stored elastic energy scales with the volume fractions as the
    // mass-weighted distortions do, and is added per point.)
    const double rest_per_mass =
      (w_mean[State::energy] - kinetic - internal -
       stored_elastic_energy(materials, layout(), w_mean)) /
      w_mean[State::density];
    for (unsigned int q = 0; q < n; ++q)
      {
        double *w = states + q * n_components;
        for (unsigned int m = 0; m < n_materials; ++m)
          {
            w[first_volume_fraction + m] = w_mean[first_volume_fraction + m];
            w[first_partial_density + m] = w_mean[first_partial_density + m];
            w[first_partial_energy + m]  = w_mean[first_partial_energy + m];
            for (unsigned int j = 0; j < n_history; ++j)
              w[first_history + m * n_history + j] =
                w_mean[first_history + m * n_history + j];
          }
        const double a_a = floor + (sum - 2. * floor) * phi[q];
        for (const auto &[m, a_m] :
             {std::pair(a, a_a), std::pair(b, sum - a_a)})
          {
            const double ratio = a_m / w_mean[first_volume_fraction + m];
            w[first_volume_fraction + m] = a_m;
            w[first_partial_density + m] *= ratio;
            w[first_partial_energy + m] *= ratio;
            for (unsigned int j = 0; j < n_history; ++j)
              w[first_history + m * n_history + j] *= ratio;
          }
        double rho = 0., energy = 0.;
        for (unsigned int m = 0; m < n_materials; ++m)
          {
            rho += w[first_partial_density + m];
            energy += w[first_partial_energy + m];
          }
        energy +=
          rest_per_mass * rho + stored_elastic_energy(materials, layout(), w);
        w[State::density] = rho;
        for (unsigned int d = 0; d < dim; ++d)
          {
            w[State::first_momentum + d] = rho * u[d];
            energy += 0.5 * rho * u[d] * u[d];
          }
        w[State::energy] = energy;
      }
  }


#define REGOLITH_INSTANTIATE(dim, n, s)                                        \
  template bool MultiMaterialSystem<dim, n, s>::is_admissible(const double *)  \
    const;                                                                     \
  template typename MultiMaterialSystem<dim, n, s>::Margin                     \
  MultiMaterialSystem<dim, n, s>::admissibility_margin(const double *) const;  \
  template bool MultiMaterialSystem<dim, n, s>::is_inside(const double *,      \
                                                          const Margin &)      \
    const;                                                                     \
  template double MultiMaterialSystem<dim, n, s>::linear_bounds_factor(        \
    const double *,                                                            \
    const double *) const;                                                     \
  template void MultiMaterialSystem<dim, n, s>::raise_to_wave_speed_bound(     \
    unsigned int,                                                              \
    Thermodynamics &,                                                          \
    const Number *,                                                            \
    Number *) const;                                                           \
  template void MultiMaterialSystem<dim, n, s>::frozen_sound_speed(            \
    unsigned int,                                                              \
    const Thermodynamics &,                                                    \
    Number *) const;                                                           \
  template bool MultiMaterialSystem<dim, n, s>::interface_pair(const double *, \
                                                               unsigned int &, \
                                                               unsigned int &) \
    const;                                                                     \
  template double MultiMaterialSystem<dim, n, s>::sharpened_profile_mean(      \
    const double *,                                                            \
    unsigned int,                                                              \
    unsigned int) const;                                                       \
  template void MultiMaterialSystem<dim, n, s>::sharpened_states(              \
    const double *,                                                            \
    unsigned int,                                                              \
    unsigned int,                                                              \
    unsigned int,                                                              \
    const double *,                                                            \
    double *) const;
  REGOLITH_FOR_EACH_MULTIMATERIAL_SYSTEM(REGOLITH_INSTANTIATE)
#undef REGOLITH_INSTANTIATE
} // namespace regolith::physics
