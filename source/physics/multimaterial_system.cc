// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// The parts of MultiMaterialSystem that are not templates on their
// arguments: the wave-speed bound and relax() (the energy reset and the
// pressure relaxation, doc/multimaterial.md), compiled once per dimension
// and number of materials.
#include <regolith/physics/multimaterial_system.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace regolith::physics
{
  namespace
  {
    using Number = VectorizedNumber;

    /// 1 where @p a > @p b (false for NaN), else 0.
    Number
    greater(const Number &a, const Number &b)
    {
      return dealii::compare_and_apply_mask<
        dealii::SIMDComparison::greater_than>(a, b, Number(1.), Number(0.));
    }

    /// @p value where @p mask is 1, else 0 (a NaN in a masked-out lane
    /// does not survive, unlike a product with 0).
    Number
    select(const Number &mask, const Number &value)
    {
      return dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
        mask,
        Number(1.),
        value,
        Number(0.));
    }

    /**
     * The equilibrium of @p n present materials at one point (masses m,
     * volume fractions a summing to S, specific energies e): the pressure p
     * at which every material, moved along e_k + p/rho_k = e_k0 +
     * p/rho_k0, has p_k(rho_k, e_k) = p, and sum m_k/rho_k = S. Then
     * sum m_k e_k is unchanged exactly (the work p sum dV_k vanishes).
     * Regula falsi (Illinois) on p between the lowest and highest pressure
     * (every material expands at the one, is compressed at the other),
     * and per material on log rho. Returns false (nothing changed) if a
     * pressure is not a number.
     */
    bool
    equilibrate_point(const MaterialList &materials,
                      const unsigned int *index,
                      const unsigned int  n,
                      const double       *m,
                      double             *a,
                      double             *e,
                      const double        a_min)
    {
      constexpr unsigned int max_n          = 8;
      constexpr double       minus_infinity = -1e300;
      double                 rho0[max_n], rho[max_n], sum = 0.;
      double p_lo = std::numeric_limits<double>::max(), p_hi = -p_lo;
      for (unsigned int i = 0; i < n; ++i)
        {
          rho0[i]        = m[i] / a[i];
          const double p = materials.eos[index[i]]->pressure(rho0[i], e[i]);
          if (!std::isfinite(p))
            return false;
          p_lo = std::min(p_lo, p);
          p_hi = std::max(p_hi, p);
          sum += a[i];
        }
      if (!(p_hi > p_lo))
        return true;
      // rho_k at pressure p: G(rho) = p_k(rho, e_k0 - p (1/rho - 1/rho_k0))
      // - p rises with rho; below e_min it counts as -infinity.
      const auto material_density = [&](const unsigned int i, const double p) {
        const eos::EquationOfState &eos = *materials.eos[index[i]];
        const auto                  G   = [&](const double log_r) {
          const double r   = std::exp(log_r);
          const double e_r = e[i] - p * (1. / r - 1. / rho0[i]);
          if (!(e_r > eos.minimum_internal_energy(r)))
            return minus_infinity;
          const double g = eos.pressure(r, e_r) - p;
          return std::isfinite(g) ? g : minus_infinity;
        };
        // Bracket by doubling steps in log rho, the density below
        // m_k / a_min.
        const double log_max = std::log(m[i] / a_min);
        double       lo = std::log(rho0[i]), hi = lo, g_lo = G(lo), g_hi = g_lo;
        if (g_lo == 0.)
          return rho0[i];
        double step = 1e-3;
        for (unsigned int k = 0; k < 80 && (g_lo < 0.) == (g_hi < 0.);
             ++k, step *= 2.)
          if (g_hi < 0.)
            {
              lo = hi, g_lo = g_hi;
              hi   = std::min(hi + step, log_max);
              g_hi = G(hi);
              if (hi == log_max && g_hi < 0.)
                return std::exp(hi);
            }
          else
            {
              hi = lo, g_hi = g_lo;
              lo -= step;
              g_lo = G(lo);
            }
        if ((g_lo < 0.) == (g_hi < 0.))
          return std::exp(g_hi < 0. ? hi : lo);
        int side = 0;
        for (unsigned int k = 0; k < 200 && hi - lo > 1e-14; ++k)
          {
            // Illinois regula falsi; bisection next to -infinity.
            const double x = g_lo > minus_infinity ?
                               (lo * g_hi - hi * g_lo) / (g_hi - g_lo) :
                               0.5 * (lo + hi);
            const double g = G(x);
            if (g == 0.)
              return std::exp(x);
            if (g < 0.)
              {
                lo = x, g_lo = g;
                if (side == -1)
                  g_hi *= 0.5;
                side = -1;
              }
            else
              {
                hi = x, g_hi = g;
                if (side == 1 && g_lo > minus_infinity)
                  g_lo *= 0.5;
                side = 1;
              }
          }
        return std::exp(0.5 * (lo + hi));
      };
      // F(p) = sum m_k / rho_k(p) - S falls with p.
      const auto F = [&](const double p) {
        double volume = 0.;
        for (unsigned int i = 0; i < n; ++i)
          volume += m[i] / (rho[i] = material_density(i, p));
        return volume - sum;
      };
      double f_lo = F(p_lo), f_hi = F(p_hi), p = p_lo;
      if (!std::isfinite(f_lo) || !std::isfinite(f_hi))
        return false;
      if ((f_lo > 0.) && (f_hi < 0.))
        {
          int side = 0;
          for (unsigned int k = 0; k < 200; ++k)
            {
              p              = (p_lo * f_hi - p_hi * f_lo) / (f_hi - f_lo);
              const double f = F(p);
              if (std::abs(f) <= 1e-13 * sum ||
                  p_hi - p_lo <= 1e-14 * (std::abs(p_lo) + std::abs(p_hi)))
                break;
              if (f > 0.)
                {
                  p_lo = p, f_lo = f;
                  if (side == -1)
                    f_hi *= 0.5;
                  side = -1;
                }
              else
                {
                  p_hi = p, f_hi = f;
                  if (side == 1)
                    f_lo *= 0.5;
                  side = 1;
                }
            }
        }
      else
        p = std::abs(f_lo) < std::abs(f_hi) ? p_lo : p_hi;
      F(p);
      // Volume fractions scaled to sum S exactly, then the energies along
      // the path: sum m_k e_k changes by -p (S - S) = 0 to round-off.
      double volume = 0.;
      for (unsigned int i = 0; i < n; ++i)
        volume += m[i] / rho[i];
      for (unsigned int i = 0; i < n; ++i)
        {
          const double a_new = std::max(m[i] / rho[i] * sum / volume, a_min);
          e[i] -= p * (a_new - a[i]) / m[i];
          a[i] = a_new;
        }
      return true;
    }
  } // namespace


  template <int dim, int n_materials_>
  bool
  MultiMaterialSystem<dim, n_materials_>::is_admissible(const double *w) const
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
            (!(m_k > 0.) ||
             !materials.eos[m]->is_admissible(m_k / a_k, energy_of(m, w))))
          return false;
      }
    return true;
  }

  /// Volume fraction from which material @p m's density and energy are
  /// its own: MaterialList::resolved_fraction(), for a condensed
  /// material at least 1e-4. Below that a solid or liquid in a cell is a
  /// spray of grains or fragments whose density m_k / a_k is a ratio of
  /// small polynomials (the 2D impact stopped on regolith at 1.9e-5 of a
  /// gas cell's volume and 99.7 % of its mass, at 7.5 rho0); it is held
  /// within its trace density range at the pressure of the others.
  double
  resolved_fraction_of(const MaterialList &materials, const unsigned int m)
  {
    return materials.eos[m]->is_condensed() ?
             std::max(materials.resolved_fraction(), 1e-4) :
             materials.resolved_fraction();
  }



  namespace
  {
    // A condensed material compressed above rho0 with less energy than its
    // cold curve holds there: the volume fraction and the partial density
    // are transported by different terms, and their ratio, a spray's
    // density, can rise without the work that would heat it (the 2D impact
    // stopped at 0.30 ms on steel at 2 % of a cell at 1.18-1.27 rho0 with
    // e = -64 kJ/kg, below its 0 K curve there; at rho0 that is steel at
    // 157 K). It is expanded, along de = -p dv at the
    // pressure of the largest other material, which gives the volume and
    // takes the work, to where it is at that pressure (or 90 % of the way
    // from rho0 to the densest admissible state if it cannot be): mass and
    // every energy sum stay, only volume fractions move.
    bool
    expand_compressed_condensed(const MaterialList        &materials,
                                const MultiMaterialLayout &layout,
                                double                    *w_m)
    {
      const double a_present = materials.present_fraction();
      const auto   energy_of = [&](const unsigned int j, const double *w) {
        return material_state(materials, layout, j, w).internal_energy;
      };
      const auto admissible = [&](const double *w) {
        for (unsigned int j = 0; j < layout.n_materials; ++j)
          {
            const double a_j = w[layout.volume_fraction(j)],
                         m_j = w[layout.partial_density(j)];
            if (a_j >= a_present &&
                (!(m_j > 0.) ||
                 !materials.eos[j]->is_admissible(m_j / a_j, energy_of(j, w))))
              return false;
          }
        return true;
      };
      bool changed = false;
      for (unsigned int m = 0; m < layout.n_materials; ++m)
        {
          const eos::EquationOfState &eos = *materials.eos[m];
          const double                a_k = w_m[layout.volume_fraction(m)],
                       m_k                = w_m[layout.partial_density(m)];
          if (!eos.is_condensed() || !(a_k >= a_present) || !(m_k > 0.))
            continue;
          const double rho_k = m_k / a_k, rho0 = eos.reference_density(),
                       e_k = energy_of(m, w_m);
          if (!(rho_k > rho0) || !std::isfinite(e_k) ||
              eos.is_admissible(rho_k, e_k))
            continue;
          // The donor: the largest other material, resolved and admissible.
          unsigned int donor = m;
          for (unsigned int j = 0; j < layout.n_materials; ++j)
            if (j != m && w_m[layout.partial_density(j)] > 0. &&
                (donor == m || w_m[layout.volume_fraction(j)] >
                                 w_m[layout.volume_fraction(donor)]))
              donor = j;
          if (donor == m)
            continue;
          const double a_d = w_m[layout.volume_fraction(donor)],
                       m_d = w_m[layout.partial_density(donor)];
          if (!(a_d >= resolved_fraction_of(materials, donor)) ||
              !materials.eos[donor]->is_admissible(m_d / a_d,
                                                   energy_of(donor, w_m)))
            continue;
          const double p_ref =
            std::max(materials.eos[donor]->pressure(m_d / a_d,
                                                    energy_of(donor, w_m)),
                     0.);
          const auto e_at = [&](const double r) {
            return e_k - p_ref * (1. / r - 1. / rho_k);
          };
          const auto inside = [&](const double r) {
            const double e = e_at(r), e_min = eos.minimum_internal_energy(r);
            return e > e_min + 1e-6 * std::abs(e_min) &&
                   eos.is_admissible(r, e);
          };
          if (!inside(rho0))
            continue;
          // The densest admissible state, then the one at p_ref below it.
          double lo = rho0, hi = rho_k;
          for (unsigned int it = 0; it < 60; ++it)
            {
              const double mid        = 0.5 * (lo + hi);
              (inside(mid) ? lo : hi) = mid;
            }
          const double top = rho0 + 0.9 * (lo - rho0);
          double       r   = top;
          if (eos.pressure(top, e_at(top)) > p_ref)
            {
              lo = rho0, hi = top;
              for (unsigned int it = 0; it < 60; ++it)
                {
                  const double mid = 0.5 * (lo + hi);
                  (eos.pressure(mid, e_at(mid)) > p_ref ? hi : lo) = mid;
                }
              r = hi;
            }
          const double da = m_k / r - a_k;
          if (!(a_d - da >= resolved_fraction_of(materials, donor)))
            continue;
          std::array<double, 5 + 3 * 8> trial;
          Assert(layout.n_components() <= trial.size(),
                 dealii::ExcInternalError());
          std::copy(w_m, w_m + layout.n_components(), trial.begin());
          trial[layout.volume_fraction(m)] += da;
          trial[layout.volume_fraction(donor)] -= da;
          trial[layout.partial_energy(m)] -= p_ref * da;
          trial[layout.partial_energy(donor)] += p_ref * da;
          if (!admissible(trial.data()))
            continue;
          std::copy(trial.begin(), trial.begin() + layout.n_components(), w_m);
          changed = true;
        }
      return changed;
    }

    // A condensed material absent by volume (a_k below half the presence
    // fraction) whose mass would put it above its trace density range: a
    // spray carried into a cell whose volume fraction stayed at the floor
    // (the 2D impact stopped at 0.24 ms on steel at a = 1e-10 with 99.96 %
    // of a gas cell's mass, 2e10 kg/m^3: the gas, alone present, took the
    // mixture's internal energy, a small difference of the steel's kinetic
    // energy, and was negative). It is given the volume of the top of that
    // range, or of rho0 if its energy is below the cold curve there, at its
    // own specific energy, from the largest material, which takes the work
    // p dV at its own pressure: masses and the energies' sum stay.
    bool
    give_volume_to_dense_sprays(const MaterialList        &materials,
                                const MultiMaterialLayout &layout,
                                double                    *w)
    {
      bool changed = false;
      if (layout.n_materials < 2)
        return changed;
      for (unsigned int m = 0; m < layout.n_materials; ++m)
        {
          const eos::EquationOfState &eos = *materials.eos[m];
          const double                a_k = w[layout.volume_fraction(m)],
                       m_k                = w[layout.partial_density(m)];
          double lo, hi;
          materials.trace_density_range(m, lo, hi);
          if (!eos.is_condensed() ||
              !(a_k < 0.5 * materials.present_fraction()) || !(m_k > 0.) ||
              !(m_k > hi * a_k))
            continue;
          unsigned int largest = m == 0 ? 1 : 0;
          for (unsigned int j = 0; j < layout.n_materials; ++j)
            if (j != m && w[layout.volume_fraction(j)] >
                            w[layout.volume_fraction(largest)])
              largest = j;
          const double a_l = w[layout.volume_fraction(largest)],
                       m_l = w[layout.partial_density(largest)];
          const double e_k = w[layout.partial_energy(m)] / m_k;
          double       rho = hi;
          if (!eos.is_admissible(rho, e_k))
            rho = eos.reference_density();
          const double da = m_k / rho - a_k;
          if (!(m_l > 0.) || !eos.is_admissible(rho, e_k) ||
              !(a_l - da >= resolved_fraction_of(materials, largest)))
            continue;
          const double e_l = w[layout.partial_energy(largest)] / m_l;
          const double p_l =
            std::max(materials.eos[largest]->pressure(m_l / a_l, e_l), 0.);
          if (!std::isfinite(p_l))
            continue;
          w[layout.volume_fraction(m)] += da;
          w[layout.volume_fraction(largest)] -= da;
          w[layout.partial_energy(m)] -= p_l * da;
          w[layout.partial_energy(largest)] += p_l * da;
          changed = true;
        }
      return changed;
    }
  } // namespace



  template <int dim, int n_materials_>
  bool
  MultiMaterialSystem<dim, n_materials_>::repair_mean(double *w_mean) const
  {
    const double a_present = present_fraction();
    const bool   given =
      give_volume_to_dense_sprays(materials, {dim, n_materials}, w_mean);
    const bool expanded =
      expand_compressed_condensed(materials, {dim, n_materials}, w_mean) ||
      given;
    // Repaired if inadmissible: unresolved materials, and condensed ones
    // below 1 % of the cell (a resolved spray: steel at 1.1e-4 of a gas
    // cell, 99.9 % of its mass, at 2 rho0 below its cold curve stopped the
    // 2D impact at 0.24 ms).
    std::array<double, n_materials> a_resolved, a_repaired;
    for (unsigned int m = 0; m < n_materials; ++m)
      {
        a_resolved[m] = resolved_fraction_of(materials, m);
        a_repaired[m] = materials.eos[m]->is_condensed() ?
                          std::max(a_resolved[m], 1e-2) :
                          a_resolved[m];
      }
    // Called for every cell mean: most hold no such material.
    bool candidate = false;
    for (unsigned int m = 0; m < n_materials; ++m)
      {
        const double a_k = w_mean[first_volume_fraction + m];
        candidate =
          candidate || (a_k >= 0.5 * a_present && a_k < a_repaired[m]);
      }
    if (!candidate || !(w_mean[0] > 0.) ||
        !std::isfinite(internal_energy(w_mean)))
      return expanded;
    double w[n_components];
    std::copy(w_mean, w_mean + n_components, w);
    std::array<bool, n_materials> broken{}, donor{};
    bool                          any     = false;
    unsigned int                  largest = 0;
    double                        p_sum = 0., a_sum = 0., donor_mass = 0.;
    for (unsigned int m = 0; m < n_materials; ++m)
      {
        const double a_k = w[first_volume_fraction + m],
                     m_k = w[first_partial_density + m];
        if (!std::isfinite(a_k) || !std::isfinite(m_k) ||
            !std::isfinite(w[first_partial_energy + m]))
          return expanded;
        if (a_k > w[first_volume_fraction + largest])
          largest = m;
        // From half the presence fraction: a point can hold it present.
        if (!(a_k >= 0.5 * a_present))
          continue;
        const double e_k = energy_of(m, w);
        if (m_k > 0. && materials.eos[m]->is_admissible(m_k / a_k, e_k))
          {
            if (a_k >= a_resolved[m])
              {
                p_sum += a_k * materials.eos[m]->pressure(m_k / a_k, e_k);
                a_sum += a_k;
                donor[m] = true;
                donor_mass += m_k;
              }
          }
        else if (a_k >= a_repaired[m])
          return expanded;
        else
          broken[m] = any = true;
      }
    if (!any || !(a_sum > 0.) || !(donor_mass > 0.) || !donor[largest])
      return expanded;
    const double p_ref  = p_sum / a_sum;
    double       gained = 0.;
    for (unsigned int m = 0; m < n_materials; ++m)
      if (broken[m])
        {
          double      &a_k    = w[first_volume_fraction + m];
          const double m_k    = w[first_partial_density + m];
          double      &energy = w[first_partial_energy + m];
          if (!(m_k > 0.))
            {
              // No density: absent from here on, holding no energy.
              w[first_volume_fraction + largest] +=
                a_k - materials.minimum_volume_fraction;
              a_k = materials.minimum_volume_fraction;
              gained -= energy;
              energy = 0.;
              continue;
            }
          // At a density within the trace range, its volume moved to or
          // from the largest material. A condensed material that cannot be
          // at p_ref there (below its cold curve: steel 1.5 % compressed
          // holds 0.8 GPa at e_min) goes to rho0.
          const eos::EquationOfState &eos = *materials.eos[m];
          double                      lo, hi;
          materials.trace_density_range(m, lo, hi);
          const double most  = m_k / materials.minimum_volume_fraction;
          double       rho_k = std::min({std::max(m_k / a_k, lo), hi, most});
          double       e_k   = eos.internal_energy(rho_k, p_ref);
          if (!(e_k > eos.minimum_internal_energy(rho_k)) && eos.is_condensed())
            {
              rho_k = std::min(eos.reference_density(), most);
              e_k   = eos.internal_energy(rho_k, p_ref);
            }
          const double e_min = eos.minimum_internal_energy(rho_k);
          if (!std::isfinite(e_k) || !(e_k > e_min))
            e_k = e_min + 1e-6 * (std::abs(e_min) + 1.);
          if (!eos.is_admissible(rho_k, e_k))
            return expanded;
          w[first_volume_fraction + largest] -= m_k / rho_k - a_k;
          a_k = m_k / rho_k;
          gained += m_k * e_k - energy;
          energy = m_k * e_k;
        }
    // The largest material does the work p_ref dV of the volume it gave or
    // took; the donors pay for that and for the traces' energies, so that
    // the materials' energies add up as before.
    const double work = p_ref * (w_mean[first_volume_fraction + largest] -
                                 w[first_volume_fraction + largest]);
    w[first_partial_energy + largest] += work;
    gained += work;
    if (!(w[first_volume_fraction + largest] >= a_resolved[largest]))
      return expanded;
    for (unsigned int m = 0; m < n_materials; ++m)
      if (donor[m])
        w[first_partial_energy + m] -=
          gained * w[first_partial_density + m] / donor_mass;
    if (!is_admissible(w))
      return expanded;
    std::copy(w, w + n_components, w_mean);
    return true;
  }



  template <int dim, int n_materials_>
  typename MultiMaterialSystem<dim, n_materials_>::Margin
  MultiMaterialSystem<dim, n_materials_>::admissibility_margin(
    const double *w_mean) const
  {
    Margin margin;
    for (unsigned int m = 0; m < n_materials; ++m)
      {
        const double a_k = w_mean[first_volume_fraction + m];
        const double m_k = w_mean[first_partial_density + m];
        if (m_k > 0. && a_k >= present_fraction())
          {
            const double rho_k = m_k / a_k, e_k = energy_of(m, w_mean);
            margin.energy[m] =
              1e-10 *
              std::abs(e_k - materials.eos[m]->minimum_internal_energy(rho_k));
            margin.pressure_floor =
              std::min(margin.pressure_floor,
                       materials.eos[m]->pressure(rho_k, e_k));
          }
      }
    return margin;
  }



  template <int dim, int n_materials_>
  bool
  MultiMaterialSystem<dim, n_materials_>::is_inside(const double *w,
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
        const double rho_k = m_k / a_k, e_k = energy_of(m, w);
        if (!(e_k > materials.eos[m]->minimum_internal_energy(rho_k) +
                      margin.energy[m]) ||
            !(materials.eos[m]->pressure(rho_k, e_k) >= margin.pressure_floor))
          return false;
      }
    return true;
  }



  template <int dim, int n_materials_>
  double
  MultiMaterialSystem<dim, n_materials_>::linear_bounds_factor(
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


  template <int dim, int n_materials_>
  void
  MultiMaterialSystem<dim, n_materials_>::raise_to_wave_speed_bound(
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
        materials.eos[m]->positivity_wave_speed(n,
                                                thermo.rho_k[m].data(),
                                                thermo.e_k[m].data(),
                                                thermo.p_k[m].data(),
                                                thermo.c_k[m].data());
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



  template <int dim, int n_materials_>
  void
  MultiMaterialSystem<dim, n_materials_>::frozen_sound_speed(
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
            c2 += dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
              c_k,
              c_k,
              thermo.y_k[m][q] * c_k * c_k,
              Number(0.));
          }
        c[q] = std::sqrt(c2);
      }
  }



  template <int dim, int n_materials_>
  void
  MultiMaterialSystem<dim, n_materials_>::relax(const unsigned int n,
                                                StateTensor       *w) const
  {
    Thermodynamics &t = relax_thermo;
    t.resize(n);
    // The input, to restore lanes where the update fails (a state far
    // outside the admissible set, which the limiter handles next).
    // (Scratch kept between calls: sized once; no allocation per batch.)
    static thread_local dealii::AlignedVector<StateTensor> input_states;
    if (input_states.size() < n)
      input_states.resize(n);
    for (unsigned int q = 0; q < n; ++q)
      input_states[q] = w[q];
    const Number a_min(materials.minimum_volume_fraction);
    const Number zero(0.), one(1.), tiny(1e-300);
    const auto   states = [w](const unsigned int q) { return w[q]; };
    // Materials below a_min (which the limiter keeps out of its points)
    // take no part: 1 where material m is present at point q.
    const Number a_present(present_fraction());
    const auto   present = [&](const unsigned int q, const unsigned int m) {
      return dealii::compare_and_apply_mask<
        dealii::SIMDComparison::greater_than_or_equal>(
        w[q][first_volume_fraction + m],
        a_present,
        one,
        zero);
    };

    // Volume fractions summing to one.
    for (unsigned int q = 0; q < n; ++q)
      {
        Number sum = Number();
        for (unsigned int m = 0; m < n_materials; ++m)
          sum += w[q][first_volume_fraction + m];
        const Number good = greater(sum, tiny);
        for (unsigned int m = 0; m < n_materials; ++m)
          {
            Number &a_k = w[q][first_volume_fraction + m];
            a_k = dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
              good,
              one,
              a_k / sum,
              a_k);
          }
      }

    // Unresolved materials (below 100 times the presence fraction, 1e-4 by
    // default, traces included) do not carry a trustworthy energy of their
    // own: a polynomial's ratio a_k rho_k e_k / a_k rho_k of round-off-
    // sized numbers. They take the pressure of the resolved materials at
    // the point (the instantaneous-relaxation limit), so that no mean of a
    // material that becomes present holds a negative energy. The energy
    // reset below then makes the sum match the mixture energy again.
    {
      std::array<Number, n_materials> a_resolved;
      for (unsigned int m = 0; m < n_materials; ++m)
        a_resolved[m] = resolved_fraction_of(materials, m);
      material_states(n, states, t);
      for (unsigned int m = 0; m < n_materials; ++m)
        materials.eos[m]->pressure(n,
                                   t.rho_k[m].data(),
                                   t.e_k[m].data(),
                                   t.p_k[m].data());
      for (unsigned int q = 0; q < n; ++q)
        {
          Number sum = Number(), a = Number();
          for (unsigned int m = 0; m < n_materials; ++m)
            {
              const Number resolved =
                greater(w[q][first_volume_fraction + m], a_resolved[m]);
              sum +=
                select(resolved, w[q][first_volume_fraction + m] * t.p_k[m][q]);
              a += select(resolved, w[q][first_volume_fraction + m]);
            }
          // p_ref in t.p; 0 where no material is resolved (never used).
          t.p[q] = select(greater(a, tiny), sum / a);
          t.e[q] = Number();
        }
      std::array<double, n_materials> rho_lo, rho_hi, rho_fill;
      std::array<bool, n_materials>   condensed;
      for (unsigned int m = 0; m < n_materials; ++m)
        {
          materials.trace_density_range(m, rho_lo[m], rho_hi[m]);
          condensed[m] = materials.eos[m]->is_condensed();
          rho_fill[m]  = materials.eos[m]->reference_density();
        }
      static thread_local dealii::AlignedVector<Number> moved_k;
      if (moved_k.size() < n)
        moved_k.resize(n);
      for (unsigned int m = 0; m < n_materials; ++m)
        {
          // The density m_k / a_k where both have the same sign (a
          // trace's oscillation below zero keeps its ratio), 1 elsewhere;
          // t.y_k marks where it is defined.
          for (unsigned int q = 0; q < n; ++q)
            {
              const Number a_k = w[q][first_volume_fraction + m],
                           m_k = w[q][first_partial_density + m];
              const Number defined =
                greater(a_k * m_k, zero) * greater(std::abs(a_k), tiny);
              // A positive mass on a volume fraction at or below zero (the
              // polynomial of a small a_k before the limiter) is given a
              // volume: at rho0 if condensed, at a_min if a gas.
              const Number massive = (one - defined) * greater(m_k, tiny);
              t.y_k[m][q]          = defined + massive;
              t.rho_k[m][q] =
                dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
                  defined,
                  one,
                  m_k / a_k,
                  dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
                    massive,
                    one,
                    condensed[m] ? std::min(Number(rho_fill[m]), m_k / a_min) :
                                   m_k / a_min,
                    one));
              moved_k[q] = massive + (one - greater(a_present, a_k)) * defined;
              // A present but unresolved material sits at a density within
              // the trace range of its EOS (trace_density_range()).
              const Number present_unresolved =
                (one - greater(a_present, a_k)) *
                (one - greater(a_k, a_resolved[m])) * t.y_k[m][q];
              // (Not so dense that a_k = m_k / rho_k falls below a_min.)
              const Number clamped =
                std::min(std::min(std::max(t.rho_k[m][q], Number(rho_lo[m])),
                                  Number(rho_hi[m])),
                         m_k / a_min);
              t.rho_k[m][q] =
                dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
                  present_unresolved,
                  one,
                  clamped,
                  t.rho_k[m][q]);
              // An absent condensed material denser than its trace range (a
              // mass carried into a cell whose volume fraction stayed at the
              // floor: regolith spray at 3.5e9 kg/m^3 in the 2D impact) is
              // given the volume of that density, at most 1 %, so that the
              // polynomials between its points do not make it present far
              // compressed.
              const Number absent_dense =
                greater(a_present, a_k) * defined *
                greater(t.rho_k[m][q], Number(rho_hi[m]));
              t.rho_k[m][q] =
                dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
                  absent_dense,
                  one,
                  std::max(Number(rho_hi[m]), m_k / Number(0.01)),
                  t.rho_k[m][q]);
              moved_k[q] += absent_dense;
            }
          materials.eos[m]->internal_energy(n,
                                            t.rho_k[m].data(),
                                            t.p.data(),
                                            e_ghost.data());
          materials.eos[m]->minimum_internal_energy(n,
                                                    t.rho_k[m].data(),
                                                    e_roundtrip.data());
          for (unsigned int q = 0; q < n; ++q)
            {
              const Number a_k    = w[q][first_volume_fraction + m];
              Number       pinned = one - greater(a_k, a_resolved[m]);
              Number       resolved_elsewhere = Number();
              for (unsigned int j = 0; j < n_materials; ++j)
                resolved_elsewhere =
                  std::max(resolved_elsewhere,
                           greater(w[q][first_volume_fraction + j],
                                   a_resolved[j]));
              // Where some material is resolved: a defined density and an
              // admissible new energy (finite, above e_min: greater() is
              // false for NaN) give m_k e(rho_k, p_ref), so that the energy
              // keeps the sign of the mass and a cell mean with positive
              // mass has a positive energy; a mass and volume of opposite
              // signs (no density) hold no energy.
              const Number unresolved = pinned * resolved_elsewhere;
              pinned =
                unresolved * t.y_k[m][q] * greater(e_ghost[q], e_roundtrip[q]);
              Number &energy = w[q][first_partial_energy + m];
              energy =
                dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
                  pinned,
                  one,
                  w[q][first_partial_density + m] * e_ghost[q],
                  energy);
              // Its volume at that density; the change is given to or
              // taken from the resolved materials below.
              const Number moved = pinned * moved_k[q];
              const Number a_new =
                w[q][first_partial_density + m] / t.rho_k[m][q];
              t.e[q] += select(moved, a_new - a_k);
              w[q][first_volume_fraction + m] =
                dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
                  moved,
                  one,
                  a_new,
                  a_k);
              energy =
                dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
                  unresolved * (one - t.y_k[m][q]),
                  one,
                  zero,
                  energy);
            }
        }
      // The resolved materials give the volume the pinned ones took, in
      // proportion to their volume fractions, doing the work p_ref dV.
      for (unsigned int q = 0; q < n; ++q)
        {
          Number a_res = Number();
          for (unsigned int m = 0; m < n_materials; ++m)
            a_res +=
              select(greater(w[q][first_volume_fraction + m], a_resolved[m]),
                     w[q][first_volume_fraction + m]);
          const Number share = select(greater(a_res, tiny), t.e[q] / a_res);
          for (unsigned int m = 0; m < n_materials; ++m)
            {
              const Number resolved =
                greater(w[q][first_volume_fraction + m], a_resolved[m]);
              const Number da =
                select(resolved, share * w[q][first_volume_fraction + m]);
              w[q][first_volume_fraction + m] -= da;
              w[q][first_partial_energy + m] += t.p[q] * da;
            }
        }
    }

    // Energy reset: the material energies add up to the mixture's, shared
    // in proportion to a_k rho_k / (dp_k/de_k) or to a_k rho_k.
    const bool by_mass =
      materials.energy_reset == MaterialList::EnergyReset::mass;
    material_states(n, states, t);
    for (unsigned int m = 0; m < n_materials; ++m)
      {
        materials.eos[m]->pressure_and_sound_speed(n,
                                                   t.rho_k[m].data(),
                                                   t.e_k[m].data(),
                                                   t.p_k[m].data(),
                                                   t.c_k[m].data());
        // dp_k/de_k at constant rho_k (= rho_k Gamma_k) by a difference.
        for (unsigned int q = 0; q < n; ++q)
          e_ghost[q] =
            t.e_k[m][q] + Number(1e-7) * (std::abs(t.e_k[m][q]) +
                                          t.c_k[m][q] * t.c_k[m][q] + one);
        materials.eos[m]->pressure(n,
                                   t.rho_k[m].data(),
                                   e_ghost.data(),
                                   p_ghost.data());
        for (unsigned int q = 0; q < n; ++q)
          {
            const Number dp_de =
              (p_ghost[q] - t.p_k[m][q]) / (e_ghost[q] - t.e_k[m][q]);
            const Number floor = Number(1e-3) * t.rho_k[m][q] + tiny;
            const Number mass = std::max(w[q][first_partial_density + m], zero);
            const Number weight =
              by_mass ? mass :
                        mass / (dealii::compare_and_apply_mask<
                                 dealii::SIMDComparison::greater_than>(dp_de,
                                                                       floor,
                                                                       dp_de,
                                                                       floor));
            t.y_k[m][q] = select(present(q, m), weight);
          }
        // From here on c_k holds the smallest admissible energy at rho_k.
        materials.eos[m]->minimum_internal_energy(n,
                                                  t.rho_k[m].data(),
                                                  t.c_k[m].data());
      }
    for (unsigned int q = 0; q < n; ++q)
      {
        const auto   u = velocity<dim>(w[q]);
        const Number rho_e =
          w[q][State::energy] - Number(0.5) * (u * u) * w[q][State::density];
        Number sum = Number(), weights = Number(), floor = Number();
        for (unsigned int m = 0; m < n_materials; ++m)
          {
            sum += w[q][first_partial_energy + m];
            weights += t.y_k[m][q];
            floor += std::max(w[q][first_partial_density + m], zero) *
                     Number(materials.energy_floor(m));
          }
        // Not where the mixture's internal energy is a small difference of
        // large numbers (dual-energy switch, material_state()).
        Number accept = greater(weights, tiny) *
                        greater(rho_e - floor,
                                Number(materials.dual_energy_threshold) *
                                  (w[q][State::energy] - floor));
        const Number dp = select(accept, (rho_e - sum) / weights);
        // Where the reset would take a present material out of its EOS's
        // admissible set (an oscillating kinetic energy makes the pointwise
        // mixture energy unreliable), the energies stay as they are and the
        // limiter works on the cell.
        for (unsigned int m = 0; m < n_materials; ++m)
          {
            const Number e_new =
              (w[q][first_partial_energy + m] + dp * t.y_k[m][q]) /
              std::max(w[q][first_partial_density + m], tiny);
            const Number inside = greater(e_new, t.c_k[m][q]);
            accept = std::min(accept, std::max(inside, one - present(q, m)));
          }
        for (unsigned int m = 0; m < n_materials; ++m)
          w[q][first_partial_energy + m] += select(accept, dp * t.y_k[m][q]);
      }

    // Pressure relaxation (A7): damped steps towards p*, in the lanes where
    // every present material has a finite pressure and a positive bulk
    // modulus.
    const Number tolerance(materials.relaxation_tolerance);
    if (materials.exact_relaxation)
      for (unsigned int q = 0; q < n; ++q)
        for (unsigned int v = 0; v < n_simd_lanes; ++v)
          {
            unsigned int index[n_materials], count = 0;
            double       m[n_materials], a[n_materials], e[n_materials];
            for (unsigned int k = 0; k < n_materials; ++k)
              if (w[q][first_volume_fraction + k][v] >= present_fraction() &&
                  w[q][first_partial_density + k][v] > 0.)
                {
                  index[count] = k;
                  m[count]     = w[q][first_partial_density + k][v];
                  a[count]     = w[q][first_volume_fraction + k][v];
                  e[count]     = w[q][first_partial_energy + k][v] / m[count];
                  ++count;
                }
            if (count < 2 ||
                !equilibrate_point(materials,
                                   index,
                                   count,
                                   m,
                                   a,
                                   e,
                                   materials.minimum_volume_fraction))
              continue;
            for (unsigned int i = 0; i < count; ++i)
              {
                w[q][first_volume_fraction + index[i]][v] = a[i];
                w[q][first_partial_energy + index[i]][v]  = m[i] * e[i];
              }
          }
    else
      for (unsigned int it = 0; it < materials.max_relaxation_iterations; ++it)
        {
          material_states(n, states, t);
          for (unsigned int m = 0; m < n_materials; ++m)
            materials.eos[m]->pressure_and_sound_speed(n,
                                                       t.rho_k[m].data(),
                                                       t.e_k[m].data(),
                                                       t.p_k[m].data(),
                                                       t.c_k[m].data());
          bool converged = true;
          for (unsigned int q = 0; q < n; ++q)
            {
              std::array<Number, n_materials> bulk, da;
              Number num = Number(), den = Number(), valid(1.);
              for (unsigned int m = 0; m < n_materials; ++m)
                {
                  const Number is_present = present(q, m);
                  bulk[m] = t.rho_k[m][q] * t.c_k[m][q] * t.c_k[m][q];
                  // A present material with a NaN or non-positive modulus or
                  // pressure leaves the lane alone.
                  const Number usable =
                    greater(bulk[m], tiny) *
                    greater(std::abs(t.p_k[m][q]) + one, zero);
                  valid = std::min(valid, std::max(usable, one - is_present));
                  const Number a_k = select(is_present * usable,
                                            w[q][first_volume_fraction + m]);
                  num +=
                    select(is_present * usable, a_k * t.p_k[m][q] / bulk[m]);
                  den += select(is_present * usable, a_k / bulk[m]);
                }
              valid               = valid * greater(den, tiny);
              const Number p_star = select(valid, num / den);
              // The step, damped per lane to keep every a_k >= a_min.
              Number beta(1.), error = Number();
              for (unsigned int m = 0; m < n_materials; ++m)
                {
                  const Number a_k = w[q][first_volume_fraction + m];
                  da[m]            = select(valid * present(q, m),
                                 a_k * (t.p_k[m][q] - p_star) / bulk[m]);
                  error =
                    std::max(error, std::abs(da[m]) / std::max(a_k, a_min));
                  const Number room = Number(0.9) * (a_k - a_min);
                  beta              = dealii::compare_and_apply_mask<
                    dealii::SIMDComparison::less_than>(
                    da[m],
                    zero,
                    std::min(beta, room / (tiny - da[m])),
                    beta);
                }
              for (unsigned int v = 0; v < n_simd_lanes; ++v)
                converged = converged && !(error[v] > tolerance[v]);
              for (unsigned int m = 0; m < n_materials; ++m)
                {
                  w[q][first_volume_fraction + m] += beta * da[m];
                  w[q][first_partial_energy + m] -= beta * p_star * da[m];
                }
            }
          if (converged)
            break;
        }

    // Energy ceilings (MaterialList::energy_ceiling()): what a present
    // material holds above its ceiling leaves the mixture (the operator
    // adds it up). Not given to the other materials: for the background
    // gas it is the work the relaxation made a solid do on the stand-in for
    // vacuum, and the steel vapour of a gas cell would take it.
    if (materials.has_energy_ceilings())
      {
        material_states(n, states, t);
        for (unsigned int q = 0; q < n; ++q)
          for (unsigned int v = 0; v < n_simd_lanes; ++v)
            for (unsigned int m = 0; m < n_materials; ++m)
              {
                const double ceiling = materials.energy_ceiling(m);
                const double mass    = w[q][first_partial_density + m][v];
                // e_k as the solver sees it: from the partial energy, or
                // from the mixture's where the material is alone.
                if (w[q][first_volume_fraction + m][v] >= present_fraction() &&
                    mass > 0. && t.e_k[m][q][v] > ceiling)
                  {
                    w[q][State::energy][v] -= mass * (t.e_k[m][q][v] - ceiling);
                    w[q][first_partial_energy + m][v] = mass * ceiling;
                  }
              }
      }

    for (unsigned int q = 0; q < n; ++q)
      for (unsigned int v = 0; v < n_simd_lanes; ++v)
        {
          bool finite = true;
          for (unsigned int c = 0; c < n_components; ++c)
            finite = finite && std::isfinite(w[q][c][v]);
          if (!finite)
            for (unsigned int p = 0; p < n; ++p)
              for (unsigned int c = 0; c < n_components; ++c)
                w[p][c][v] = input_states[p][c][v];
        }
  }


  template <int dim, int n_materials_>
  bool
  MultiMaterialSystem<dim, n_materials_>::interface_pair(const double *w_mean,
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



  template <int dim, int n_materials_>
  double
  MultiMaterialSystem<dim, n_materials_>::sharpened_profile_mean(
    const double      *w_mean,
    const unsigned int a,
    const unsigned int b) const
  {
    const double floor = present_fraction();
    const double sum =
      w_mean[first_volume_fraction + a] + w_mean[first_volume_fraction + b];
    return (w_mean[first_volume_fraction + a] - floor) / (sum - 2. * floor);
  }



  template <int dim, int n_materials_>
  void
  MultiMaterialSystem<dim, n_materials_>::sharpened_states(const double *w_mean,
                                                           const unsigned int a,
                                                           const unsigned int b,
                                                           const unsigned int n,
                                                           const double *phi,
                                                           double *states) const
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
    const double rest_per_mass =
      (w_mean[State::energy] - kinetic - internal) / w_mean[State::density];
    for (unsigned int q = 0; q < n; ++q)
      {
        double *w = states + q * n_components;
        for (unsigned int m = 0; m < n_materials; ++m)
          {
            w[first_volume_fraction + m] = w_mean[first_volume_fraction + m];
            w[first_partial_density + m] = w_mean[first_partial_density + m];
            w[first_partial_energy + m]  = w_mean[first_partial_energy + m];
          }
        const double a_a = floor + (sum - 2. * floor) * phi[q];
        for (const auto &[m, a_m] :
             {std::pair(a, a_a), std::pair(b, sum - a_a)})
          {
            const double ratio = a_m / w_mean[first_volume_fraction + m];
            w[first_volume_fraction + m] = a_m;
            w[first_partial_density + m] *= ratio;
            w[first_partial_energy + m] *= ratio;
          }
        double rho = 0., energy = 0.;
        for (unsigned int m = 0; m < n_materials; ++m)
          {
            rho += w[first_partial_density + m];
            energy += w[first_partial_energy + m];
          }
        energy += rest_per_mass * rho;
        w[State::density] = rho;
        for (unsigned int d = 0; d < dim; ++d)
          {
            w[State::first_momentum + d] = rho * u[d];
            energy += 0.5 * rho * u[d] * u[d];
          }
        w[State::energy] = energy;
      }
  }


