// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/eos/ideal_gas.h>
#include <regolith/eos/stiffened_gas.h>
#include <regolith/problem/riemann_problem.h>

namespace regolith::problem
{
  bool
  stiffened_gas_parameters(const eos::EquationOfState      &eos,
                           physics::StiffenedGasParameters &parameters)
  {
    using namespace eos;
    if (const auto *ideal =
          dynamic_cast<const EquationOfStateAdapter<IdealGas> *>(&eos))
      {
        parameters = {ideal->gamma, 0.};
        return true;
      }
    if (const auto *stiff =
          dynamic_cast<const EquationOfStateAdapter<StiffenedGas> *>(&eos))
      {
        parameters = {stiff->gamma, stiff->pi};
        return true;
      }
    return false;
  }


  template <int dim>
  RiemannProblem<dim>::RiemannProblem(const physics::PrimitiveState1D &left,
                                      const physics::PrimitiveState1D &right,
                                      const double                     position,
                                      const unsigned int          direction,
                                      const eos::EquationOfState &eos)
    : left(left)
    , right(right)
    , position(position)
    , direction(direction)
  {
    physics::StiffenedGasParameters gas;
    if (stiffened_gas_parameters(eos, gas))
      solver =
        std::make_unique<physics::ExactRiemannSolver>(left, right, gas, gas);
  }


  template <int dim>
  PrimitiveState<dim>
  RiemannProblem<dim>::value(const dealii::Point<dim> &x,
                             const double              time) const
  {
    const double              s = x[direction] - position;
    physics::PrimitiveState1D state;
    if (solver && time > 0.)
      state = solver->sample(s / time);
    else
      state = s < 0. ? left : right;

    PrimitiveState<dim> result;
    result.density             = state.density;
    result.velocity[direction] = state.velocity;
    result.pressure            = state.pressure;
    return result;
  }

  template class RiemannProblem<1>;
  template class RiemannProblem<2>;
  template class RiemannProblem<3>;
} // namespace regolith::problem
