// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/tria.h>

#include <regolith/fv/fv_solver.h>

#include <vector>

namespace regolith::fv
{
  /**
   * The finite-volume cell averages as a piecewise-constant deal.II field
   * (a serial Triangulation of the same cells with FE_DGQ(0)^(dim+2)), so
   * that the DG driver's postprocess::FieldOutput (VTU/PVD) and
   * postprocess::LineProbe write the FV results in exactly the same
   * formats. Used for output only.
   */
  template <int dim>
  class GridOutput
  {
  public:
    explicit GridOutput(const CartesianGrid<dim> &grid);

    /// Copies the cell averages of @p solver into vector().
    void
    update(const FiniteVolumeSolver<dim> &solver);

    const dealii::Mapping<dim> &
    mapping() const
    {
      return mapping_q1;
    }

    const dealii::DoFHandler<dim> &
    dof_handler() const
    {
      return dofs;
    }

    const dg::VectorType &
    vector() const
    {
      return solution;
    }

  private:
    dealii::Triangulation<dim> triangulation;
    dealii::FESystem<dim>      fe;
    dealii::DoFHandler<dim>    dofs;
    dealii::MappingQ1<dim>     mapping_q1;
    dg::VectorType             solution;

    /// For every deal.II cell: its grid index and its dim + 2 DoFs.
    std::vector<typename CartesianGrid<dim>::Index>           cell_index;
    std::vector<std::vector<dealii::types::global_dof_index>> cell_dofs;
  };
} // namespace regolith::fv
