// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>

#include <regolith/dg/dg_operator.h>
#include <regolith/eos/equation_of_state.h>
#include <regolith/physics/multimaterial_layout.h>

#include <memory>
#include <string>
#include <vector>

namespace regolith::postprocess
{
  /**
   * Crater and momentum diagnostics of an impact along -z (the last
   * coordinate; in r-z the axis) into a target material below the surface
   * z = z0, as extra statistics.csv columns (subsection "Impact
   * diagnostics", doc/impact.md):
   * - compaction_front_depth, compaction_front_radius: the deepest point
   *   (z0 - z) and the largest |x| (r) where the target (volume fraction
   *   > 1/2) has lost more than the threshold of porosity (phi0 - phi);
   * - crater_depth, crater_radius: the cavity (target fraction below 1/2:
   *   impactor, gas, voids) connected to the impact point, found in square
   *   (r, depth) bins of the Crater bin size below z0 (in 3D in the plane
   *   y = 0): the bins below 1/2 connected through their edges to those
   *   of the axis column; the depth is the deepest such axis bin, the
   *   radius their outermost bin, each with the cavity shares
   *   (1 - fraction) of the last bin and the next;
   * - target_momentum: the momentum in the impact direction of the target
   *   without its escaping ejecta, integral of its partial density times
   *   -u_z (2 pi r weighted in r-z), and beta = target_momentum / the run's
   *   initial momentum in that direction (the impactor's m v): the
   *   momentum-transfer factor of a half-space;
   * - escaping_mass, ejecta_momentum: mass and upward momentum of the
   *   escaping ejecta, target above z0 moving up (u_z > 0) faster than
   *   the escape speed; beta_ejecta = 1 + ejecta_momentum / (m v), which
   *   equals beta once the impactor has given up its momentum;
   * - shock_pressure, shock_depth: the target's largest pressure within the
   *   axis band below z0 and its depth (the shock's decay along the axis,
   *   read as a curve of the two columns);
   * - target_momentum_out, ejecta_momentum_out: the -z momentum that left
   *   through the Target boundaries and the +z momentum through the Ejecta
   *   boundaries (time integrals of the boundary fluxes, the far field's
   *   pressure force removed), and beta_total, beta_ejecta_total: beta and
   *   beta_ejecta with them, the momentum transfer of a half-space larger
   *   than the domain.
   * Evaluated at the k + 1 Gauss points of every cell.
   */
  template <int dim>
  class ImpactDiagnostics
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// Reads the subsection; @p materials names the target.
    void
    parse_parameters(dealii::ParameterHandler                   &prm,
                     const physics::MaterialList                &materials,
                     std::shared_ptr<const eos::EquationOfState> eos,
                     bool                                        axisymmetric);

    bool
    enabled() const
    {
      return enable;
    }

    std::vector<std::string>
    column_names() const;

    /// Stops with an input error if a Target or Ejecta boundary is not one
    /// of the mesh's @p mesh_ids.
    void
    check_boundaries(
      const std::vector<dealii::types::boundary_id> &mesh_ids) const;

    /// The columns for @p solution; @p initial_momentum is the initial
    /// momentum along -z (beta's denominator); @p boundary_fluxes the time
    /// integrals of the boundary fluxes so far, the whole boundary's and
    /// then those of @p boundary_ids (dg::DGOperatorBase::
    /// take_boundary_fluxes()).
    std::vector<double>
    compute(const dealii::Mapping<dim>                    &mapping,
            const dealii::DoFHandler<dim>                 &dof_handler,
            const dg::VectorType                          &solution,
            double                                         initial_momentum,
            const std::vector<double>                     &boundary_fluxes,
            const std::vector<dealii::types::boundary_id> &boundary_ids) const;

  private:
    bool                                    enable       = false;
    bool                                    axisymmetric = false;
    std::string                             target;
    double                                  surface = 0., threshold = 0.01;
    double                                  escape_speed = 0.2, band = 0.25;
    double                                  bin_size = 0.25;
    std::vector<dealii::types::boundary_id> target_boundaries,
      ejecta_boundaries;
    std::shared_ptr<const physics::MaterialList> materials;
    std::shared_ptr<const eos::EquationOfState>  eos;
  };
} // namespace regolith::postprocess
