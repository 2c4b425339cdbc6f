// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/array_view.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/distributed/grid_refinement.h>
#include <deal.II/distributed/shared_tria.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_refinement.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/hp/fe_collection.h>
#include <deal.II/numerics/solution_transfer.h>

#include <regolith/adaptivity/line_mesh_adaptation.h>
#include <regolith/adaptivity/mesh_adaptation.h>
#include <regolith/base/exceptions.h>
#include <regolith/dg/dof_numbering.h>
#include <regolith/physics/multimaterial_layout.h>

#include <algorithm>

namespace regolith::adaptivity
{
  namespace
  {
    template <int dim>
    bool
    is_shared(const dealii::parallel::TriangulationBase<dim> &tria)
    {
      return dynamic_cast<const dealii::parallel::shared::Triangulation<dim> *>(
               &tria) != nullptr;
    }


    /// The cells whose flags this rank sets: the owned ones of a p4est
    /// mesh, all of a serial one (the 1D shadow mesh, which every rank
    /// holds and flags alike).
    template <int dim>
    bool
    sets_flags_of(
      const dealii::Triangulation<dim>                                &tria,
      const typename dealii::Triangulation<dim>::active_cell_iterator &cell)
    {
      return dynamic_cast<
               const dealii::parallel::distributed::Triangulation<dim> *>(
               &tria) == nullptr ||
             cell->is_locally_owned();
    }


