// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/physics/exact_riemann_solver.h>
#include <regolith/problem/primitive_solution.h>

#include <memory>

namespace regolith::problem
{
  /**
   * A one-dimensional Riemann problem along axis @p direction with the
   * interface at @p position, the other velocity components zero. For an
   * ideal or stiffened gas its exact self-similar solution (Toro 2009 ch. 4)
   * is the solution at every time; for other EOS only the initial state.
   */
  template <int dim>
  class RiemannProblem : public PrimitiveSolution<dim>
  {
  public:
    RiemannProblem(const physics::PrimitiveState1D &left,
                   const physics::PrimitiveState1D &right,
                   double                           position,
                   unsigned int                     direction,
                   const eos::EquationOfState      &eos);

    PrimitiveState<dim>
    value(const dealii::Point<dim> &x, double time) const override;

    bool
    is_exact() const override
    {
      return solver != nullptr;
    }

    /// The exact solver, or nullptr if the EOS has no exact Riemann solution.
    const physics::ExactRiemannSolver *
    exact_solver() const
    {
      return solver.get();
    }

  private:
    physics::PrimitiveState1D                    left, right;
    double                                       position;
    unsigned int                                 direction;
    std::unique_ptr<physics::ExactRiemannSolver> solver;
  };


  /// Stiffened-gas parameters of @p eos if it is an ideal or stiffened gas.
  bool
  stiffened_gas_parameters(const eos::EquationOfState      &eos,
                           physics::StiffenedGasParameters &parameters);
} // namespace regolith::problem
