// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>

#include <regolith/dg/dg_operator.h>

#include <memory>
#include <string>
#include <vector>

namespace regolith::sources
{
  /**
   * The gravitational potential of the run's own mass (subsection
   * "Gravity", doc/standoff.md): Poisson's equation
   *   laplacian(phi) = 4 pi G rho
   * on the run's mesh with continuous FE_Q elements (in r-z with the
   * weight r, the axis a natural symmetry boundary), the far field phi =
   * -G M / |x - x_c| (M the mass, x_c its centre) on the other boundaries,
   * solved by CG with Trilinos' algebraic multigrid (ML). Recomputed every
   * Recompute interval steps; it gives the escape speed sqrt(-2 phi) and
   * the bound and unbound mass (specific kinetic plus potential energy
   * below or above zero) for statistics.csv.
   *
   * 3D, or r-z.
   */
  template <int dim>
  class SelfGravity
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm, bool axisymmetric);

    bool
    enabled() const
    {
      return enable;
    }

    /// Steps between solves (0: only at t = 0).
    unsigned int
    interval() const
    {
      return recompute_interval;
    }

    /**
     * Solves for phi from the mixture density of @p solution (component
     * 0 of the DG system on @p dg_dofs); @p axis_id is the r = 0 boundary
     * in r-z (no Dirichlet condition there).
     */
    void
    solve(const dealii::Mapping<dim>    &mapping,
          const dealii::DoFHandler<dim> &dg_dofs,
          const dg::VectorType          &solution,
          dealii::types::boundary_id     axis_id);

    /// Statistics columns: the potential at the Report points, the bound
    /// and the unbound mass, the bound material's mass-weighted velocity
    /// (bound_velocity_z in r-z; x, y, z in 3D: the deflection) and the
    /// velocity at the Report points (velocity_<i>_<r|z> or _<x|y|z>).
    std::vector<std::string>
    column_names() const;

    /// Values of column_names() for @p solution with the last solve's phi.
    std::vector<double>
    columns(const dealii::Mapping<dim>    &mapping,
            const dealii::DoFHandler<dim> &dg_dofs,
            const dg::VectorType          &solution) const;

    /// One line for the log after a solve: mass, centre, potentials and
    /// escape speeds at the Report points, CG iterations.
    std::string
    describe() const;

    /// phi at @p x (collective: every rank calls it).
    double
    potential(const dealii::Mapping<dim> &mapping,
              const dealii::Point<dim>   &x) const;

  private:
    bool                            enable             = false;
    bool                            axisymmetric       = false;
    double                          G                  = 6.674e-11;
    unsigned int                    degree             = 2;
    unsigned int                    recompute_interval = 0;
    double                          tolerance          = 1e-10;
    std::vector<dealii::Point<dim>> report_points;

    std::shared_ptr<dealii::DoFHandler<dim>> dofs;
    dealii::TrilinosWrappers::MPI::Vector    phi; // ghosted
    double                                   mass = 0.;
    dealii::Point<dim>                       centre;
    unsigned int                             iterations = 0;
    std::vector<double>                      report_values;
  };
} // namespace regolith::sources
