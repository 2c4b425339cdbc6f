// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/function.h>
#include <deal.II/base/types.h>

#include <map>
#include <memory>
#include <string>

namespace regolith::dg
{
  /// Kinds of boundary conditions; periodic faces never reach the operator.
  enum class BoundaryType
  {
    reflective_wall,
    outflow,
    inflow,
    periodic
  };

  /// "reflective wall|outflow|inflow|exact solution|periodic"
  std::string
  boundary_type_names();

  /**
   * What happens on each boundary id: a map from id to type and, for inflow,
   * the prescribed conserved state w(x, t) as a Function with one component
   * per conserved variable. "exact solution" in the parameter file is an
   * inflow whose state is the problem's exact solution. An outflow boundary
   * is a characteristic far-field boundary (physics/characteristic_boundary.h)
   * whose far-field state is @p far_field_states, a conserved state w(x)
   * evaluated once per mesh (its time is not changed).
   */
  template <int dim>
  struct BoundaryDescriptor
  {
    std::map<dealii::types::boundary_id, BoundaryType> types;
    std::map<dealii::types::boundary_id, std::shared_ptr<dealii::Function<dim>>>
      inflow_states;
    std::map<dealii::types::boundary_id, std::shared_ptr<dealii::Function<dim>>>
      far_field_states;

    BoundaryType
    type(const dealii::types::boundary_id id) const
    {
      const auto it = types.find(id);
      return it == types.end() ? BoundaryType::reflective_wall : it->second;
    }
  };
} // namespace regolith::dg
