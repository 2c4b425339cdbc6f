// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// MultiMaterialSystem::relax(): the pointwise update after every stage
// (unresolved materials at the others' pressure, the energy reset, the
// pressure relaxation of the seed paper's A7 or its exact equilibrium, the
// energy ceilings; doc/multimaterial.md), compiled once per dimension and
// number of materials.
#include <regolith/physics/multimaterial_system.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "multimaterial_internal.h"

namespace regolith::physics
{
  using detail::greater;
  using detail::resolved_fraction_of;
  using detail::select;

  namespace
  {
    using Number = VectorizedNumber;

    /**
     * The equilibrium of @p n present materials at one point (masses m,
     * volume fractions a summing to S, specific energies e): the pressure p
     * at which every material, moved along e_k + p/rho_k = e_k0 +
     * p/rho_k0, has p_k(rho_k, e_k) = p, and sum m_k/rho_k = S. Then
     * sum m_k e_k is unchanged exactly (the work p sum dV_k vanishes).
     * Regula falsi (Illinois) on p between the lowest and highest pressure
     * (every material expands at the one, is compressed at the other),
     * and per material on log rho (a porous material at its distension
     * alpha, MaterialList::pressure()). Returns false (nothing changed) if
     * a pressure is not a number or the result is not an admissible
     * equilibrium.
     */
    bool
    equilibrate_point(const MaterialList &materials,
                      const unsigned int *index,
                      const unsigned int  n,
                      const double       *m,
                      double             *a,
                      double             *e,
                      const double       *alpha,
                      const double        a_min)
    {
      constexpr unsigned int max_n          = 8;
      constexpr double       minus_infinity = -1e300;
      double                 rho0[max_n], rho[max_n], sum = 0.;
      double p_lo = std::numeric_limits<double>::max(), p_hi = -p_lo;
      for (unsigned int i = 0; i < n; ++i)
        {
          rho0[i] = m[i] / a[i];
          const double p =
            materials.pressure(index[i], rho0[i], e[i], alpha[i]);
          if (!std::isfinite(p))
            return false;
          p_lo = std::min(p_lo, p);
          p_hi = std::max(p_hi, p);
          sum += a[i];
        }
      if (!(p_hi > p_lo))
        return true;
      const double spread = p_hi - p_lo;
      // rho_k at pressure p: G(rho) = p_k(rho, e_k0 - p (1/rho - 1/rho_k0))
      // - p rises with rho; below e_min it counts as -infinity.
      const auto material_density = [&](const unsigned int i, const double p) {
        const unsigned int k = index[i];
        const auto         G = [&](const double log_r) {
          const double r   = std::exp(log_r);
          const double e_r = e[i] - p * (1. / r - 1. / rho0[i]);
          if (!(e_r > materials.minimum_internal_energy(k, r, alpha[i])))
            return minus_infinity;
          const double g = materials.pressure(k, r, e_r, alpha[i]) - p;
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
        // Compressed to m_k / a_min and still below p: that density (the
        // volume floor). Expanded without end and still above p (a gas at
        // p <= 0): no density holds p.
        if ((g_lo < 0.) == (g_hi < 0.))
          return g_hi < 0. ? std::exp(hi) :
                             std::numeric_limits<double>::quiet_NaN();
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
      double f_hi = F(p_hi), f_lo = F(p_lo), p = p_lo;
      if (!std::isfinite(f_hi))
        return false;
      // The lowest pressure may be one another material cannot hold (a
      // solid at its pressure floor of 0 beside a gas, which holds no
      // p <= 0): the bracket starts from the lowest pressure above it
      // that every material can hold, found by doubling steps from p_lo.
      if (!std::isfinite(f_lo))
        {
          const double width = p_hi - p_lo;
          double       step  = 1e-15 * width;
          for (; step < width && !std::isfinite(f_lo); step *= 2.)
            f_lo = F(p_lo + step);
          if (!std::isfinite(f_lo))
            return false;
          p_lo += step / 2.;
        }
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
      if (!std::isfinite(F(p)))
        return false;
      // Volume fractions scaled to sum S exactly, then the energies along
      // the path: sum m_k e_k changes by -p (S - S) = 0 to round-off.
      double volume = 0.;
      for (unsigned int i = 0; i < n; ++i)
        volume += m[i] / rho[i];
      double a_new[max_n], e_new[max_n];
      for (unsigned int i = 0; i < n; ++i)
        {
          a_new[i] = std::max(m[i] / rho[i] * sum / volume, a_min);
          e_new[i] = e[i] - p * (a_new[i] - a[i]) / m[i];
        }
      // Taken only where it is one: every material that stays present
      // admissible, and at one pressure (within 1e-6 of the pressures'
      // initial spread) where two or more stay. A gas trace that came in
      // with a negative energy may leave, squeezed below the presence
      // fraction by a compressed solid. A pressure floor or a flat EOS can
      // leave the bracket without a root; the point then stays as it is.
      const double tolerance = 1e-6 * spread + 1e-12 * std::abs(p);
      unsigned int staying   = 0;
      for (unsigned int i = 0; i < n; ++i)
        {
          if (!std::isfinite(a_new[i]) || !std::isfinite(e_new[i]))
            return false;
          // Only a gas that came in inadmissible leaves so (a condensed
          // one squeezed to a_min would be a spray at 10^8 times its
          // density; an admissible gas keeps its volume).
          if (a_new[i] < materials.present_fraction() &&
              (materials.eos[index[i]]->is_condensed() ||
               e[i] > materials.minimum_internal_energy(index[i],
                                                        rho0[i],
                                                        alpha[i])))
            return false;
          staying += a_new[i] >= materials.present_fraction() ? 1 : 0;
        }
      for (unsigned int i = 0; i < n; ++i)
        if (a_new[i] >= materials.present_fraction())
          {
            const double r = m[i] / a_new[i];
            if (!(e_new[i] >
                  materials.minimum_internal_energy(index[i], r, alpha[i])))
              return false;
            if (staying > 1 &&
                !(std::abs(materials.pressure(index[i], r, e_new[i], alpha[i]) -
                           p) <= tolerance))
              return false;
          }
      for (unsigned int i = 0; i < n; ++i)
        {
          a[i] = a_new[i];
          e[i] = e_new[i];
        }
      return true;
    }
  } // namespace


  template <int dim, int n_materials_, bool strength_>
  void
  MultiMaterialSystem<dim, n_materials_, strength_>::relax(const unsigned int n,
                                                           StateTensor *w) const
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
        materials.pressure(m,
                           n,
                           t.rho_k[m].data(),
                           t.e_k[m].data(),
                           t.p_k[m].data(),
                           t.distension(materials, m));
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
          rho_fill[m]  = materials.reference_density(m);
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
          materials.internal_energy(m,
                                    n,
                                    t.rho_k[m].data(),
                                    t.p.data(),
                                    e_ghost.data(),
                                    t.distension(materials, m));
          materials.minimum_internal_energy(m,
                                            n,
                                            t.rho_k[m].data(),
                                            e_roundtrip.data(),
                                            t.distension(materials, m));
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
        const Number *alpha = t.distension(materials, m);
        materials.pressure_and_sound_speed(m,
                                           n,
                                           t.rho_k[m].data(),
                                           t.e_k[m].data(),
                                           t.p_k[m].data(),
                                           t.c_k[m].data(),
                                           alpha);
        // dp_k/de_k at constant rho_k (= rho_k Gamma_k) by a difference.
        // The step is large (1e-4 relative): the weights need a few digits,
        // while a step near sqrt(eps) turns the rounding of p_k into 1e-9
        // relative noise in dp_k/de_k, which differs wherever the input
        // differs in its last bit (e.g. between rank counts, from the order
        // of the face sums), and the ceilings and THINC then amplify it.
        for (unsigned int q = 0; q < n; ++q)
          e_ghost[q] =
            t.e_k[m][q] + Number(1e-4) * (std::abs(t.e_k[m][q]) +
                                          t.c_k[m][q] * t.c_k[m][q] + one);
        materials.pressure(m,
                           n,
                           t.rho_k[m].data(),
                           e_ghost.data(),
                           p_ghost.data(),
                           alpha);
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
        materials.minimum_internal_energy(m,
                                          n,
                                          t.rho_k[m].data(),
                                          t.c_k[m].data(),
                                          alpha);
      }
    for (unsigned int q = 0; q < n; ++q)
      {
        const auto   u     = velocity<dim>(w[q]);
        const Number rho_e = w[q][State::energy] -
                             Number(0.5) * (u * u) * w[q][State::density] -
                             stored_energy(w[q]);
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
            double       m[n_materials], a[n_materials], e[n_materials],
              alpha[n_materials];
            for (unsigned int k = 0; k < n_materials; ++k)
              if (w[q][first_volume_fraction + k][v] >= present_fraction() &&
                  w[q][first_partial_density + k][v] > 0.)
                {
                  index[count] = k;
                  m[count]     = w[q][first_partial_density + k][v];
                  a[count]     = w[q][first_volume_fraction + k][v];
                  e[count]     = w[q][first_partial_energy + k][v] / m[count];
                  alpha[count] = 1.;
                  if constexpr (strength_)
                    alpha[count] = 1. / (1. - porosity_at(w[q], k)[v]);
                  ++count;
                }
            if (count < 2 ||
                !equilibrate_point(materials,
                                   index,
                                   count,
                                   m,
                                   a,
                                   e,
                                   alpha,
                                   materials.minimum_volume_fraction))
              continue;
            for (unsigned int i = 0; i < count; ++i)
              {
                w[q][first_volume_fraction + index[i]][v] = a[i];
                w[q][first_partial_energy + index[i]][v]  = m[i] * e[i];
              }
          }
    else
      {
        // Lanes that have converged stop (active = 0), so that a point's
        // result does not depend on the other points of its batch.
        static thread_local dealii::AlignedVector<Number> active;
        if (active.size() < n)
          active.resize(n);
        for (unsigned int q = 0; q < n; ++q)
          active[q] = one;
        for (unsigned int it = 0; it < materials.max_relaxation_iterations;
             ++it)
          {
            material_states(n, states, t);
            for (unsigned int m = 0; m < n_materials; ++m)
              materials.pressure_and_sound_speed(m,
                                                 n,
                                                 t.rho_k[m].data(),
                                                 t.e_k[m].data(),
                                                 t.p_k[m].data(),
                                                 t.c_k[m].data(),
                                                 t.distension(materials, m));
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
                beta = beta * active[q];
                for (unsigned int m = 0; m < n_materials; ++m)
                  {
                    w[q][first_volume_fraction + m] += beta * da[m];
                    w[q][first_partial_energy + m] -= beta * p_star * da[m];
                  }
                // This step was the lane's last where it met the tolerance.
                active[q] = active[q] * greater(error, tolerance);
                for (unsigned int v = 0; v < n_simd_lanes; ++v)
                  converged = converged && !(active[q][v] > 0.);
              }
            if (converged)
              break;
          }
      }