    /**
     * Refines/coarsens a p4est mesh by the flags set and moves @p solution
     * (a vector of the old DoFHandler's layout) to the new mesh; on return
     * it has the layout of the new DoFHandler (owned DoFs plus locally
     * relevant ghosts). FE_DGQ's prolongation is exact and its restriction
     * the L2 projection, so every cell's mean over the same region is kept.
     * In r-z (@p axisymmetric) the conserved mean is the r-weighted one,
     * which the unweighted projection does not keep: a coarsened cell gets
     * the constant per component that restores the sum of its children's
     * integrals of r U (carried through the change as a piecewise-constant
     * field, with each cell's level to tell the coarsened cells).
     */
    template <int dim>
    void
    execute_with_transfer(dealii::parallel::TriangulationBase<dim> &tria,
                          dealii::DoFHandler<dim>                  &dof_handler,
                          dg::VectorType                           &solution,
                          const bool axisymmetric = false)
    {
      using namespace dealii;
      const MPI_Comm              comm = tria.get_communicator();
      const hp::FECollection<dim> fe   = dof_handler.get_fe_collection();
      const unsigned int          n_c  = fe[0].n_components();
      const QGauss<dim>           gauss(fe[0].degree + 1);
      // Per component: integral of r U and of r over each cell.
      const auto radial_integrals = [&](const auto          &cell,
                                        FEValues<dim>       &values,
                                        std::vector<double> &integrals,
                                        double              &volume) {
        values.reinit(cell);
        std::vector<Vector<double>> u(gauss.size(), Vector<double>(n_c));
        values.get_function_values(solution, u);
        std::fill(integrals.begin(), integrals.end(), 0.);
        volume = 0.;
        for (unsigned int q = 0; q < gauss.size(); ++q)
          {
            const double w = values.JxW(q) * values.quadrature_point(q)[0];
            volume += w;
            for (unsigned int c = 0; c < n_c; ++c)
              integrals[c] += w * u[q][c];
          }
      };
      const UpdateFlags flags =
        update_values | update_JxW_values | update_quadrature_points;
      FESystem<dim>   fe_cell(FE_DGQ<dim>(0), n_c + 1);
      DoFHandler<dim> cell_dofs(tria);
      dg::VectorType  cell_data;
      std::unique_ptr<
        parallel::distributed::SolutionTransfer<dim, dg::VectorType>>
                                           cell_transfer;
      std::vector<double>                  integrals(n_c);
      std::vector<types::global_dof_index> indices(n_c + 1);
      if (axisymmetric)
        {
          cell_dofs.distribute_dofs(fe_cell);
          cell_data.reinit(cell_dofs.locally_owned_dofs(),
                           DoFTools::extract_locally_relevant_dofs(cell_dofs),
                           comm);
          FEValues<dim> values(fe[0], gauss, flags);
          solution.update_ghost_values();
          double volume = 0.;
          for (const auto &cell : dof_handler.active_cell_iterators())
            if (cell->is_locally_owned())
              {
                radial_integrals(cell, values, integrals, volume);
                typename DoFHandler<dim>::active_cell_iterator c(&tria,
                                                                 cell->level(),
                                                                 cell->index(),
                                                                 &cell_dofs);
                c->get_dof_indices(indices);
                for (unsigned int i = 0; i < n_c + 1; ++i)
                  {
                    const unsigned int component =
                      fe_cell.system_to_component_index(i).first;
                    cell_data[indices[i]] = component < n_c ?
                                              integrals[component] :
                                              double(cell->level());
                  }
              }
          cell_data.update_ghost_values();
          cell_transfer = std::make_unique<
            parallel::distributed::SolutionTransfer<dim, dg::VectorType>>(
            cell_dofs);
          cell_transfer->prepare_for_coarsening_and_refinement(cell_data);
        }

      // No cell weights: every cell costs the same (one degree, one
      // system), and p4est's unweighted partition is also what a resumed
      // run recreates (repartition_with_transfer()), which keeps restarts
      // bitwise.
      tria.prepare_coarsening_and_refinement();
      {
        parallel::distributed::SolutionTransfer<dim, dg::VectorType> transfer(
          dof_handler);
        solution.update_ghost_values();
        transfer.prepare_for_coarsening_and_refinement(solution);
        tria.execute_coarsening_and_refinement();
        dg::distribute_dofs(dof_handler, fe[0]);
        solution.reinit(dof_handler.locally_owned_dofs(),
                        DoFTools::extract_locally_relevant_dofs(dof_handler),
                        comm);
        transfer.interpolate(solution);
      }
      if (!axisymmetric)
        return;
      cell_dofs.distribute_dofs(fe_cell);
      cell_data.reinit(cell_dofs.locally_owned_dofs(),
                       DoFTools::extract_locally_relevant_dofs(cell_dofs),
                       comm);
      cell_transfer->interpolate(cell_data);
      // The restriction of FE_DGQ(0) is the children's average.
      const double  n_children = GeometryInfo<dim>::max_children_per_cell;
      FEValues<dim> values(fe[0], gauss, flags);
      std::vector<types::global_dof_index> solution_indices(
        fe[0].n_dofs_per_cell());
      double volume = 0.;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            typename DoFHandler<dim>::active_cell_iterator c(&tria,
                                                             cell->level(),
                                                             cell->index(),
                                                             &cell_dofs);
            c->get_dof_indices(indices);
            double level = 0.;
            for (unsigned int i = 0; i < n_c + 1; ++i)
              if (fe_cell.system_to_component_index(i).first == n_c)
                level = cell_data[indices[i]];
            if (!(level > cell->level() + 0.5))
              continue;
            radial_integrals(cell, values, integrals, volume);
            std::vector<double> shift(n_c);
            for (unsigned int i = 0; i < n_c + 1; ++i)
              {
                const unsigned int component =
                  fe_cell.system_to_component_index(i).first;
                if (component < n_c)
                  shift[component] = (n_children * cell_data[indices[i]] -
                                      integrals[component]) /
                                     volume;
              }
            // The Lagrange basis sums to one: a constant added to every
            // nodal value of a component adds it to the function.
            cell->get_dof_indices(solution_indices);
            for (unsigned int i = 0; i < solution_indices.size(); ++i)
              solution[solution_indices[i]] +=
                shift[fe[0].system_to_component_index(i).first];
          }
      solution.update_ghost_values();
    }


