// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/function.h>
#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <regolith/physics/multimaterial_system.h>
#include <regolith/problem/expression_solution.h>

#include <memory>
#include <string>
#include <vector>

namespace regolith::mesh
{
  class SurfaceShape;
}

namespace regolith::problem
{
  /// Most materials of one run (each count is its own compiled system).
  constexpr unsigned int max_materials = 3;

  /**
   * The materials of a multi-material run and where each starts
   * ("Multi-material" section): per material a name, an equation of state,
   * a region and an initial state. A region is a level-set expression of
   * x, y, z, inside where it is > 0 (union = max, intersection = min,
   * difference = min(f, -g)); later materials are painted over earlier
   * ones, so the first is the background. Each cell's volume fractions are
   * the fractions of its s^dim sub-cell sample points in each material (in
   * r-z weighted by their radius: fractions of the volume of revolution)
   * (cell-constant); partial densities, energies and the mixture state are
   * interpolated at the DG nodes from the materials' initial states, with
   * the velocity weighted by mass.
   */
  template <int dim>
  class MaterialRegions
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// Reads the section; @p probe_point checks every expression once.
    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const dealii::Point<dim> &probe_point);

    /// Number of materials; 0 means the single-material solver.
    unsigned int
    n_materials() const
    {
      return materials.names.size();
    }

    const physics::MaterialList &
    material_list() const
    {
      return materials;
    }

    /// Where the system keeps each material's quantities (with strength:
    /// its distortion and plastic strain too).
    physics::MultiMaterialLayout
    layout() const
    {
      return {dim, n_materials(), materials.has_strength()};
    }

    /// Components of the system: dim + 2 + 3 N, with strength N (n_B + 1)
    /// more (physics::MultiMaterialLayout).
    unsigned int
    n_components() const
    {
      return layout().n_components();
    }

    /**
     * The initial state on the locally owned cells of @p dof_handler
     * (FE_DGQ^n_components(), nodal), written into @p solution.
     */
    void
    interpolate(
      const dealii::Mapping<dim>                         &mapping,
      const dealii::DoFHandler<dim>                      &dof_handler,
      dealii::LinearAlgebra::distributed::Vector<double> &solution) const;

    /**
     * The pointwise state (the material at each point, with the other
     * volume fractions at their floor): the far field of outflow
     * boundaries.
     */
    std::shared_ptr<dealii::Function<dim>>
    conserved_state() const;

    /// The last material whose region holds @p x (0: the background).
    unsigned int
    material_at(const dealii::Point<dim> &x) const;

    /// Material @p m's initial density at @p x (its Initial density
    /// expression, wherever x is).
    double
    density(const dealii::Point<dim> &x, unsigned int m) const;

    /// The conserved state at @p x for the volume fractions @p fraction
    /// (floored and normalized here) into @p w.
    void
    mixture_state(const dealii::Point<dim>  &x,
                  const std::vector<double> &fraction,
                  std::vector<double>       &w) const;

    /// Sub-cell samples per direction.
    unsigned int samples_per_direction = 8;

    /// r-z: the samples count with their radius, so that the volume
    /// fractions are fractions of the cell's volume of revolution.
    bool axisymmetric = false;

  private:
    physics::MaterialList                                     materials;
    std::vector<std::unique_ptr<dealii::FunctionParser<dim>>> regions;
    std::vector<std::unique_ptr<ExpressionSolution<dim>>>     states;
    /// Per material: its shape model, or null.
    std::vector<std::shared_ptr<const mesh::SurfaceShape>> shapes;
  };
} // namespace regolith::problem