    // Energy ceilings (MaterialList::energy_ceiling()): what a present
    // material holds above its ceiling leaves the mixture (the operator
    // adds it up), or, with ceiling_energy_kept, goes back to the point's
    // resolved materials: for the background gas it is the work the
    // relaxation made a solid do on the stand-in for vacuum (removed, the
    // standoff burst lost 58 % of its 190 kt in 0.85 ms). Traces take none
    // (a trace of steel vapour would take it all).
    if (materials.has_energy_ceilings())
      {
        material_states(n, states, t);
        for (unsigned int q = 0; q < n; ++q)
          for (unsigned int v = 0; v < n_simd_lanes; ++v)
            {
              double excess = 0., receiving = 0.;
              bool   over[n_materials];
              for (unsigned int m = 0; m < n_materials; ++m)
                {
                  const double ceiling = materials.energy_ceiling(m);
                  const double mass    = w[q][first_partial_density + m][v];
                  // e_k as the solver sees it: from the partial energy, or
                  // from the mixture's where the material is alone.
                  over[m] =
                    w[q][first_volume_fraction + m][v] >= present_fraction() &&
                    mass > 0. && t.e_k[m][q][v] > ceiling;
                  if (over[m])
                    {
                      excess += mass * (t.e_k[m][q][v] - ceiling);
                      w[q][first_partial_energy + m][v] = mass * ceiling;
                    }
                }
              if (!(excess > 0.))
                continue;
              // Given to the resolved materials below their ceilings, by
              // mass, each up to its ceiling.
              const auto receives = [&](const unsigned int m) {
                return materials.ceiling_energy_kept && !over[m] &&
                       w[q][first_partial_density + m][v] > 0. &&
                       w[q][first_volume_fraction + m][v] >=
                         resolved_fraction_of(materials, m);
              };
              for (unsigned int m = 0; m < n_materials; ++m)
                if (receives(m))
                  receiving += w[q][first_partial_density + m][v];
              double given = 0.;
              for (unsigned int m = 0; m < n_materials && receiving > 0.; ++m)
                if (receives(m))
                  {
                    const double mass = w[q][first_partial_density + m][v];
                    const double room =
                      mass * (materials.energy_ceiling(m) - t.e_k[m][q][v]);
                    const double share =
                      std::min(excess * mass / receiving, std::max(room, 0.));
                    w[q][first_partial_energy + m][v] += share;
                    given += share;
                  }
              w[q][State::energy][v] -= excess - given;
            }
      }

