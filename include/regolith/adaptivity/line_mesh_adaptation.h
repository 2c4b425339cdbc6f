// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/distributed/tria_base.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/vector.h>

#include <regolith/dg/dg_operator.h>
#include <regolith/mesh/box_geometry.h>

#include <functional>

namespace regolith::adaptivity
{
  /**
   * Adaptation of a 1D mesh. deal.II 9.4's MatrixFree gives wrong face
   * fluxes between 1D cells of different refinement levels (mass is lost;
   * seen with Geometry/Local refinements in 1D, which BoxGeometry therefore
   * refuses), so the computational 1D mesh is kept flat: after the first
   * adaptation all its cells are coarse cells (level 0) of varying length,
   * and every face looks conforming to MatrixFree. To adapt, the hierarchy
   * of the flat mesh is rebuilt in a serial shadow triangulation (the box's
   * coarse mesh refined until its cells match the flat ones), @p set_flags
   * flags the shadow's cells (which carry their true levels; the indicator
   * it gets is indexed by the shadow's active_cell_index()), the shadow is
   * refined with dealii::SolutionTransfer (2:1 smoothing), and the flat
   * mesh is rebuilt from the shadow's active cells. Every rank holds the
   * whole mesh and does the same, from @p indicator (all cells, indexed by
   * the flat mesh's active_cell_index()).
   *
   * On return @p solution holds the owned DoFs of the new @p dof_handler;
   * returns false (and changes nothing) if no flag was set.
   */
  bool
  adapt_line_mesh(
    const mesh::BoxGeometry<1>                               &box,
    dealii::parallel::TriangulationBase<1>                   &tria,
    dealii::DoFHandler<1>                                    &dof_handler,
    dg::VectorType                                           &solution,
    const dealii::Vector<float>                              &indicator,
    const std::function<bool(dealii::Triangulation<1> &,
                             const dealii::Vector<float> &)> &set_flags);
} // namespace regolith::adaptivity
