// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/fe/fe.h>

namespace regolith::dg
{
  /**
   * Distributes the DoFs of @p fe on @p dof_handler and numbers them by the
   * hierarchical (z-) order of the cells. deal.II's own numbering follows the
   * cells' storage indices, which depend on the refinement history (freed
   * slots are reused), so a mesh loaded from a checkpoint would be numbered
   * otherwise than the same mesh reached by adaptation; with this numbering
   * both are laid out alike and a resumed run repeats the uninterrupted one
   * bit for bit.
   */
  template <int dim>
  void
  distribute_dofs(dealii::DoFHandler<dim>          &dof_handler,
                  const dealii::FiniteElement<dim> &fe)
  {
    dof_handler.distribute_dofs(fe);
    dealii::DoFRenumbering::hierarchical(dof_handler);
  }
} // namespace regolith::dg
