// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/array_view.h>
#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/hp/fe_collection.h>
#include <deal.II/numerics/solution_transfer.h>

#include <regolith/adaptivity/line_mesh_adaptation.h>

#include <algorithm>

namespace regolith::adaptivity
{
  namespace
  {
    using CellIterator = dealii::Triangulation<1>::active_cell_iterator;

    /// The active cells from left to right.
    std::vector<CellIterator>
    sorted_cells(const dealii::Triangulation<1> &tria)
    {
      std::vector<CellIterator> cells;
      for (const auto &cell : tria.active_cell_iterators())
        cells.push_back(cell);
      std::sort(cells.begin(), cells.end(), [](const auto &a, const auto &b) {
        return a->vertex(0)[0] < b->vertex(0)[0];
      });
      return cells;
    }


    void
    make_periodic(dealii::Triangulation<1> &tria)
    {
      std::vector<dealii::GridTools::PeriodicFacePair<
        dealii::Triangulation<1>::cell_iterator>>
        pairs;
      dealii::GridTools::collect_periodic_faces(tria, 0, 1, 0, pairs);
      tria.add_periodicity(pairs);
    }
  } // namespace



  bool
  adapt_line_mesh(
    const mesh::BoxGeometry<1>                               &box,
    dealii::parallel::TriangulationBase<1>                   &tria,
    dealii::DoFHandler<1>                                    &dof_handler,
    dg::VectorType                                           &solution,
    const dealii::Vector<float>                              &indicator,
    const std::function<bool(dealii::Triangulation<1> &,
                             const dealii::Vector<float> &)> &set_flags)
  {
    using namespace dealii;
    const MPI_Comm comm     = tria.get_communicator();
    bool           periodic = false;
    for (const auto &cell : tria.active_cell_iterators())
      periodic = periodic || cell->has_periodic_neighbor(0) ||
                 cell->has_periodic_neighbor(1);

    // The shadow hierarchy of the current flat (or, before the first
    // adaptation, uniformly refined) mesh.
    const std::vector<CellIterator> flat = sorted_cells(tria);
    Triangulation<1>                shadow;
    GridGenerator::subdivided_hyper_rectangle(shadow,
                                              box.subdivisions,
                                              box.lower,
                                              box.upper,
                                              true);
    if (periodic)
      make_periodic(shadow);
    const double tolerance =
      1e-8 * (box.upper[0] - box.lower[0]) / box.subdivisions[0];
    for (bool refined = true; refined;)
      {
        refined = false;
        for (const auto &cell : shadow.active_cell_iterators())
          {
            // The flat cell that starts where this one does.
            const double x = cell->vertex(0)[0];
            const auto   f = std::lower_bound(flat.begin(),
                                            flat.end(),
                                            x - tolerance,
                                            [](const auto &c, const double y) {
                                              return c->vertex(0)[0] < y;
                                            });
            AssertThrow(f != flat.end() &&
                          std::abs((*f)->vertex(0)[0] - x) < tolerance,
                        ExcMessage("1D mesh is not a refinement of the box"));
            if (cell->extent_in_direction(0) >
                1.5 * (*f)->extent_in_direction(0))
              {
                cell->set_refine_flag();
                refined = true;
              }
          }
        if (refined)
          shadow.execute_coarsening_and_refinement();
      }
    std::vector<CellIterator> shadow_cells = sorted_cells(shadow);
    AssertThrow(shadow_cells.size() == flat.size(),
                ExcMessage("1D shadow mesh does not match"));

    Vector<float> shadow_indicator(shadow.n_active_cells());
    for (unsigned int i = 0; i < flat.size(); ++i)
      shadow_indicator[shadow_cells[i]->active_cell_index()] =
        indicator[flat[i]->active_cell_index()];
    shadow.set_mesh_smoothing(
      Triangulation<1>::limit_level_difference_at_vertices);
    if (!set_flags(shadow, shadow_indicator))
      return false;

    // The solution on the shadow: the flat cells' values, cell by cell
    // (same element, same cell orientation), gathered on every rank.
    const hp::FECollection<1> fe = dof_handler.get_fe_collection();
    Vector<double>            all_values(dof_handler.n_dofs());
    for (const auto i : solution.locally_owned_elements())
      all_values[i] = solution(i);
    Utilities::MPI::sum(
      ArrayView<const double>(all_values.begin(), all_values.size()),
      comm,
      ArrayView<double>(all_values.begin(), all_values.size()));
    DoFHandler<1> shadow_dofs(shadow);
    shadow_dofs.distribute_dofs(fe);
    Vector<double> shadow_old(shadow_dofs.n_dofs());
    Vector<double> local(fe[0].n_dofs_per_cell());
    for (unsigned int i = 0; i < flat.size(); ++i)
      {
        typename DoFHandler<1>::active_cell_iterator(&tria,
                                                     flat[i]->level(),
                                                     flat[i]->index(),
                                                     &dof_handler)
          ->get_dof_values(all_values, local);
        typename DoFHandler<1>::active_cell_iterator(&shadow,
                                                     shadow_cells[i]->level(),
                                                     shadow_cells[i]->index(),
                                                     &shadow_dofs)
          ->set_dof_values(local, shadow_old);
      }

    // Refine the shadow; prolongation is exact and restriction the L2
    // projection, so the transfer conserves.
    shadow.prepare_coarsening_and_refinement();
    SolutionTransfer<1, Vector<double>> transfer(shadow_dofs);
    transfer.prepare_for_coarsening_and_refinement(shadow_old);
    shadow.execute_coarsening_and_refinement();
    shadow_dofs.distribute_dofs(fe);
    Vector<double> shadow_new(shadow_dofs.n_dofs());
    transfer.interpolate(shadow_old, shadow_new);
    shadow_cells = sorted_cells(shadow);

    // The new flat mesh: the shadow's active cells as coarse cells.
    std::vector<std::vector<double>> steps(1);
    for (const auto &cell : shadow_cells)
      steps[0].push_back(cell->extent_in_direction(0));
    dof_handler.clear();
    tria.clear();
    GridGenerator::subdivided_hyper_rectangle(tria,
                                              steps,
                                              box.lower,
                                              box.upper,
                                              true);
    if (periodic)
      make_periodic(tria);
    dof_handler.reinit(tria);
    dof_handler.distribute_dofs(fe);
    const std::vector<CellIterator> new_flat = sorted_cells(tria);
    AssertThrow(new_flat.size() == shadow_cells.size(),
                ExcMessage("1D flat mesh does not match its shadow"));
    solution.reinit(dof_handler.locally_owned_dofs(), comm);
    for (unsigned int i = 0; i < new_flat.size(); ++i)
      if (new_flat[i]->is_locally_owned())
        {
          typename DoFHandler<1>::active_cell_iterator(&shadow,
                                                       shadow_cells[i]->level(),
                                                       shadow_cells[i]->index(),
                                                       &shadow_dofs)
            ->get_dof_values(shadow_new, local);
          typename DoFHandler<1>::active_cell_iterator(&tria,
                                                       new_flat[i]->level(),
                                                       new_flat[i]->index(),
                                                       &dof_handler)
            ->set_dof_values(local, solution);
        }
    return true;
  }
} // namespace regolith::adaptivity
