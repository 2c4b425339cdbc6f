// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>

#include <regolith/problem/primitive_solution.h>

#include <memory>
#include <string>

namespace regolith::problem
{
  /**
   * Density, velocity and pressure as muparser expressions of x, y, z
   * (as many as the dimension) and t, with user constants. Used for initial
   * conditions and for inflow boundary states.
   */
  template <int dim>
  class ExpressionSolution : public PrimitiveSolution<dim>
  {
  public:
    /// Declares Constants, Density, Velocity, Pressure in the current
    /// subsection.
    static void
    declare_parameters(dealii::ParameterHandler &prm,
                       const std::string        &default_density  = "1",
                       const std::string        &default_velocity = "0",
                       const std::string        &default_pressure = "1");

    /**
     * Reads the current subsection (@p path names it in error messages) and
     * evaluates each expression once at @p probe_point, so that a malformed
     * expression or an inadmissible state is reported before the run starts.
     */
    ExpressionSolution(dealii::ParameterHandler &prm,
                       const std::string        &path,
                       const dealii::Point<dim> &probe_point);

    PrimitiveState<dim>
    value(const dealii::Point<dim> &x, double time) const override;

    bool
    is_exact() const override
    {
      return exact;
    }

  private:
    bool                                         exact = false;
    std::unique_ptr<dealii::FunctionParser<dim>> density, velocity, pressure;
  };
} // namespace regolith::problem
