// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>

#include <regolith/dg/dg_operator.h>
#include <regolith/eos/equation_of_state.h>
#include <regolith/physics/multimaterial_layout.h>
#include <regolith/problem/material_regions.h>
#include <regolith/sources/energy_deposition.h>

#include <memory>
#include <string>
#include <vector>

namespace regolith::postprocess
{
  /**
   * What a standoff burst did to the target, as statistics.csv columns
   * (subsection "Standoff diagnostics", doc/standoff.md; the paper's
   * Figures 4-5):
   * - crushed_depth, heated_depth: along the burst axis, the segment from
   *   the sub-burst surface point (where the line from the burst to the
   *   Body centre enters the target's initial region) to the Body centre,
   *   sampled every Sample spacing: the deepest sample (its distance from
   *   that surface point) where the target (volume fraction > 1/2) has
   *   lost more than the Crush threshold of porosity (phi0 - phi), and
   *   where its melt fraction is > 0 (above the solidus); 0 if none;
   * - ablated_mass, ablated_momentum: the target's mass at the Gauss
   *   points outside its initial region, and its momentum along the unit
   *   vector from the burst to the Body centre (positive: away from the
   *   burst; ejecta blown back toward the burst are negative);
   * - body_momentum: the same momentum of the target inside its initial
   *   region (the impulse the body received).
   * Mass integrals at the k + 1 Gauss points of every cell, 2 pi r
   * weighted in r-z; traces (volume fraction below MaterialList::
   * present_fraction()) are not counted. 3D, or r-z with the burst and
   * the Body centre on the axis.
   */
  template <int dim>
  class StandoffDiagnostics
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// Reads the subsection; the burst point comes from @p deposition
    /// (which must be a point burst, parsed before), the target's initial
    /// region from @p regions (both must outlive this object).
    void
    parse_parameters(dealii::ParameterHandler                   &prm,
                     const problem::MaterialRegions<dim>        &regions,
                     const sources::EnergyDeposition<dim>       &deposition,
                     std::shared_ptr<const eos::EquationOfState> eos,
                     bool                                        axisymmetric);

    bool
    enabled() const
    {
      return enable;
    }

    std::vector<std::string>
    column_names() const;

    /// The sub-burst surface point (where the axis enters the target).
    const dealii::Point<dim> &
    surface_point() const
    {
      return surface;
    }

    /// The columns for @p solution (collective).
    std::vector<double>
    compute(const dealii::Mapping<dim>    &mapping,
            const dealii::DoFHandler<dim> &dof_handler,
            const dg::VectorType          &solution) const;

  private:
    bool                                         enable       = false;
    bool                                         axisymmetric = false;
    std::string                                  target;
    unsigned int                                 target_index = 0;
    double                                       threshold    = 0.01;
    double                                       spacing      = 0.5;
    dealii::Point<dim>                           centre, surface;
    dealii::Tensor<1, dim>                       direction; // burst -> centre
    const problem::MaterialRegions<dim>         *regions = nullptr;
    std::shared_ptr<const physics::MaterialList> materials;
    std::shared_ptr<const eos::EquationOfState>  eos;
  };
} // namespace regolith::postprocess
