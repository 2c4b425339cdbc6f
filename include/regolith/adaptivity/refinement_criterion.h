// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/vector.h>

#include <regolith/dg/dg_operator.h>
#include <regolith/dg/limiter_settings.h>
#include <regolith/eos/equation_of_state.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace regolith::adaptivity
{
  /**
   * What a refinement criterion may look at: the DG solution on its
   * DoFHandler, the operator (for the shock-capturing blending factors of
   * the last limit()), the EOS, and the mean conserved state (the
   * mixture's density, momentum and energy) of every locally owned and
   * ghost cell, indexed by active_cell_index(), and in multi-material runs
   * the mean volume fraction of each material (mesh adaptation fills both
   * once for all criteria).
   */
  template <int dim>
  struct AdaptationContext
  {
    using Mean = std::array<double, dim + 2>;
    /// Mean volume fractions of the (at most three) materials.
    using VolumeFractions = std::array<double, 3>;

    const dealii::Mapping<dim>    &mapping;
    const dealii::DoFHandler<dim> &dof_handler;
    const dg::VectorType          &solution;
    const dg::DGOperatorBase<dim> &op;
    const eos::EquationOfState    &eos;
    const std::vector<Mean>       &cell_means;
    /// 0 for one material.
    const unsigned int                  n_materials;
    const std::vector<VolumeFractions> &volume_fraction_means;
  };


  /**
   * One refinement criterion: a dimensionless indicator in [0, 1] per
   * locally owned active cell; 1 asks for refinement, 0 allows coarsening.
   * MeshAdaptation takes the largest indicator of the chosen criteria.
   * A new criterion implements this class, declares its parameters in
   * declare_refinement_criteria_parameters() and is named in
   * refinement_criterion_names() and create_refinement_criterion().
   */
  template <int dim>
  class RefinementCriterion
  {
  public:
    virtual ~RefinementCriterion() = default;

    /// The name in `Mesh refinement/Criteria`.
    virtual std::string
    name() const = 0;

    /**
     * Writes the indicator of each locally owned active cell into
     * @p indicator (size n_active_cells(), indexed by active_cell_index());
     * other entries are left alone.
     */
    virtual void
    compute(const AdaptationContext<dim> &context,
            dealii::Vector<float>        &indicator) const = 0;
  };


  /// The names accepted by `Mesh refinement/Criteria`, '|'-separated.
  std::string
  refinement_criterion_names();

  /// Each criterion's own subsection inside "Mesh refinement".
  template <int dim>
  void
  declare_refinement_criteria_parameters(dealii::ParameterHandler &prm);

  /**
   * Builds the criterion @p name, reading its parameters (the caller stands
   * inside "Mesh refinement"). @p limiter and the polynomial degree are needed
   * by the shock indicator, which uses the blending factors of the shock
   * capturing.
   */
  template <int dim>
  std::unique_ptr<RefinementCriterion<dim>>
  create_refinement_criterion(const std::string         &name,
                              dealii::ParameterHandler  &prm,
                              const dg::LimiterSettings &limiter,
                              unsigned int               degree);
} // namespace regolith::adaptivity
