// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/point.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>

#include <vector>

namespace regolith::postprocess
{
  /**
   * All components of @p vector (ghosted) at each of @p points, in one pass
   * over the locally owned cells and one MPI sum: the mean over the cells
   * of all ranks whose closure holds the point (a point on a face or a
   * vertex takes the mean of its cells' traces, so the result does not
   * depend on the partition; like Output/Line probe). Collective; every
   * rank passes the same points. A point outside the mesh gets an empty
   * vector.
   */
  template <int dim, typename VectorType>
  std::vector<std::vector<double>>
  point_values(const dealii::Mapping<dim>            &mapping,
               const dealii::DoFHandler<dim>         &dofs,
               const VectorType                      &vector,
               const std::vector<dealii::Point<dim>> &points);
} // namespace regolith::postprocess
