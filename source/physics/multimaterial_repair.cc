// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// MultiMaterialSystem::repair_mean(): cell means with a material outside
// its admissible set that the limiter can repair (doc/multimaterial.md,
// "Repairing a cell mean"), compiled once per dimension and number of
// materials.
#include <regolith/physics/multimaterial_system.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "multimaterial_internal.h"

namespace regolith::physics
{
  using detail::resolved_fraction_of;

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
      const auto alpha_of = [&](const unsigned int j, const double *w) {
        return 1. / (1. - porosity(materials, layout, j, w));
      };
      const auto admissible = [&](const double *w) {
        for (unsigned int j = 0; j < layout.n_materials; ++j)
          {
            const double a_j = w[layout.volume_fraction(j)],
                         m_j = w[layout.partial_density(j)];
            if (a_j >= a_present &&
                (!(m_j > 0.) || !materials.is_admissible(j,
                                                         m_j / a_j,
                                                         energy_of(j, w),
                                                         alpha_of(j, w))))
              return false;
          }
        return true;
      };
      bool changed = false;
      for (unsigned int m = 0; m < layout.n_materials; ++m)
        {
          const double a_k = w_m[layout.volume_fraction(m)],
                       m_k = w_m[layout.partial_density(m)];
          if (!materials.eos[m]->is_condensed() || !(a_k >= a_present) ||
              !(m_k > 0.))
            continue;
          const double rho_k = m_k / a_k, rho0 = materials.reference_density(m),
                       e_k = energy_of(m, w_m), alpha = alpha_of(m, w_m);
          if (!(rho_k > rho0) || !std::isfinite(e_k) ||
              materials.is_admissible(m, rho_k, e_k, alpha))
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
          const double a_d     = w_m[layout.volume_fraction(donor)],
                       m_d     = w_m[layout.partial_density(donor)];
          const double alpha_d = alpha_of(donor, w_m);
          if (!(a_d >= resolved_fraction_of(materials, donor)) ||
              !materials.is_admissible(donor,
                                       m_d / a_d,
                                       energy_of(donor, w_m),
                                       alpha_d))
            continue;
          const double p_ref =
            std::max(materials.pressure(donor,
                                        m_d / a_d,
                                        energy_of(donor, w_m),
                                        alpha_d),
                     0.);
          const auto e_at = [&](const double r) {
            return e_k - p_ref * (1. / r - 1. / rho_k);
          };
          const auto inside = [&](const double r) {
            const double e     = e_at(r),
                         e_min = materials.minimum_internal_energy(m, r, alpha);
            return e > e_min + 1e-6 * std::abs(e_min) &&
                   materials.is_admissible(m, r, e, alpha);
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
          if (materials.pressure(m, top, e_at(top), alpha) > p_ref)
            {
              lo = rho0, hi = top;
              for (unsigned int it = 0; it < 60; ++it)
                {
                  const double mid = 0.5 * (lo + hi);
                  (materials.pressure(m, mid, e_at(mid), alpha) > p_ref ? hi :
                                                                          lo) =
                    mid;
                }
              r = hi;
            }
          const double da = m_k / r - a_k;
          if (!(a_d - da >= resolved_fraction_of(materials, donor)))
            continue;
          std::array<double, 64> trial;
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
          const double a_k   = w[layout.volume_fraction(m)],
                       m_k   = w[layout.partial_density(m)];
          const double alpha = 1. / (1. - porosity(materials, layout, m, w));
          double       lo, hi;
          materials.trace_density_range(m, lo, hi);
          if (!materials.eos[m]->is_condensed() ||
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
          if (!materials.is_admissible(m, rho, e_k, alpha))
            rho = materials.reference_density(m);
          const double da = m_k / rho - a_k;
          if (!(m_l > 0.) || !materials.is_admissible(m, rho, e_k, alpha) ||
              !(a_l - da >= resolved_fraction_of(materials, largest)))
            continue;
          const double e_l = w[layout.partial_energy(largest)] / m_l;
          const double p_l =
            std::max(materials.pressure(
                       largest,
                       m_l / a_l,
                       e_l,
                       1. / (1. - porosity(materials, layout, largest, w))),
                     0.);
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



  template <int dim, int n_materials_, bool strength_>
  bool
  MultiMaterialSystem<dim, n_materials_, strength_>::repair_mean(
    double *w_mean) const
  {
    const double a_present = present_fraction();
    const bool given = give_volume_to_dense_sprays(materials, layout(), w_mean);
    const bool expanded =
      expand_compressed_condensed(materials, layout(), w_mean) || given;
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
        const double e_k = energy_of(m, w), alpha = distension_of(m, w);
        if (m_k > 0. && materials.is_admissible(m, m_k / a_k, e_k, alpha))
          {
            if (a_k >= a_resolved[m])
              {
                p_sum += a_k * materials.pressure(m, m_k / a_k, e_k, alpha);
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
          const double alpha = distension_of(m, w);
          double       lo, hi;
          materials.trace_density_range(m, lo, hi);
          const double most  = m_k / materials.minimum_volume_fraction;
          double       rho_k = std::min({std::max(m_k / a_k, lo), hi, most});
          double       e_k = materials.internal_energy(m, rho_k, p_ref, alpha);
          if (!(e_k > materials.minimum_internal_energy(m, rho_k, alpha)) &&
              materials.eos[m]->is_condensed())
            {
              rho_k = std::min(materials.reference_density(m), most);
              e_k   = materials.internal_energy(m, rho_k, p_ref, alpha);
            }
          const double e_min =
            materials.minimum_internal_energy(m, rho_k, alpha);
          if (!std::isfinite(e_k) || !(e_k > e_min))
            e_k = e_min + 1e-6 * (std::abs(e_min) + 1.);
          if (!materials.is_admissible(m, rho_k, e_k, alpha))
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



#define REGOLITH_INSTANTIATE(dim, n, s) \
  template bool MultiMaterialSystem<dim, n, s>::repair_mean(double *) const;
  REGOLITH_FOR_EACH_MULTIMATERIAL_SYSTEM(REGOLITH_INSTANTIATE)
#undef REGOLITH_INSTANTIATE
} // namespace regolith::physics
