// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/dg/dg_operator.h>

#include <string>
#include <vector>

namespace regolith::dg
{
  /// Explicit Runge–Kutta schemes selectable in the parameter file.
  enum class TimeSteppingScheme
  {
    low_storage_rk33, ///< Kennedy, Carpenter & Lewis 2000, 3 stages, order 3
    low_storage_rk54, ///< Kennedy, Carpenter & Lewis 2000, 5 stages, order 4
    low_storage_rk74, ///< Tselios & Simos 2007, 7 stages, order 4
    ssp_rk3           ///< Shu & Osher 1988, strong-stability preserving
  };

  /// "low storage RK33|low storage RK54|low storage RK74|SSP RK3"
  std::string
  time_stepping_scheme_names();

  TimeSteppingScheme
  parse_time_stepping_scheme(const std::string &name);


  /**
   * Advances dw/dt = L(t, w) = M^{-1} R(t, w) by one step. The low-storage
   * schemes take their coefficients from deal.II's
   * TimeStepping::LowStorageRungeKutta and use the two-register update
   * (Kennedy et al. 2000): per stage k_i = L(t + c_i dt, r_i),
   * r_{i+1} = w + a_i dt k_i, w += b_i dt k_i.
   */
  template <int dim>
  class TimeIntegrator
  {
  public:
    explicit TimeIntegrator(TimeSteppingScheme scheme);

    unsigned int
    n_stages() const;

    /// Sizes the work vectors like @p solution.
    void
    reinit(const VectorType &solution);

    /// One step; returns the total energy that the operator's relax()
    /// removed from the new state (DGOperatorBase::take_removed_energy(),
    /// each stage's part weighted by its share of the new state).
    double
    perform_time_step(const DGOperatorBase<dim> &op,
                      double                     time,
                      double                     dt,
                      VectorType                &solution) const;

  private:
    TimeSteppingScheme  scheme;
    std::vector<double> a, b, c;
    mutable VectorType  stage_state, stage_rate;
  };
} // namespace regolith::dg