    if constexpr (strength_)
      return_to_yield(n, w);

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


  template <int dim, int n_materials_, bool strength_>
  void
  MultiMaterialSystem<dim, n_materials_, strength_>::return_to_yield(
    const unsigned int n,
    StateTensor       *w) const
  {
    // One batched call of the material's constitutive model per material
    // (the code of the material-point driver) with a zero step: the model
    // restores det B'e = 1 and returns B'e to its yield surface; the
    // stored energy that releases is dissipated into the material's energy
    // (doc/solids.md). Scratch sized once per thread.
    static thread_local std::vector<material::PointState>    states;
    static thread_local std::vector<material::PointResponse> responses;
    static thread_local std::vector<material::Kinematics>    kinematics;
    static thread_local std::vector<double>                  rho, e, W;
    static thread_local std::vector<char>                    carrying;
    static thread_local std::vector<std::pair<unsigned int, unsigned int>>
                 where;
    const size_t capacity = std::size_t(n) * n_simd_lanes;
    if (states.size() < capacity)
      {
        states.resize(capacity);
        responses.resize(capacity);
        kinematics.resize(capacity);
        rho.resize(capacity);
        e.resize(capacity);
        W.resize(capacity);
        carrying.resize(capacity);
        where.resize(capacity);
      }
    for (unsigned int m = 0; m < n_materials; ++m)
      {
        // History of material m: B'e, then eps_p, phi, B, G, D, eps_c per
        // mass (physics::MultiMaterialLayout).
        const unsigned int h     = first_history + m * n_history,
                           h_eps = h + n_distortion, h_phi = h_eps + 1,
                           h_B = h_eps + 2, h_G = h_eps + 3, h_D = h_eps + 4,
                           h_C = h_eps + 5;
        const bool   porous    = materials.is_porous(m);
        const double G_initial = materials.shear_modulus(m);
        unsigned int count     = 0;
        for (unsigned int q = 0; q < n; ++q)
          for (unsigned int v = 0; v < n_simd_lanes; ++v)
            {
              const double a_k  = w[q][first_volume_fraction + m][v];
              const double mass = w[q][first_partial_density + m][v];
              dealii::SymmetricTensor<2, 3> B;
              for (unsigned int j = 0; j < n_distortion; ++j)
                B[distortion_row(j)][distortion_column(j)] =
                  w[q][h + j][v] / mass;
              double H_q[std::max(n_distortion, 1u)];
              for (unsigned int j = 0; j < n_distortion; ++j)
                H_q[j] = w[q][h + j][v];
              const double det = dealii::determinant(B);
              const bool   solid =
                mass > 0. && materials.carries_stress(m, a_k, mass) &&
                distortion_is_positive_definite(H_q, n_distortion);
              // A porous material compacts wherever it is resolved, with or
              // without strength.
              const bool compacts =
                porous && mass > 0. && a_k >= materials.resolved_fraction(m);
              if (!solid)
                {
                  // A fluid, or a solid unresolved or fragmented here:
                  // stress-free (B'e = I per mass) at its initial G, its
                  // plastic strain kept.
                  for (unsigned int j = 0; j < n_distortion; ++j)
                    w[q][h + j][v] = distortion_row(j) == distortion_column(j) ?
                                       std::max(mass, 0.) :
                                       0.;
                  w[q][h_G][v] = std::max(mass, 0.) * G_initial;
                  if (!compacts)
                    continue;
                }
              // Every field from this point's state (the scratch holds the
              // last batch's points otherwise).
              material::PointState &state = states[count];
              state                       = material::PointState();
              // The isochoric B'e (physics::distortion_determinant()): its
              // stored energy is the solver's, and restoring det B'e = 1
              // releases nothing.
              state.distortion        = solid ? B / std::cbrt(det) :
                                                dealii::SymmetricTensor<2, 3>(
                                           dealii::unit_symmetric_tensor<3>());
              state.plastic_strain    = w[q][h_eps][v] / mass;
              state.compaction_strain = w[q][h_C][v] / mass;
              state.porosity          = porosity_at(w[q], m)[v];
              state.breakage          = std::max(w[q][h_B][v] / mass, 0.);
              rho[count]              = mass / a_k;
              W[count] = solid ? 0.5 * shear_modulus_at(w[q], m)[v] *
                                   (dealii::trace(state.distortion) - 3.) :
                                 0.;
              e[count] = w[q][first_partial_energy + m][v] / mass +
                         W[count] / rho[count];
              state.density = rho[count];
              // ln(V/V0) of the material from its reference state (the
              // porous reference density, at rest): a function of the
              // density alone, so no history (epsilon-alpha's crush curve;
              // the other models do not read it).
              state.volumetric_strain =
                std::log(materials.reference_density(m) / rho[count]);
              state.internal_energy = e[count];
              state.dissipation     = 0.;
              carrying[count]       = solid;
              where[count]          = {q, v};
              ++count;
            }
        if (count == 0)
          continue;
        materials.solids[m]->constitutive_model().update(count,
                                                         kinematics.data(),
                                                         rho.data(),
                                                         e.data(),
                                                         states.data(),
                                                         responses.data());
        for (unsigned int i = 0; i < count; ++i)
          {
            const auto [q, v] = where[i];
            const double mass = w[q][first_partial_density + m][v];
            const auto  &B    = states[i].distortion;
            const double G    = responses[i].shear_modulus;
            // The stored energy after the update, as the solver measures it
            // (the point's G from the model, the returned isochoric B'e).
            const double W_new =
              carrying[i] ? 0.5 * G * (dealii::trace(B) - 3.) : 0.;
            if (!std::isfinite(W_new) || !std::isfinite(states[i].porosity) ||
                !std::isfinite(states[i].breakage) ||
                !std::isfinite(responses[i].dissipation_increment))
              continue;
            if (carrying[i])
              {
                // Without strength (molten: G = 0) it is stress-free, B'e = I.
                for (unsigned int j = 0; j < n_distortion; ++j)
                  w[q][h + j][v] =
                    mass * (G > 0. ?
                              B[distortion_row(j)][distortion_column(j)] :
                            distortion_row(j) == distortion_column(j) ? 1. :
                                                                        0.);
                w[q][h_G][v] = mass * G;
              }
            w[q][h_eps][v] = mass * states[i].plastic_strain;
            w[q][h_C][v]   = mass * states[i].compaction_strain;
            if (porous)
              {
                w[q][h_phi][v] = mass * states[i].porosity;
                w[q][h_B][v]   = mass * states[i].breakage;
              }
            w[q][h_D][v] += mass * responses[i].dissipation_increment;
            // The stored energy released (W - W') heats the material.
            w[q][first_partial_energy + m][v] +=
              w[q][first_volume_fraction + m][v] * (W[i] - W_new);
          }
      }
  }


#define REGOLITH_INSTANTIATE(dim, n, s)                             \
  template void MultiMaterialSystem<dim, n, s>::relax(unsigned int, \
                                                      StateTensor *) const;
  REGOLITH_FOR_EACH_MULTIMATERIAL_SYSTEM(REGOLITH_INSTANTIATE)
#undef REGOLITH_INSTANTIATE
} // namespace regolith::physics
