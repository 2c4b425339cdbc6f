// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/grid/grid_generator.h>

#include <regolith/fv/grid_output.h>

namespace regolith::fv
{
  template <int dim>
  GridOutput<dim>::GridOutput(const CartesianGrid<dim> &grid)
    : fe(dealii::FE_DGQ<dim>(0), dim + 2)
  {
    std::vector<unsigned int> repetitions(dim);
    for (unsigned int d = 0; d < dim; ++d)
      repetitions[d] = grid.n_cells[d];
    dealii::GridGenerator::subdivided_hyper_rectangle(triangulation,
                                                      repetitions,
                                                      grid.lower,
                                                      grid.upper);
    dofs.reinit(triangulation);
    dofs.distribute_dofs(fe);
    solution.reinit(dofs.n_dofs());

    std::vector<dealii::types::global_dof_index> local(fe.n_dofs_per_cell());
    for (const auto &cell : dofs.active_cell_iterators())
      {
        cell->get_dof_indices(local);
        std::vector<dealii::types::global_dof_index> by_component(dim + 2);
        for (unsigned int k = 0; k < local.size(); ++k)
          by_component[fe.system_to_component_index(k).first] = local[k];
        cell_index.push_back(grid.locate(cell->center()));
        cell_dofs.push_back(by_component);
      }
  }


  template <int dim>
  void
  GridOutput<dim>::update(const FiniteVolumeSolver<dim> &solver)
  {
    for (std::size_t c = 0; c < cell_index.size(); ++c)
      {
        const State &w            = solver.cell_state(cell_index[c]);
        solution[cell_dofs[c][0]] = w[0];
        for (unsigned int d = 0; d < dim; ++d)
          solution[cell_dofs[c][1 + d]] = w[1 + d];
        solution[cell_dofs[c][dim + 1]] = w[4];
      }
  }

  template class GridOutput<1>;
  template class GridOutput<2>;
  template class GridOutput<3>;
} // namespace regolith::fv
