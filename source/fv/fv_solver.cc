// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/lac/vector.h>

#include <regolith/fv/fv_solver.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace regolith::fv
{
  namespace
  {
    /// Specific internal energy of a conserved state.
    double
    internal_energy_of(const State &w)
    {
      return (w[4] - 0.5 * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3]) / w[0]) /
             w[0];
    }

    /// The conserved state of the deal.II layout (dim + 2 components).
    template <int dim>
    State
    from_dealii(const dealii::Vector<double> &w)
    {
      State s{{w[0], 0., 0., 0., w[dim + 1]}};
      for (unsigned int d = 0; d < dim; ++d)
        s[1 + d] = w[1 + d];
      return s;
    }
  } // namespace


  template <int dim>
  FiniteVolumeSolver<dim>::FiniteVolumeSolver(
    const CartesianGrid<dim>                   &grid,
    std::shared_ptr<const eos::EquationOfState> eos,
    const problem::FlowProblem<dim>            &problem,
    const SchemeSettings                       &settings)
    : grid(grid)
    , eos(eos)
    , problem(problem)
    , settings(settings)
    , riemann(settings.riemann, eos)
    , U(grid.n_stored_cells())
  {}


  template <int dim>
  void
  FiniteVolumeSolver<dim>::set_initial_state(
    const problem::PrimitiveSolution<dim> &solution)
  {
    const problem::ConservedStateFunction<dim> w0(
      std::shared_ptr<const problem::PrimitiveSolution<dim>>(&solution,
                                                             [](const auto *) {
                                                             }),
      eos,
      0.);
    const dealii::QGauss<dim> quadrature(3);
    dealii::Vector<double>    w(dim + 2), sum(dim + 2);
    const auto [first, last] = grid.range({{0, 0, 0}});
    CartesianGrid<dim>::for_each(first, last, [&](const Index &i) {
      sum                             = 0.;
      const dealii::Point<dim> center = grid.center(i);
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          dealii::Point<dim> x = center;
          for (unsigned int d = 0; d < dim; ++d)
            x[d] += (quadrature.point(q)[d] - 0.5) * grid.h[d];
          w0.vector_value(x, w);
          sum.add(quadrature.weight(q), w);
        }
      U[grid.index(i)] = from_dealii<dim>(sum);
    });
    // Ghosts (corners included) from the interior and the boundaries.
    fill_ghosts(0.);
  }


  template <int dim>
  void
  FiniteVolumeSolver<dim>::fill_ghosts(const double time)
  {
    for (unsigned int d = 0; d < dim; ++d)
      {
        const int n = grid.n_cells[d];
        // All cells of the padded grid in the other directions.
        std::array<int, 3> layers{{0, 0, 0}};
        for (unsigned int e = 0; e < dim; ++e)
          layers[e] = e == d ? 0 : CartesianGrid<dim>::n_ghost;
        auto [first, last] = grid.range(layers);
        last[d]            = first[d] + 1;
        for (unsigned int side = 0; side < 2; ++side)
          {
            const unsigned int id = 2 * d + side;
            const auto type = problem.periodic[d] ? dg::BoundaryType::periodic :
                                                    problem.boundaries.type(id);
            std::shared_ptr<dealii::Function<dim>> inflow;
            if (type == dg::BoundaryType::inflow)
              {
                inflow = problem.boundaries.inflow_states.at(id);
                inflow->set_time(time);
              }
            dealii::Vector<double> w(dim + 2);
            CartesianGrid<dim>::for_each(first, last, [&](Index i) {
              for (int g = 1; g <= CartesianGrid<dim>::n_ghost; ++g)
                {
                  // Ghost g (1: next to the boundary) and its sources.
                  Index ghost = i, inner = i, mirror = i, wrap = i;
                  ghost[d]  = side == 0 ? -g : n - 1 + g;
                  inner[d]  = side == 0 ? 0 : n - 1;
                  mirror[d] = side == 0 ? g - 1 : n - g;
                  wrap[d]   = side == 0 ? n - g : g - 1;
                  State &u  = U[grid.index(ghost)];
                  switch (type)
                    {
                      case dg::BoundaryType::periodic:
                        u = U[grid.index(wrap)];
                        break;
                      case dg::BoundaryType::outflow:
                        // Zero gradient (transmissive, Toro 2009 §14.9).
                        u = U[grid.index(inner)];
                        break;
                      case dg::BoundaryType::inflow:
                        inflow->vector_value(grid.center(ghost), w);
                        u = from_dealii<dim>(w);
                        break;
                      default:
                        // Reflective wall: mirror, normal momentum negated.
                        u        = U[grid.index(mirror)];
                        u[1 + d] = -u[1 + d];
                    }
                }
            });
          }
      }
  }


  template <int dim>
  double
  FiniteVolumeSolver<dim>::compute_time_step(
    const double                  courant,
    dg::AdmissibilityReport<dim> &report) const
  {
    const auto [first, last] = grid.range({{0, 0, 0}});
    double max_rate          = 0.;
    CartesianGrid<dim>::for_each(first, last, [&](const Index &i) {
      const State &w = U[grid.index(i)];
      const double e = w[0] > 0. ? internal_energy_of(w) :
                                   std::numeric_limits<double>::quiet_NaN();
      if (!eos->is_admissible(w[0], e))
        {
          if (report.admissible)
            {
              report.admissible      = false;
              report.position        = grid.center(i);
              report.density         = w[0];
              report.internal_energy = e;
            }
          return;
        }
      const double c    = eos->sound_speed(w[0], e);
      double       rate = 0.;
      for (unsigned int d = 0; d < dim; ++d)
        {
          const double r = (std::abs(w[1 + d] / w[0]) + c) / grid.h[d];
          rate           = settings.strang ? std::max(rate, r) : rate + r;
        }
      max_rate = std::max(max_rate, rate);
    });
    return report.admissible && max_rate > 0. ? courant / max_rate : 0.;
  }


  template <int dim>
  void
  FiniteVolumeSolver<dim>::advance(const double time, const double dt)
  {
    if (settings.strang)
      {
        // Paper eq. A2: x-y-z on even steps, z-y-x on odd ones.
        for (unsigned int k = 0; k < dim; ++k)
          {
            const unsigned int  d = n_steps % 2 == 0 ? k : dim - 1 - k;
            std::array<bool, 3> active{{false, false, false}};
            active[d] = true;
            fill_ghosts(time);
            sweep(dt, active);
          }
      }
    else
      {
        std::array<bool, 3> active{{false, false, false}};
        for (unsigned int d = 0; d < dim; ++d)
          active[d] = true;
        fill_ghosts(time);
        sweep(dt, active);
      }
    ++n_steps;
  }


  template <int dim>
  dg::SolutionIntegrals<dim>
  FiniteVolumeSolver<dim>::compute_integrals() const
  {
    dg::SolutionIntegrals<dim> s;
    s.min_density = s.min_pressure = std::numeric_limits<double>::max();
    s.max_density = s.max_pressure = -std::numeric_limits<double>::max();
    const double volume            = grid.cell_volume();
    const auto [first, last]       = grid.range({{0, 0, 0}});
    CartesianGrid<dim>::for_each(first, last, [&](const Index &i) {
      const State &w = U[grid.index(i)];
      s.mass += w[0] * volume;
      for (unsigned int d = 0; d < dim; ++d)
        s.momentum[d] += w[1 + d] * volume;
      s.energy += w[4] * volume;
      double m2 = 0.;
      for (unsigned int d = 0; d < dim; ++d)
        m2 += w[1 + d] * w[1 + d];
      s.kinetic_energy += 0.5 * m2 / w[0] * volume;
      const double p = eos->pressure(w[0], internal_energy_of(w));
      s.min_density  = std::min(s.min_density, w[0]);
      s.max_density  = std::max(s.max_density, w[0]);
      s.min_pressure = std::min(s.min_pressure, p);
      s.max_pressure = std::max(s.max_pressure, p);
    });
    return s;
  }


  template <int dim>
  postprocess::ErrorNorms
  FiniteVolumeSolver<dim>::compute_errors(
    const problem::PrimitiveSolution<dim> &exact,
    const double                           time) const
  {
    const problem::ConservedStateFunction<dim> w_exact(
      std::shared_ptr<const problem::PrimitiveSolution<dim>>(&exact,
                                                             [](const auto *) {
                                                             }),
      eos,
      time);
    const dealii::QGauss<dim> quadrature(3);
    dealii::Vector<double>    w(dim + 2), sum(dim + 2);
    postprocess::ErrorNorms   errors;
    const double              volume = grid.cell_volume();
    auto primitive = [&](const State &s, double &rho, double *u, double &p) {
      rho = s[0];
      for (unsigned int d = 0; d < 3; ++d)
        u[d] = s[1 + d] / s[0];
      p = eos->pressure(s[0], internal_energy_of(s));
    };
    const auto [first, last] = grid.range({{0, 0, 0}});
    CartesianGrid<dim>::for_each(first, last, [&](const Index &i) {
      sum                             = 0.;
      const dealii::Point<dim> center = grid.center(i);
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          dealii::Point<dim> x = center;
          for (unsigned int d = 0; d < dim; ++d)
            x[d] += (quadrature.point(q)[d] - 0.5) * grid.h[d];
          w_exact.vector_value(x, w);
          sum.add(quadrature.weight(q), w);
        }
      double rho_h, u_h[3], p_h, rho, u[3], p;
      primitive(U[grid.index(i)], rho_h, u_h, p_h);
      primitive(from_dealii<dim>(sum), rho, u, p);
      const double du            = std::sqrt((u_h[0] - u[0]) * (u_h[0] - u[0]) +
                                  (u_h[1] - u[1]) * (u_h[1] - u[1]) +
                                  (u_h[2] - u[2]) * (u_h[2] - u[2]));
      const double difference[3] = {std::abs(rho_h - rho),
                                    du,
                                    std::abs(p_h - p)};
      for (unsigned int v = 0; v < 3; ++v)
        {
          errors.values[v][0] += difference[v] * volume;
          errors.values[v][1] += difference[v] * difference[v] * volume;
          errors.values[v][2] = std::max(errors.values[v][2], difference[v]);
        }
    });
    for (unsigned int v = 0; v < 3; ++v)
      errors.values[v][1] = std::sqrt(errors.values[v][1]);
    return errors;
  }

  template class FiniteVolumeSolver<1>;
  template class FiniteVolumeSolver<2>;
  template class FiniteVolumeSolver<3>;
} // namespace regolith::fv