    /// Flags for refinement each cell whose periodic neighbour is finer;
    /// returns whether any rank found one.
    template <int dim>
    bool
    flag_periodic_mismatch(dealii::parallel::TriangulationBase<dim> &tria)
    {
      bool found = false;
      for (const auto &cell : tria.active_cell_iterators())
        if (sets_flags_of(tria, cell))
          for (const unsigned int f : cell->face_indices())
            if (cell->has_periodic_neighbor(f) &&
                cell->periodic_neighbor(f)->has_children())
              {
                cell->clear_coarsen_flag();
                cell->set_refine_flag();
                found = true;
              }
      return dealii::Utilities::MPI::max(found ? 1 : 0,
                                         tria.get_communicator()) == 1;
    }
  } // namespace



  template <int dim>
  void
  repartition_with_transfer(dealii::parallel::TriangulationBase<dim> &tria,
                            dealii::DoFHandler<dim> &dof_handler,
                            dg::VectorType          &solution)
  {
    using namespace dealii;
    // p4est has no 1D; the shared 1D triangulation keeps its partition.
    if constexpr (dim > 1)
      {
        auto *const distributed =
          dynamic_cast<parallel::distributed::Triangulation<dim> *>(&tria);
        if (distributed == nullptr)
          return;
        const MPI_Comm              comm = tria.get_communicator();
        const hp::FECollection<dim> fe   = dof_handler.get_fe_collection();
        parallel::distributed::SolutionTransfer<dim, dg::VectorType> transfer(
          dof_handler);
        solution.update_ghost_values();
        transfer.prepare_for_coarsening_and_refinement(solution);
        distributed->repartition();
        dg::distribute_dofs(dof_handler, fe[0]);
        solution.reinit(dof_handler.locally_owned_dofs(),
                        DoFTools::extract_locally_relevant_dofs(dof_handler),
                        comm);
        transfer.interpolate(solution);
      }
  }



  template <int dim>
  void
  MeshAdaptation<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii;
    prm.enter_subsection("Mesh refinement");
    prm.declare_entry("Enable",
                      "false",
                      Patterns::Bool(),
                      "Adapt the mesh during the run (DG driver).");
    prm.declare_entry("Interval",
                      "10",
                      Patterns::Integer(1),
                      "Time steps between adaptations (>= 1).");
    prm.declare_entry("Minimum level",
                      "0",
                      Patterns::Integer(0, 20),
                      "Coarsest refinement level of the coarse mesh "
                      "(Geometry/Box/Subdivisions is level 0) that "
                      "coarsening may reach; at most Geometry/Global "
                      "refinements.");
    prm.declare_entry("Maximum level",
                      "0",
                      Patterns::Integer(0, 20),
                      "Finest refinement level; at least Geometry/Global "
                      "refinements. A refinement study shifts both levels "
                      "by its extra refinements.");
    prm.declare_entry("Criteria",
                      "density gradient",
                      Patterns::MultipleSelection(refinement_criterion_names()),
                      "Comma-separated refinement criteria; each gives an "
                      "indicator in [0, 1] per cell, and the largest counts. "
                      "density gradient, pressure gradient: Loehner's "
                      "normalised second difference of the cell means; "
                      "shock indicator: the shock-capturing blending factor "
                      "over its maximum (degree >= 1).");
    prm.declare_entry("Strategy",
                      "thresholds",
                      Patterns::Selection("thresholds|fixed fraction"),
                      "thresholds: refine cells whose indicator exceeds "
                      "Refine threshold, coarsen those below Coarsen "
                      "threshold; fixed fraction: refine the Refine fraction "
                      "of cells with the largest indicators and coarsen the "
                      "Coarsen fraction with the smallest.");
    prm.declare_entry("Refine threshold",
                      "0.5",
                      Patterns::Double(0., 1.),
                      "In [0, 1], above the Coarsen threshold.");
    prm.declare_entry("Coarsen threshold",
                      "0.1",
                      Patterns::Double(0., 1.),
                      "In [0, 1].");
    prm.declare_entry("Refine fraction",
                      "0.1",
                      Patterns::Double(0., 1.),
                      "Fraction of cells refined (fixed fraction), in "
                      "[0, 1]; with the Coarsen fraction at most 1.");
    prm.declare_entry("Coarsen fraction",
                      "0.3",
                      Patterns::Double(0., 1.),
                      "Fraction of cells coarsened (fixed fraction).");
    prm.declare_entry("Initial refinement cycles",
                      "0",
                      Patterns::Integer(0, 20),
                      "Times the projected initial condition is adapted and "
                      "projected again before the first step, 0 to 20.");
    declare_refinement_criteria_parameters<dim>(prm);
    prm.leave_subsection();
  }



  template <int dim>
  void
  MeshAdaptation<dim>::parse_parameters(dealii::ParameterHandler     &prm,
                                        const dg::LimiterSettings    &limiter,
                                        const mesh::BoxGeometry<dim> &box,
                                        const unsigned int            degree)
  {
    geometry                              = box;
    const unsigned int global_refinements = box.global_refinements;
    prm.enter_subsection("Mesh refinement");
    enable            = prm.get_bool("Enable");
    interval          = prm.get_integer("Interval");
    minimum_level     = prm.get_integer("Minimum level");
    maximum_level     = prm.get_integer("Maximum level");
    fixed_fraction    = prm.get("Strategy") == "fixed fraction";
    refine_threshold  = prm.get_double("Refine threshold");
    coarsen_threshold = prm.get_double("Coarsen threshold");
    refine_fraction   = prm.get_double("Refine fraction");
    coarsen_fraction  = prm.get_double("Coarsen fraction");
    initial_cycles    = prm.get_integer("Initial refinement cycles");
    criteria.clear();
    if (enable)
      for (const auto &name :
           dealii::Utilities::split_string_list(prm.get("Criteria"), ','))
        criteria.push_back(
          create_refinement_criterion<dim>(name, prm, limiter, degree));
    prm.leave_subsection();

    if (!enable)
      return;
    check_input(!criteria.empty(),
                "Mesh refinement/Criteria",
                "name at least one of " + refinement_criterion_names());
    check_input(minimum_level <= global_refinements,
                "Mesh refinement/Minimum level",
                "must not exceed Geometry/Global refinements (" +
                  std::to_string(global_refinements) + ")");
    check_input(maximum_level >= global_refinements,
                "Mesh refinement/Maximum level",
                "must be at least Geometry/Global refinements (" +
                  std::to_string(global_refinements) + ")");
    check_input(coarsen_threshold < refine_threshold,
                "Mesh refinement/Coarsen threshold",
                "must be below the Refine threshold");
    check_input(refine_fraction + coarsen_fraction <= 1.,
                "Mesh refinement/Coarsen fraction",
                "Refine fraction + Coarsen fraction must be at most 1");
  }



  template <int dim>
  dealii::Vector<float>
  MeshAdaptation<dim>::compute_indicator(
    const dealii::DoFHandler<dim> &dof_handler,
    const dealii::Mapping<dim>    &mapping,
    const dg::DGOperatorBase<dim> &op,
    const eos::EquationOfState    &eos,
    const dg::VectorType          &solution) const
  {
    using namespace dealii;
    using Mean       = typename AdaptationContext<dim>::Mean;
    const auto &tria = dof_handler.get_triangulation();

    // Mean conserved state of each owned cell (Gauss rule exact for the
    // polynomial), then of the ghost cells from their owners.
    std::vector<Mean> means(tria.n_active_cells(), Mean{});
    const QGauss<dim> quadrature(dof_handler.get_fe().degree + 1);
    FEValues<dim>     fe_values(mapping,
                            dof_handler.get_fe(),
                            quadrature,
                            update_values | update_JxW_values);
    // The first dim + 2 components: the (mixture) density, momentum and
    // energy of any system.
    std::vector<Vector<double>> values(quadrature.size(),
                                       Vector<double>(
                                         dof_handler.get_fe().n_components()));
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values.get_function_values(solution, values);
          Mean  &mean   = means[cell->active_cell_index()];
          double volume = 0.;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              for (unsigned int c = 0; c < dim + 2; ++c)
                mean[c] += values[q][c] * fe_values.JxW(q);
              volume += fe_values.JxW(q);
            }
          for (auto &m : mean)
            m /= volume;
        }
    const auto &parallel_tria =
      dynamic_cast<const parallel::TriangulationBase<dim> &>(tria);
    if (is_shared(parallel_tria))
      {
        const ArrayView<double> all(means.empty() ? nullptr : means[0].data(),
                                    means.size() * (dim + 2));
        Utilities::MPI::sum(ArrayView<const double>(all.data(), all.size()),
                            tria.get_communicator(),
                            all);
      }
    else
      GridTools::exchange_cell_data_to_ghosts<Mean, DoFHandler<dim>>(
        dof_handler,
        [&](const typename DoFHandler<dim>::active_cell_iterator &cell) {
          return std_cxx17::optional<Mean>(means[cell->active_cell_index()]);
        },
        [&](const typename DoFHandler<dim>::active_cell_iterator &cell,
            const Mean &mean) { means[cell->active_cell_index()] = mean; });

    // Multi-material runs: the mean volume fraction of every material,
    // the same way.
    using Fractions = typename AdaptationContext<dim>::VolumeFractions;
    std::vector<Fractions> fractions(n_materials > 0 ? tria.n_active_cells() :
                                                       0,
                                     Fractions{});
    if (n_materials > 0)
      {
        const physics::MultiMaterialLayout layout{dim, n_materials};
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              fe_values.reinit(cell);
              fe_values.get_function_values(solution, values);
              Fractions &a      = fractions[cell->active_cell_index()];
              double     volume = 0.;
              for (unsigned int q = 0; q < quadrature.size(); ++q)
                {
                  for (unsigned int m = 0; m < n_materials; ++m)
                    a[m] +=
                      values[q][layout.volume_fraction(m)] * fe_values.JxW(q);
                  volume += fe_values.JxW(q);
                }
              for (auto &v : a)
                v /= volume;
            }
        if (is_shared(parallel_tria))
          {
            const ArrayView<double> all(fractions[0].data(),
                                        fractions.size() * 3);
            Utilities::MPI::sum(ArrayView<const double>(all.data(), all.size()),
                                tria.get_communicator(),
                                all);
          }
        else
          GridTools::exchange_cell_data_to_ghosts<Fractions, DoFHandler<dim>>(
            dof_handler,
            [&](const typename DoFHandler<dim>::active_cell_iterator &cell) {
              return std_cxx17::optional<Fractions>(
                fractions[cell->active_cell_index()]);
            },
            [&](const typename DoFHandler<dim>::active_cell_iterator &cell,
                const Fractions                                      &a) {
              fractions[cell->active_cell_index()] = a;
            });
      }

    const AdaptationContext<dim> context{mapping,
                                         dof_handler,
                                         solution,
                                         op,
                                         eos,
                                         means,
                                         n_materials,
                                         fractions};
    Vector<float> indicator(tria.n_active_cells()), one(tria.n_active_cells());
    for (const auto &criterion : criteria)
      {
        one = 0.f;
        criterion->compute(context, one);
        for (unsigned int i = 0; i < indicator.size(); ++i)
          indicator[i] = std::max(indicator[i], one[i]);
      }
    return indicator;
  }



  template <int dim>
  bool
  MeshAdaptation<dim>::set_flags(dealii::Triangulation<dim>  &tria,
                                 const dealii::Vector<float> &indicator,
                                 const unsigned int extra_levels) const
  {
    using namespace dealii;
    auto *const distributed =
      dynamic_cast<parallel::distributed::Triangulation<dim> *>(&tria);
    if (!fixed_fraction)
      {
        for (const auto &cell : tria.active_cell_iterators())
          if (sets_flags_of(tria, cell))
            {
              const float e = indicator[cell->active_cell_index()];
              if (e > refine_threshold)
                cell->set_refine_flag();
              else if (e < coarsen_threshold)
                cell->set_coarsen_flag();
            }
      }
    else if (distributed)
      parallel::distributed::GridRefinement::refine_and_coarsen_fixed_number(
        *distributed,
        indicator,
        refine_fraction,
        coarsen_fraction);
    else
      GridRefinement::refine_and_coarsen_fixed_number(tria,
                                                      indicator,
                                                      refine_fraction,
                                                      coarsen_fraction);

    bool any = false;
    for (const auto &cell : tria.active_cell_iterators())
      if (sets_flags_of(tria, cell))
        {
          if (cell->level() >= int(maximum_level + extra_levels))
            cell->clear_refine_flag();
          if (cell->level() <= int(minimum_level + extra_levels))
            cell->clear_coarsen_flag();
          any = any || cell->refine_flag_set() || cell->coarsen_flag_set();
        }
    return distributed ?
             Utilities::MPI::max(any ? 1 : 0, tria.get_communicator()) == 1 :
             any;
  }



  template <int dim>
  bool
  MeshAdaptation<dim>::adapt(dealii::parallel::TriangulationBase<dim> &tria,
                             dealii::DoFHandler<dim>    &dof_handler,
                             const dealii::Mapping<dim> &mapping,
                             dg::DGOperatorBase<dim>    &op,
                             const eos::EquationOfState &eos,
                             dg::VectorType             &solution,
                             const unsigned int          extra_levels) const
  {
    using namespace dealii;
    solution.update_ghost_values();
    auto indicator = compute_indicator(dof_handler, mapping, op, eos, solution);
    solution.zero_out_ghost_values();

    if (is_shared(tria))
      {
        if constexpr (dim == 1)
          {
            // Owners' indicators to every rank, so all set the same flags.
            const ArrayView<float> all(indicator.begin(), indicator.size());
            Utilities::MPI::sum(ArrayView<const float>(all.data(), all.size()),
                                tria.get_communicator(),
                                all);
            if (!adapt_line_mesh(geometry,
                                 tria,
                                 dof_handler,
                                 solution,
                                 indicator,
                                 [&](Triangulation<1>    &shadow,
                                     const Vector<float> &shadow_indicator) {
                                   return set_flags(shadow,
                                                    shadow_indicator,
                                                    extra_levels);
                                 }))
              return false;
          }
        else
          AssertThrow(false, ExcMessage("shared meshes are used in 1D only"));
      }
    else
      {
        if (!set_flags(tria, indicator, extra_levels))
          return false;
        execute_with_transfer(tria,
                              dof_handler,
                              solution,
                              geometry.axisymmetric);
        // p4est balances across periodic faces but lets them hang; refine
        // the coarser side until every periodic face is conforming again.
        for (unsigned int pass = 0; pass < 40 && flag_periodic_mismatch(tria);
             ++pass)
          execute_with_transfer(tria,
                                dof_handler,
                                solution,
                                geometry.axisymmetric);
      }

    op.reinit(mapping, dof_handler);
    dg::VectorType transferred;
    transferred.swap(solution);
    op.initialize_vector(solution);
    solution.copy_locally_owned_data_from(transferred);
    op.limit(solution);
    return true;
  }

  template void
  repartition_with_transfer(dealii::parallel::TriangulationBase<1> &,
                            dealii::DoFHandler<1> &,
                            dg::VectorType &);
  template void
  repartition_with_transfer(dealii::parallel::TriangulationBase<2> &,
                            dealii::DoFHandler<2> &,
                            dg::VectorType &);
  template void
  repartition_with_transfer(dealii::parallel::TriangulationBase<3> &,
                            dealii::DoFHandler<3> &,
                            dg::VectorType &);
  template class MeshAdaptation<1>;
  template class MeshAdaptation<2>;
  template class MeshAdaptation<3>;
} // namespace regolith::adaptivity
