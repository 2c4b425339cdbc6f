// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>

#include <regolith/dg/dg_operator.h>
#include <regolith/problem/material_regions.h>

#include <map>
#include <string>
#include <vector>

namespace regolith::sources
{
  /// What deposit() did, for the run's log and statistics.csv.
  struct DepositionReport
  {
    /// Energy put into the state, J.
    double deposited = 0.;
    /// Energy the burst sends out in the absorbed channel (coupled
    /// fraction times yield), J.
    double emitted = 0.;
    /// Cell energies below zero from the face quadrature, set to zero, J.
    double clipped = 0.;
    /// Cells that received energy, and the smallest of their diameters, m.
    unsigned int n_cells  = 0;
    double       min_cell = 0.;
    /// lambda / the densest absorber in those cells, m.
    double efold_depth = 0.;
  };

  /**
   * A point burst's energy deposited into the absorbing materials at t = 0
   * (subsection "Energy deposition", doc/standoff.md): the burst sends
   * E_0 isotropically; along each ray the energy is attenuated
   * exponentially in areal mass m = integral of rho ds (Beer-Lambert, one
   * mass attenuation length lambda for every absorbing material), so the
   * energy per volume at x is
   *   q = E_0 / (4 pi r^2) (rho / lambda) T,  T = exp(-m(x) / lambda),
   * r = |x - x_b|. Shadowing comes with the rays: material between the
   * burst and x is counted in m.
   *
   * q = -E_0 / (4 pi) div(r_hat T / r^2), so a cell's energy is the
   * transmitted fluence through its faces, -E_0 / (4 pi) times the
   * integral of T (r_hat . n) / r^2 over the faces: exact however thin
   * the layer is within the cell (T is integrated on the faces with
   * adaptive subdivision), and the cell energies sum to what crosses the
   * body's surface. Within the cell, the energy follows q at the Gauss
   * points (or is uniform where q vanishes there), limited to stay
   * non-negative at the cell's Gauss-Lobatto points.
   *
   * 3D, or r-z with the burst on the axis.
   */
  template <int dim>
  class EnergyDeposition
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// Reads the subsection; @p regions are the run's materials.
    void
    parse_parameters(dealii::ParameterHandler            &prm,
                     const problem::MaterialRegions<dim> &regions,
                     bool                                 axisymmetric);

    bool
    enabled() const
    {
      return enable;
    }

    /**
     * Adds the deposit to the energies of @p solution (a multi-material
     * state, nodal at the Gauss points as problem::MaterialRegions::
     * interpolate() writes it): the mixture's and the absorbing
     * materials', shared by their partial densities.
     */
    DepositionReport
    deposit(const dealii::Mapping<dim>    &mapping,
            const dealii::DoFHandler<dim> &dof_handler,
            dg::VectorType                &solution) const;

    /// The burst's position.
    const dealii::Point<dim> &
    burst() const
    {
      return burst_point;
    }

    /// Areal mass of the absorbing materials from the burst to @p x,
    /// kg/m^2, stopping once it exceeds @p limit.
    double
    areal_mass(const dealii::Point<dim> &x, double limit) const;

    /// The absorbing density at @p x (0 outside the absorbing materials).
    double
    absorbing_density(const dealii::Point<dim> &x) const;

    /// Mass attenuation length lambda, kg/m^2.
    double
    attenuation_length() const
    {
      return lambda;
    }

    /// One line for the log: energies, depth against the cells.
    std::string
    describe(const DepositionReport &report) const;

  private:
    /// Transmission T at @p x.
    double
    transmission(const dealii::Point<dim> &x) const;

    /// -1/(4 pi) times the integral of T (r_hat . n) / r^2 over face @p f
    /// of @p cell (outward normal), per unit E_0; @p cache keeps each face's
    /// integral for the cell on its other side.
    template <typename Cell>
    double
    face_flux(const Cell                     &cell,
              unsigned int                    f,
              std::map<unsigned int, double> &cache) const;

    bool                                 enable       = false;
    bool                                 axisymmetric = false;
    const problem::MaterialRegions<dim> *regions      = nullptr;
    dealii::Point<dim>                   burst_point;
    /// Energy: deposited into the body (true) or the device's yield.
    bool              given_as_deposited = true;
    double            energy             = 0.; // J
    double            coupled_fraction   = 1.;
    double            lambda             = 200.; // kg/m^2
    std::string       profile;
    std::vector<char> absorbing; // per material
    double            ray_step    = 0.25;
    double            max_density = 0.;
  };
} // namespace regolith::sources
