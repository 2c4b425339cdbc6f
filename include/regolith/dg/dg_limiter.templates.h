// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/polynomial.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/distributed/tria_base.h>

#include <regolith/dg/dg_operator.templates.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace regolith::dg
{
  /// Materials whose distortion the limiter bounds (at least 1, for the
  /// size of a scratch array).
  template <typename System>
  constexpr unsigned int
  n_bounded_materials()
  {
    if constexpr (System::has_strength)
      return System::n_materials;
    else
      return 1;
  }


  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::setup_limiter()
  {
    const auto &dof_handler = matrix_free.get_dof_handler();
    blending.reinit(dof_handler.get_triangulation().n_active_cells());
    const unsigned int n = dealii::Utilities::pow(k + 1, dim);
    for (auto *v : {&node_rho, &node_e, &node_p, &node_c, &modes})
      v->resize(n);
    node_states.resize(n * n_components);
    node_p.resize(n * System::n_indicator_quantities);
    for (auto *v : {&thinc_weights, &thinc_phi})
      v->resize(n);
    thinc_states.resize(n * n_components);
    thinc_values.resize(n * n_components);
    thinc_dofs.resize(n * n_components);
    if (k == 0)
      return;

    // max over [0, 1] of sum_q |l_q(x)|, l_q the Lagrange polynomials of
    // the k + 1 Gauss points, sampled finely (largest at the end points).
    {
      const dealii::QGauss<1> gauss(k + 1);
      double                  largest = 1.;
      for (unsigned int s = 0; s <= 1000; ++s)
        {
          const double x   = s / 1000.;
          double       sum = 0.;
          for (unsigned int q = 0; q <= k; ++q)
            {
              double l = 1.;
              for (unsigned int r = 0; r <= k; ++r)
                if (r != q)
                  l *= (x - gauss.point(r)[0]) /
                       (gauss.point(q)[0] - gauss.point(r)[0]);
              sum += std::abs(l);
            }
          largest = std::max(largest, sum);
        }
      gauss_extrapolation = std::pow(largest, dim);
    }

    // V_ij = prod_d L_{j_d}(x_i,d): Legendre modes at the nodes (the
    // support points of FE_DGQ, in its lexicographic order). deal.II's
    // Polynomials::Legendre are orthonormal on [0, 1] itself: evaluated at
    // the unit coordinate, not at 2x - 1.
    const auto &points =
      dof_handler.get_fe().base_element(0).get_unit_support_points();
    std::vector<dealii::Polynomials::Polynomial<double>> legendre;
    for (unsigned int j = 0; j <= k; ++j)
      legendre.push_back(dealii::Polynomials::Legendre(j));
    dealii::FullMatrix<double> vandermonde(n, n);
    mode_degree.assign(n, 0);
    for (unsigned int j = 0; j < n; ++j)
      {
        unsigned int                  index = j;
        std::array<unsigned int, dim> jd;
        for (unsigned int d = 0; d < dim; ++d, index /= (k + 1))
          {
            jd[d]          = index % (k + 1);
            mode_degree[j] = std::max(mode_degree[j], jd[d]);
          }
        for (unsigned int i = 0; i < n; ++i)
          {
            double value = 1.;
            for (unsigned int d = 0; d < dim; ++d)
              value *= legendre[jd[d]].value(points[i][d]);
            vandermonde(i, j) = value;
          }
      }
    inverse_vandermonde.reinit(n, n);
    inverse_vandermonde.invert(vandermonde);
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::limit(VectorType &solution) const
  {
    const LimiterSettings &limiter = settings.limiter;
    if (!limiter.positivity && !limiter.density_bounds &&
        !(limiter.shock_capturing && k > 0) && !(System::has_strength && k > 0))
      return;
    if (limiter.density_bounds)
      compute_density_means(solution);

    MassEvaluation     phi(matrix_free, 0, 1);
    const unsigned int n    = dealii::Utilities::pow(k + 1, dim);
    const unsigned int n_qm = phi.n_q_points;
    blending                = 0.f;

    // Smoothness threshold and sharpness of Hennemann et al. (2021), eq. 37.
    const double threshold = 0.5 * std::pow(10., -1.8 * std::pow(k + 1., 0.25));
    const double sharpness = 9.21024;

    for (unsigned int cell = 0; cell < matrix_free.n_cell_batches(); ++cell)
      {
        phi.reinit(cell);
        phi.read_dof_values(solution);
        phi.evaluate(dealii::EvaluationFlags::values);
        StateTensor mean;
        Number      volume = Number();
        for (unsigned int q = 0; q < n_qm; ++q)
          {
            const Number weight = phi.JxW(q) * radius(phi, q);
            mean += phi.get_value(q) * weight;
            volume += weight;
          }
        mean /= volume;
        Number            *dofs = phi.begin_dof_values();
        const unsigned int n_lanes =
          matrix_free.n_active_entries_per_cell_batch(cell);

        // The distortion limiter's bounds: per lane and material with
        // strength, the largest isochoric trace of H at the Gauss points
        // (where the relaxation returned B'e to its yield surface).
        double distortion_bounds[n_simd_lanes][n_bounded_materials<System>()];
        (void)distortion_bounds;
        if constexpr (System::has_strength)
          if (k > 0)
            for (unsigned int m = 0; m < System::n_materials; ++m)
              if (system.has_distortion(m))
                for (unsigned int v = 0; v < n_lanes; ++v)
                  {
                    double bound = 3.;
                    for (unsigned int q = 0; q < n_qm; ++q)
                      {
                        const auto w_q = phi.get_value(q);
                        double     H[System::n_distortion];
                        for (unsigned int j = 0; j < System::n_distortion; ++j)
                          H[j] = w_q[System::first_history +
                                     m * System::n_history + j][v];
                        const double trace =
                          physics::isochoric_trace(H, System::n_distortion);
                        if (std::isfinite(trace))
                          bound = std::max(bound, trace);
                      }
                    distortion_bounds[v][m] = bound;
                  }

        // Per lane: the cell mean, and whether it is admissible at all
        // (an inadmissible mean that the system cannot repair is left to
        // the unphysical-state guard). Lanes at and above n_lanes of a
        // partially filled batch hold no cell and are not touched.
        double w_mean[n_simd_lanes][n_components];
        bool   good_mean[n_simd_lanes];
        bool   any_good = false;
        for (unsigned int v = 0; v < n_lanes; ++v)
          {
            for (unsigned int c = 0; c < n_components; ++c)
              w_mean[v][c] = mean[c][v];
            good_mean[v] = system.is_admissible(w_mean[v]);
            if constexpr (System::has_trace_materials)
              {
                // The mean of admissible points need not be admissible
                // (a trace present at the mean only), and a trace just
                // below the presence fraction at the mean can be present
                // at a point by round-off: repaired at the mean, and the
                // polynomial shifted by the change (a nodal basis sums
                // to one), so the conserved means stay.
                double repaired[n_components];
                std::copy(w_mean[v], w_mean[v] + n_components, repaired);
                if (system.repair_mean(repaired) &&
                    system.is_admissible(repaired))
                  {
                    for (unsigned int c = 0; c < n_components; ++c)
                      {
                        const double shift = repaired[c] - w_mean[v][c];
                        if (shift != 0.)
                          for (unsigned int i = 0; i < n; ++i)
                            dofs[c * n + i][v] += shift;
                        w_mean[v][c] = repaired[c];
                      }
                    good_mean[v] = true;
                    ++repaired_means;
                  }
              }
            any_good = any_good || good_mean[v];
          }
        if (!any_good)
          continue;
        // w <- w_mean + theta (w - w_mean) in one lane: keeps the mean.
        auto scale = [&](const unsigned int v, const double theta) {
          for (unsigned int c = 0; c < n_components; ++c)
            for (unsigned int i = 0; i < n; ++i)
              dofs[c * n + i][v] =
                w_mean[v][c] + theta * (dofs[c * n + i][v] - w_mean[v][c]);
        };

        // Shock capturing: modal energy of rho p (Hennemann eqs. 35-36),
        // one lane (one cell) at a time.
        if (limiter.shock_capturing && k > 0)
          for (unsigned int v = 0; v < n_lanes; ++v)
            {
              if (!good_mean[v])
                continue;
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int c = 0; c < n_components; ++c)
                  node_states[i * n_components + c] = dofs[c * n + i][v];
              system.indicator_quantity(n,
                                        node_states.data(),
                                        node_rho.data(),
                                        node_e.data(),
                                        node_p.data(),
                                        node_c.data());
              // The largest modal energy of the system's quantities.
              double energy = 0.;
              for (unsigned int iq = 0; iq < System::n_indicator_quantities;
                   ++iq)
                {
                  const double *values = node_p.data() + iq * n;
                  for (unsigned int j = 0; j < n; ++j)
                    {
                      modes[j] = 0.;
                      for (unsigned int i = 0; i < n; ++i)
                        modes[j] += inverse_vandermonde(j, i) * values[i];
                    }
                  double total = 0., top = 0., below_top = 0., second = 0.;
                  for (unsigned int j = 0; j < n; ++j)
                    {
                      const double m2 = modes[j] * modes[j];
                      total += m2;
                      if (mode_degree[j] == k)
                        top += m2;
                      else
                        below_top += m2;
                      if (static_cast<int>(mode_degree[j]) == k - 1)
                        second += m2;
                    }
                  // Hennemann et al. (2021), eq. 36. The second term (the
                  // next-highest modes against all lower ones) needs k >= 2:
                  // at k = 1 it is the mean over itself, 1, and would flag
                  // every cell.
                  if (total > 0.)
                    energy = std::max(
                      {energy,
                       top / total,
                       k >= 2 && below_top > 0. ? second / below_top : 0.});
                }
              double alpha =
                1. /
                (1. + std::exp(-sharpness / threshold * (energy - threshold)));
              alpha = alpha < limiter.alpha_min ?
                        0. :
                        std::min(alpha, limiter.alpha_max);
              if (alpha > 0.)
                scale(v, 1. - alpha);
              blending[matrix_free.get_cell_iterator(cell, v)
                         ->active_cell_index()] = alpha;
            }

        if constexpr (System::has_interface_sharpening)
          if (k > 0 && system.interface_steepness() > 0.)
            sharpen_interfaces(phi, w_mean, good_mean, n_lanes, dofs);

        // After every other change of the polynomial.
        const auto limit_distortions = [&]() {
          if constexpr (System::has_strength)
            if (k > 0)
              for (unsigned int v = 0; v < n_lanes; ++v)
                if (good_mean[v])
                  bound_distortions(w_mean[v], distortion_bounds[v], v, dofs);
        };

        if (!limiter.positivity && !limiter.density_bounds)
          {
            limit_distortions();
            phi.set_dof_values(solution);
            continue;
          }

        // Zhang & Shu (2010): density, then internal energy, at the points
        // of PositivityPoints (the same the guard checks), evaluated for
        // all lanes of the blended polynomial at once.
        constexpr unsigned int n_p = PositivityPoints<dim, k>::n_points;
        positivity_points.evaluate(n_components, dofs, point_values.data());
        const Number *values_p = point_values.data();

        for (unsigned int v = 0; v < n_lanes; ++v)
          {
            if (!good_mean[v])
              continue;
            const double *wm    = w_mean[v];
            auto          point = [&](const unsigned int i, double *w) {
              for (unsigned int c = 0; c < n_components; ++c)
                w[c] = values_p[c * n_p + i][v];
            };
            // Density: above epsilon and, with local bounds, within the
            // means of the cell and its face neighbours.
            double lower = 1e-10 * wm[0], upper = 1e300;
            if (limiter.density_bounds)
              {
                const unsigned int index = cell * n_simd_lanes + v;
                lower = upper = wm[0];
                for (unsigned int j = neighbor_offsets[index];
                     j < neighbor_offsets[index + 1];
                     ++j)
                  {
                    const double neighbor =
                      cell_density_means.local_element(neighbor_cells[j]);
                    lower = std::min(lower, neighbor);
                    upper = std::max(upper, neighbor);
                  }
                lower = std::max(lower, 1e-10 * wm[0]);
              }
            double theta = 1.;
            for (unsigned int i = 0; i < n_p; ++i)
              {
                double w[n_components];
                point(i, w);
                if (w[0] < lower)
                  theta = std::min(theta, (wm[0] - lower) / (wm[0] - w[0]));
                else if (w[0] > upper)
                  theta = std::min(theta, (upper - wm[0]) / (w[0] - wm[0]));
                theta = std::min(theta, system.linear_bounds_factor(wm, w));
              }
            if (!limiter.positivity)
              {
                if (theta < 1.)
                  scale(v, theta);
                continue;
              }
            // Energy: largest t with w_mean + t (w - w_mean) admissible,
            // found by bisection since e_min(rho) depends on the EOS; 60
            // halvings resolve t to round-off, so that the result does not
            // depend on the path (rank count, SIMD lanes) beyond round-off.
            // The margin keeps the points strictly inside the set.
            // The set need not be convex: with several materials a trace
            // that is absent at the mean (not checked there) can become
            // present, with the mean's negative energy, part of the way
            // to a point. A factor found for a later point can then take
            // an earlier point out of the set, so the passes repeat until
            // no point lowers the factor (the mean itself is inside).
            const auto margin  = system.admissibility_margin(wm);
            double     theta_e = 1.;
            bool       lowered = true;
            for (unsigned int pass = 0; lowered; ++pass)
              {
                lowered = false;
                if (pass == 8)
                  {
                    theta_e = 0.;
                    break;
                  }
                for (unsigned int i = 0; i < n_p; ++i)
                  {
                    double w[n_components], x[n_components];
                    point(i, w);
                    auto admissible = [&](const double t) {
                      for (unsigned int c = 0; c < n_components; ++c)
                        x[c] = wm[c] + t * theta * (w[c] - wm[c]);
                      return system.is_inside(x, margin);
                    };
                    if (admissible(theta_e))
                      continue;
                    double lo = 0., hi = theta_e;
                    for (unsigned int it = 0; it < 60; ++it)
                      {
                        const double mid            = 0.5 * (lo + hi);
                        (admissible(mid) ? lo : hi) = mid;
                      }
                    theta_e = lo;
                    lowered = true;
                  }
              }
            theta *= theta_e;
            if (theta < 1.)
              scale(v, theta);
          }
        limit_distortions();
        phi.set_dof_values(solution);
      }
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::bound_distortions(const double      *w_mean,
                                                const double      *bounds,
                                                const unsigned int v,
                                                Number            *dofs) const
  {
    // H_mean + t (H - H_mean) with t in [0, 1] over a convex set: positive
    // definite H with tr H - K (det H)^(1/3) <= 0 (tr is linear, (det
    // H)^(1/3) concave on such H) is a convex cone, which the mean (a
    // positive combination of the Gauss-point values, all in it) belongs
    // to. So the smallest t over the points bounds every point. K allows
    // what the polynomial's extrapolation from the Gauss points gives a
    // smooth field: its strain grows by at most gauss_extrapolation, the
    // stored energy (tr - 3) by its square. It stops a steep partial density
    // (a small, varying volume fraction) from making H indefinite at a
    // face, where (det H)^(-1/3) would be unbounded.
    if constexpr (System::has_strength)
      {
        constexpr unsigned int n_d = System::n_distortion;
        constexpr unsigned int n   = dealii::Utilities::pow(k + 1, dim);
        constexpr unsigned int n_p = PositivityPoints<dim, k>::n_points;
        for (unsigned int m = 0; m < System::n_materials; ++m)
          {
            if (!system.has_distortion(m))
              continue;
            const unsigned int h =
              System::first_history + m * System::n_history;
            const double *H_mean     = w_mean + h;
            const double  mean_trace = physics::isochoric_trace(H_mean, n_d);
            if (!std::isfinite(mean_trace))
              continue;
            const double K = (3. + gauss_extrapolation * gauss_extrapolation *
                                     (std::max(bounds[m], mean_trace) - 3.)) *
                             (1. + 1e-12);
            positivity_points.evaluate(n_d, dofs + h * n, point_values.data());
            double theta = 1.;
            for (unsigned int i = 0; i < n_p; ++i)
              {
                double H[n_d], x[n_d];
                for (unsigned int j = 0; j < n_d; ++j)
                  H[j] = point_values[j * n_p + i][v];
                const auto inside = [&](const double t) {
                  for (unsigned int j = 0; j < n_d; ++j)
                    x[j] = H_mean[j] + t * (H[j] - H_mean[j]);
                  return physics::isochoric_trace(x, n_d) <= K;
                };
                if (inside(theta))
                  continue;
                double lo = 0., hi = theta;
                for (unsigned int it = 0; it < 60; ++it)
                  {
                    const double mid        = 0.5 * (lo + hi);
                    (inside(mid) ? lo : hi) = mid;
                  }
                theta = lo;
              }
            if (theta < 1.)
              for (unsigned int j = 0; j < n_d; ++j)
                for (unsigned int i = 0; i < n; ++i)
                  dofs[(h + j) * n + i][v] =
                    H_mean[j] + theta * (dofs[(h + j) * n + i][v] - H_mean[j]);
          }
      }
    else
      (void)w_mean, (void)bounds, (void)v, (void)dofs;
  }


  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::sharpen_interfaces(
    const MassEvaluation &phi,
    const double (*w_mean)[n_components],
    const bool        *good_mean,
    const unsigned int n_lanes,
    Number            *dofs) const
  {
    if constexpr (System::has_interface_sharpening)
      {
        const unsigned int             n = dealii::Utilities::pow(k + 1, dim);
        const double                   beta = system.interface_steepness();
        std::array<bool, n_simd_lanes> sharpened{};
        bool                           any = false;
        for (unsigned int v = 0; v < n_lanes; ++v)
          {
            unsigned int a = 0, b = 0;
            if (!good_mean[v] || !system.interface_pair(w_mean[v], a, b))
              continue;
            // The mean gradient of a_a in unit coordinates, from its linear
            // Legendre modes (the orthonormal L_1 = sqrt(3)(2 xi - 1) has
            // slope 2 sqrt(3)); a cell across which it changes by less than
            // 0.01 holds no interface to sharpen.
            const unsigned int     ia = System::first_volume_fraction + a;
            dealii::Tensor<1, dim> gradient;
            for (unsigned int d = 0; d < dim; ++d)
              {
                const unsigned int j = dealii::Utilities::pow(k + 1, d);
                for (unsigned int i = 0; i < n; ++i)
                  gradient[d] += 2. * std::sqrt(3.) *
                                 inverse_vandermonde(j, i) *
                                 dofs[ia * n + i][v];
              }
            const double norm = gradient.norm();
            if (!(norm >= 1e-2))
              continue;
            double volume = 0.;
            for (unsigned int q = 0; q < n; ++q)
              volume += phi.JxW(q)[v] * radius(phi, q)[v];
            for (unsigned int q = 0; q < n; ++q)
              thinc_weights[q] = phi.JxW(q)[v] * radius(phi, q)[v] / volume;
            thinc.evaluate(gradient / norm,
                           system.sharpened_profile_mean(w_mean[v], a, b),
                           beta,
                           thinc_weights.data(),
                           thinc_phi.data());
            system.sharpened_states(w_mean[v],
                                    a,
                                    b,
                                    n,
                                    thinc_phi.data(),
                                    thinc_states.data());
            for (unsigned int q = 0; q < n; ++q)
              for (unsigned int c = 0; c < n_components; ++c)
                thinc_values[c * n + q][v] = thinc_states[q * n_components + c];
            sharpened[v] = any = true;
          }
        if (!any)
          return;
        // Gauss-point values to the basis (exact both ways); only the
        // sharpened lanes are copied, so that the others keep their bits.
        dealii::MatrixFreeOperators::
          CellwiseInverseMassMatrix<dim, k, n_components, double, Number>
            inverse(phi);
        inverse.transform_from_q_points_to_basis(n_components,
                                                 thinc_values.data(),
                                                 thinc_dofs.data());
        for (unsigned int v = 0; v < n_lanes; ++v)
          if (sharpened[v])
            for (unsigned int i = 0; i < n * n_components; ++i)
              dofs[i][v] = thinc_dofs[i][v];
      }
    else
      (void)phi, (void)w_mean, (void)good_mean, (void)n_lanes, (void)dofs;
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::setup_density_bounds()
  {
    neighbor_offsets.clear();
    neighbor_cells.clear();
    if (!settings.limiter.density_bounds)
      return;
    const auto &tria =
      dynamic_cast<const dealii::parallel::TriangulationBase<dim> &>(
        matrix_free.get_dof_handler().get_triangulation());
    cell_partitioner = tria.global_active_cell_index_partitioner().lock();
    cell_density_means.reinit(cell_partitioner);
    const auto local = [&](const auto &cell) {
      return cell_partitioner->global_to_local(
        cell->global_active_cell_index());
    };
    // Per lane of every cell batch: the cell's own entry, then those of its
    // face neighbours (all children behind a hanging face, periodic ones
    // included).
    const unsigned int n_batches = matrix_free.n_cell_batches();
    neighbor_offsets.assign(n_batches * n_simd_lanes + 1, 0);
    own_cell.assign(n_batches * n_simd_lanes, 0);
    for (unsigned int batch = 0; batch < n_batches; ++batch)
      for (unsigned int v = 0; v < n_simd_lanes; ++v)
        {
          const unsigned int index = batch * n_simd_lanes + v;
          neighbor_offsets[index]  = neighbor_cells.size();
          if (v >= matrix_free.n_active_entries_per_cell_batch(batch))
            continue;
          const auto cell = matrix_free.get_cell_iterator(batch, v);
          own_cell[index] = local(cell);
          for (const unsigned int f : cell->face_indices())
            {
              if (cell->at_boundary(f) && !cell->has_periodic_neighbor(f))
                continue;
              const auto neighbor = cell->neighbor_or_periodic_neighbor(f);
              if (!neighbor->has_children())
                neighbor_cells.push_back(local(neighbor));
              else
                for (unsigned int c = 0; c < cell->face(f)->n_children(); ++c)
                  neighbor_cells.push_back(
                    local(cell->at_boundary(f) ?
                            cell->periodic_neighbor_child_on_subface(f, c) :
                            cell->neighbor_child_on_subface(f, c)));
            }
        }
    neighbor_offsets.back() = neighbor_cells.size();
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::compute_density_means(
    const VectorType &solution) const
  {
    MassEvaluation phi(matrix_free, 0, 1);
    for (unsigned int cell = 0; cell < matrix_free.n_cell_batches(); ++cell)
      {
        phi.reinit(cell);
        phi.read_dof_values(solution);
        phi.evaluate(dealii::EvaluationFlags::values);
        Number mass = Number(), volume = Number();
        for (unsigned int q = 0; q < phi.n_q_points; ++q)
          {
            const Number weight = phi.JxW(q) * radius(phi, q);
            mass += phi.get_value(q)[State::density] * weight;
            volume += weight;
          }
        for (unsigned int v = 0;
             v < matrix_free.n_active_entries_per_cell_batch(cell);
             ++v)
          cell_density_means.local_element(own_cell[cell * n_simd_lanes + v]) =
            mass[v] / volume[v];
      }
    cell_density_means.update_ghost_values();
  }



  template <int dim, int k, typename System>
  unsigned long
  DGOperator<dim, k, System>::take_repaired_means() const
  {
    const unsigned long total = dealii::Utilities::MPI::sum(
      repaired_means,
      matrix_free.get_dof_handler().get_communicator());
    repaired_means = 0;
    return total;
  }
} // namespace regolith::dg