#define REGOLITH_INSTANTIATE(dim, n)                                            \
  template bool MultiMaterialSystem<dim, n>::is_admissible(const double *)      \
    const;                                                                      \
  template typename MultiMaterialSystem<dim, n>::Margin                         \
  MultiMaterialSystem<dim, n>::admissibility_margin(const double *) const;      \
  template bool   MultiMaterialSystem<dim, n>::is_inside(const double *,        \
                                                       const Margin &) const; \
  template double MultiMaterialSystem<dim, n>::linear_bounds_factor(            \
    const double *,                                                             \
    const double *) const;                                                      \
  template bool MultiMaterialSystem<dim, n>::repair_mean(double *) const;       \
  template void MultiMaterialSystem<dim, n>::relax(unsigned int,                \
                                                   StateTensor *) const;        \
  template void MultiMaterialSystem<dim, n>::raise_to_wave_speed_bound(         \
    unsigned int,                                                               \
    Thermodynamics &,                                                           \
    const Number *,                                                             \
    Number *) const;                                                            \
  template void MultiMaterialSystem<dim, n>::frozen_sound_speed(                \
    unsigned int,                                                               \
    const Thermodynamics &,                                                     \
    Number *) const;                                                            \
  template bool MultiMaterialSystem<dim, n>::interface_pair(const double *,     \
                                                            unsigned int &,     \
                                                            unsigned int &)     \
    const;                                                                      \
  template double MultiMaterialSystem<dim, n>::sharpened_profile_mean(          \
    const double *,                                                             \
    unsigned int,                                                               \
    unsigned int) const;                                                        \
  template void MultiMaterialSystem<dim, n>::sharpened_states(const double *,   \
                                                              unsigned int,     \
                                                              unsigned int,     \
                                                              unsigned int,     \
                                                              const double *,   \
                                                              double *) const;
  REGOLITH_INSTANTIATE(1, 1)
  REGOLITH_INSTANTIATE(1, 2)
  REGOLITH_INSTANTIATE(1, 3)
  REGOLITH_INSTANTIATE(2, 1)
  REGOLITH_INSTANTIATE(2, 2)
  REGOLITH_INSTANTIATE(2, 3)
  REGOLITH_INSTANTIATE(3, 1)
  REGOLITH_INSTANTIATE(3, 2)
  REGOLITH_INSTANTIATE(3, 3)
#undef REGOLITH_INSTANTIATE
} // namespace regolith::physics
