// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <regolith/dg/boundary_descriptor.h>
#include <regolith/mesh/box_geometry.h>
#include <regolith/problem/primitive_solution.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace regolith::problem
{
  /**
   * The flow problem read from "Initial conditions" and "Boundary
   * conditions": the initial (and, for built-in cases, exact) solution, the
   * periodic directions and the boundary descriptor.
   */
  template <int dim>
  struct FlowProblem
  {
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler                   &prm,
                     std::shared_ptr<const eos::EquationOfState> eos,
                     const mesh::BoxGeometry<dim>               &geometry);

    /// "expressions", "isentropic vortex", "Riemann problem", "Noh" or
    /// "Sedov blast".
    std::string                                   type;
    std::shared_ptr<const PrimitiveSolution<dim>> solution;
    std::array<bool, dim>                         periodic;
    dg::BoundaryDescriptor<dim>                   boundaries;
    /// The mesh's boundary ids (box faces and Boundary id regions).
    std::vector<unsigned int> ids;

    /// The parameter that sets the initial @p quantity ("Density",
    /// "Velocity" or "Pressure"), for error messages.
    std::string
    initial_condition_entry(const std::string &quantity) const;

    /// Human-readable table of the boundary conditions, for the log.
    std::string
    describe_boundaries() const;
  };
} // namespace regolith::problem
