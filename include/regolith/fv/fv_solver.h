// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/dg/dg_operator.h>
#include <regolith/fv/cartesian_grid.h>
#include <regolith/fv/riemann_solver.h>
#include <regolith/fv/slope_limiter.h>
#include <regolith/postprocess/error_norms.h>
#include <regolith/problem/flow_problem.h>

#include <memory>
#include <vector>

namespace regolith::fv
{
  /// The choices of subsection Finite volume.
  struct SchemeSettings
  {
    SlopeLimiter      limiter = SlopeLimiter::van_leer;
    RiemannSolverType riemann = RiemannSolverType::hllc;
    /// Strang dimensional splitting if true, else the unsplit scheme.
    bool strang = true;
  };


  /**
   * The finite-volume reference solver: cell averages of the conserved
   * state on a uniform CartesianGrid, advanced by the second-order
   * MUSCL–Hancock scheme (Toro 2009 §14.4) in primitive variables:
   *
   * 1. limited slopes \f$\Delta_d W_i\f$ of \f$W = (\rho, u, p)\f$ in each
   *    direction (SlopeLimiter);
   * 2. boundary-extrapolated values evolved by half a step with the
   *    quasi-linear form \f$W_t + \sum_d A_d(W) W_{x_d} = 0\f$:
   *    \f$W^{\pm}_{d,i} = W_i \pm \tfrac12\Delta_d W_i - \sum_{d'}
   *    \tfrac{\Delta t}{2 h_{d'}} A_{d'}(W_i)\Delta_{d'} W_i\f$, where
   *    \f$A_d\f$ needs only \f$\rho c^2\f$ from the EOS (any EOS). If one of
   *    these states is inadmissible (rho <= 0 or e <= e_min(rho)) the cell
   *    falls back to first order (zero slopes);
   * 3. Godunov fluxes from the RiemannSolver on every face and the
   *    conservative update \f$U_i \mathrel{-}= \tfrac{\Delta t}{h_d}
   *    (F_{i+1/2} - F_{i-1/2})\f$.
   *
   * With Strang splitting (the paper's eq. A2, Toro 2009 §16.3) steps
   * alternate the sweep order, \f$U^{n+2} = X Y Z\, Z Y X\, U^n\f$, each
   * sweep the 1D scheme above with the full step; unsplit, step 2 sums
   * over all directions and all faces are updated at once.
   *
   * The EOS is the run's eos::EquationOfState (batched calls per sweep).
   * Serial: the whole grid lives on one process.
   */
  template <int dim>
  class FiniteVolumeSolver
  {
  public:
    using Index = typename CartesianGrid<dim>::Index;

    FiniteVolumeSolver(const CartesianGrid<dim>                   &grid,
                       std::shared_ptr<const eos::EquationOfState> eos,
                       const problem::FlowProblem<dim>            &problem,
                       const SchemeSettings                       &settings);

    /// Cell averages of @p solution at t = 0 (3-point Gauss per direction).
    void
    set_initial_state(const problem::PrimitiveSolution<dim> &solution);

    /**
     * The step for Courant number C: split,
     * \f$\Delta t = C / \max_i \max_d (|u_d| + c)/h_d\f$; unsplit,
     * \f$\Delta t = C / \max_i \sum_d (|u_d| + c)/h_d\f$. Checks every cell
     * state and reports the first inadmissible one.
     */
    double
    compute_time_step(double                        courant,
                      dg::AdmissibilityReport<dim> &report) const;

    /// One step from @p time to time + dt.
    void
    advance(double time, double dt);

    /// Integrals (mass, momentum, energy) and extrema of the cell states.
    dg::SolutionIntegrals<dim>
    compute_integrals() const;

    /**
     * L1, L2, Linf errors of the cell averages of density, velocity and
     * pressure against the cell averages of the exact conserved state
     * (3-point Gauss per direction), converted to primitive variables.
     */
    postprocess::ErrorNorms
    compute_errors(const problem::PrimitiveSolution<dim> &exact,
                   double                                 time) const;

    const CartesianGrid<dim> &
    get_grid() const
    {
      return grid;
    }

    const State &
    cell_state(const Index &i) const
    {
      return U[grid.index(i)];
    }

    /// Cells that fell back to first order so far (all sweeps).
    unsigned long long n_first_order_cells = 0;

    const RiemannSolver &
    get_riemann_solver() const
    {
      return riemann;
    }

  private:
    /// Fills all ghost layers at @p time, direction by direction (corners
    /// included, so the unsplit predictor has its transverse neighbours).
    void
    fill_ghosts(double time);

    /// A MUSCL–Hancock update with the directions in @p active
    /// (muscl_hancock.cc).
    void
    sweep(double dt, const std::array<bool, 3> &active);

    CartesianGrid<dim>                          grid;
    std::shared_ptr<const eos::EquationOfState> eos;
    problem::FlowProblem<dim>                   problem;
    SchemeSettings                              settings;
    RiemannSolver                               riemann;
    std::vector<State>                          U;
    unsigned int                                n_steps = 0;

    // Work arrays of sweep(), indexed like U.
    std::vector<State>     W, flux;
    std::vector<double>    cell_e, cell_c;
    std::vector<FaceState> faces[3][2];
  };
} // namespace regolith::fv
