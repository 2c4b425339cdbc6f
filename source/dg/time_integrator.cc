// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/time_stepping.h>

#include <regolith/base/exceptions.h>
#include <regolith/dg/time_integrator.h>

namespace regolith::dg
{
  std::string
  time_stepping_scheme_names()
  {
    return "low storage RK33|low storage RK54|low storage RK74|SSP RK3";
  }


  TimeSteppingScheme
  parse_time_stepping_scheme(const std::string &name)
  {
    if (name == "low storage RK33")
      return TimeSteppingScheme::low_storage_rk33;
    if (name == "low storage RK54")
      return TimeSteppingScheme::low_storage_rk54;
    if (name == "low storage RK74")
      return TimeSteppingScheme::low_storage_rk74;
    if (name == "SSP RK3")
      return TimeSteppingScheme::ssp_rk3;
    throw InputError("Parameter <Time stepping/Scheme>: unknown scheme '" +
                     name + "'; accepted: " + time_stepping_scheme_names());
  }


  template <int dim>
  TimeIntegrator<dim>::TimeIntegrator(const TimeSteppingScheme scheme)
    : scheme(scheme)
  {
    using namespace dealii::TimeStepping;
    if (scheme == TimeSteppingScheme::ssp_rk3)
      return;
    const runge_kutta_method method =
      scheme == TimeSteppingScheme::low_storage_rk33 ?
        LOW_STORAGE_RK_STAGE3_ORDER3 :
        (scheme == TimeSteppingScheme::low_storage_rk54 ?
           LOW_STORAGE_RK_STAGE5_ORDER4 :
           LOW_STORAGE_RK_STAGE7_ORDER4);
    LowStorageRungeKutta<VectorType> rk(method);
    rk.get_coefficients(a, b, c);
  }


  template <int dim>
  unsigned int
  TimeIntegrator<dim>::n_stages() const
  {
    return scheme == TimeSteppingScheme::ssp_rk3 ? 3 : b.size();
  }


  template <int dim>
  void
  TimeIntegrator<dim>::reinit(const VectorType &solution)
  {
    stage_state.reinit(solution);
    stage_rate.reinit(solution);
  }


  template <int dim>
  double
  TimeIntegrator<dim>::perform_time_step(const DGOperatorBase<dim> &op,
                                         const double               time,
                                         const double               dt,
                                         VectorType &solution) const
  {
    // After every stage: the system's pointwise relaxation, then the
    // limiter.
    // What relax() removes from a stage state reaches the new state with
    // that state's weight in it (SSP RK3: 1/6, 2/3, 1; the low-storage
    // schemes: only through the rates, i.e. not, except the last).
    double     removed = 0.;
    const auto limit   = [&op, &removed](VectorType &w, const double weight) {
      op.relax(w);
      removed += weight * op.take_removed_energy();
      op.limit(w);
    };
    if (scheme == TimeSteppingScheme::ssp_rk3)
      {
        // Shu & Osher (1988), eq. 2.18:
        // w1 = w + dt L(w); w2 = 3/4 w + 1/4 (w1 + dt L(w1));
        // w  = 1/3 w + 2/3 (w2 + dt L(w2)).
        // Each stage is a convex combination of forward-Euler steps, so
        // the limiter after each keeps the update admissible.
        // The rates' shares of the new state: dt/6, dt/6, 2 dt/3.
        op.apply(time, solution, stage_rate);
        op.weight_boundary_fluxes(dt / 6.);
        stage_state = solution;
        stage_state.add(dt, stage_rate);
        limit(stage_state, 1. / 6.);

        op.apply(time + dt, stage_state, stage_rate);
        op.weight_boundary_fluxes(dt / 6.);
        stage_state.add(dt, stage_rate);
        stage_state.sadd(0.25, 0.75, solution);
        limit(stage_state, 2. / 3.);

        op.apply(time + 0.5 * dt, stage_state, stage_rate);
        op.weight_boundary_fluxes(2. * dt / 3.);
        stage_state.add(dt, stage_rate);
        solution.sadd(1. / 3., 2. / 3., stage_state);
        limit(solution, 1.);
        return removed;
      }

    const unsigned int n = b.size();
    if (op.has_cell_centric_stages())
      {
        // Neighbours read r_i while a cell writes, so r_i and r_{i+1}
        // alternate between the two work vectors; w^n moves into one of
        // them and the first stage writes w afresh (as in deal.II step-76).
        stage_rate.swap(solution);
        for (unsigned int i = 0; i < n; ++i)
          {
            const bool  last  = (i + 1 == n);
            VectorType &input = (i % 2 == 0) ? stage_rate : stage_state;
            VectorType &next  = (i % 2 == 0) ? stage_state : stage_rate;
            op.apply_cell_centric_stage(time + c[i] * dt,
                                        last ? 0. : a[i] * dt,
                                        b[i] * dt,
                                        i == 0,
                                        last,
                                        input,
                                        next,
                                        solution);
            op.weight_boundary_fluxes(b[i] * dt);
            if (!last)
              limit(next, 0.);
          }
        limit(solution, 1.);
        return removed;
      }

    // Stage i reads r_i (r_0 = w) and leaves r_{i+1} in stage_state.
    for (unsigned int i = 0; i < n; ++i)
      {
        const bool last = (i + 1 == n);
        op.apply_low_storage_stage(time + c[i] * dt,
                                   last ? 0. : a[i] * dt,
                                   b[i] * dt,
                                   !last,
                                   i == 0 ? solution : stage_state,
                                   stage_rate,
                                   solution,
                                   stage_state);
        op.weight_boundary_fluxes(b[i] * dt);
        if (!last)
          limit(stage_state, 0.);
      }
    limit(solution, 1.);
    return removed;
  }

  template class TimeIntegrator<1>;
  template class TimeIntegrator<2>;
  template class TimeIntegrator<3>;
} // namespace regolith::dg
