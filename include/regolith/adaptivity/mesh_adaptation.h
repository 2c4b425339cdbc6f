// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <deal.II/distributed/tria_base.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>

#include <regolith/adaptivity/refinement_criterion.h>
#include <regolith/dg/dg_operator.h>
#include <regolith/mesh/box_geometry.h>

#include <memory>
#include <string>
#include <vector>

namespace regolith::adaptivity
{
  /**
   * Adaptive refinement and coarsening of the DG mesh (subsection "Mesh
   * refinement"). Every `Interval` steps, the largest indicator of the
   * chosen criteria flags cells: above `Refine threshold` for refinement,
   * below `Coarsen threshold` for coarsening (or the top and bottom
   * fractions of cells, `Strategy = fixed fraction`), within [Minimum
   * level, Maximum level]. The mesh stays 2:1 balanced across vertices
   * (p4est in 2D/3D, mesh smoothing in 1D) and conforming across periodic
   * faces (where deal.II 9.4's MatrixFree is wrong on hanging faces): a cell
   * whose periodic neighbour is finer is refined until both match. In 1D
   * the mesh is kept flat (line_mesh_adaptation.h), since MatrixFree is
   * wrong between 1D cells of different levels. The DG
   * solution moves to the new mesh by FE_DGQ prolongation (exact) and
   * restriction (L2 projection), both conservative; the operator is then
   * set up again and limited, since a transferred solution keeps each
   * cell's mean but not necessarily positivity at the nodes. In 2D/3D
   * p4est repartitions by cell count (every cell costs the same); in 1D the
   * mesh is a shared triangulation known on every rank, so every rank sets the
   * same flags from the indicators of all cells and transfers the full
   * solution. The flags depend on each cell's indicator only (or on global
   * sorting), so the mesh does not depend on the number of ranks.
   */
  /**
   * Repartitions a p4est mesh (p4est's partition for coarsening, as after an
   * adaptation) and moves @p solution with it; @p dof_handler is
   * redistributed and @p solution gets its owned + relevant layout. Does
   * nothing on a shared (1D) triangulation. A mesh loaded from a checkpoint
   * comes partitioned by p4est's load, which differs from the partition the
   * run had; this restores it, so that a resumed run batches its cells as
   * the uninterrupted one and continues bit for bit.
   */
  template <int dim>
  void
  repartition_with_transfer(dealii::parallel::TriangulationBase<dim> &tria,
                            dealii::DoFHandler<dim> &dof_handler,
                            dg::VectorType          &solution);


  template <int dim>
  class MeshAdaptation
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /**
     * Reads "Mesh refinement"; the Geometry's global refinements must lie
     * in [Minimum level, Maximum level] (the box's coarse mesh is also the
     * root of the 1D shadow hierarchy). @p limiter and the polynomial @p degree
     * are passed to criteria that use the shock capturing.
     */
    void
    parse_parameters(dealii::ParameterHandler     &prm,
                     const dg::LimiterSettings    &limiter,
                     const mesh::BoxGeometry<dim> &geometry,
                     unsigned int                  degree);

    /// Multi-material runs: the number of materials (their volume
    /// fractions go to the criteria).
    void
    set_number_of_materials(const unsigned int n)
    {
      n_materials = n;
    }

    bool
    enabled() const
    {
      return enable;
    }

    /// Whether to adapt after time step @p step.
    bool
    due(const unsigned int step) const
    {
      return enable && step % interval == 0;
    }

    /// Adaptations of the projected initial condition before the first step.
    unsigned int
    n_initial_cycles() const
    {
      return enable ? initial_cycles : 0;
    }

    /**
     * One adaptation: flags, refines/coarsens @p tria, transfers
     * @p solution, redistributes @p dof_handler, reinits and limits
     * @p op. @p extra_levels (a refinement study's extra global
     * refinements) shift the level limits. Returns whether the mesh
     * changed; @p solution then has the operator's new layout.
     */
    bool
    adapt(dealii::parallel::TriangulationBase<dim> &tria,
          dealii::DoFHandler<dim>                  &dof_handler,
          const dealii::Mapping<dim>               &mapping,
          dg::DGOperatorBase<dim>                  &op,
          const eos::EquationOfState               &eos,
          dg::VectorType                           &solution,
          unsigned int                              extra_levels) const;

  private:
    bool         enable           = false;
    unsigned int interval         = 1;
    unsigned int minimum_level    = 0;
    unsigned int maximum_level    = 0;
    unsigned int initial_cycles   = 0;
    unsigned int n_materials      = 0;
    bool         fixed_fraction   = false;
    double       refine_threshold = 0.5, coarsen_threshold = 0.1;
    double       refine_fraction = 0.1, coarsen_fraction = 0.3;

    mesh::BoxGeometry<dim> geometry;

    std::vector<std::shared_ptr<const RefinementCriterion<dim>>> criteria;

  public:
    /// The names of the chosen criteria.
    std::vector<std::string>
    criterion_names() const
    {
      std::vector<std::string> names;
      for (const auto &criterion : criteria)
        names.push_back(criterion->name());
      return names;
    }

  private:
    /// The largest indicator of all criteria per locally owned cell.
    dealii::Vector<float>
    compute_indicator(const dealii::DoFHandler<dim> &dof_handler,
                      const dealii::Mapping<dim>    &mapping,
                      const dg::DGOperatorBase<dim> &op,
                      const eos::EquationOfState    &eos,
                      const dg::VectorType          &solution) const;

    /**
     * Sets the refine and coarsen flags of the owned cells of a p4est mesh
     * or of all cells of a serial one (the 1D shadow) from @p indicator
     * (indexed by active_cell_index()); returns whether any is set.
     */
    bool
    set_flags(dealii::Triangulation<dim>  &tria,
              const dealii::Vector<float> &indicator,
              unsigned int                 extra_levels) const;
  };
} // namespace regolith::adaptivity
