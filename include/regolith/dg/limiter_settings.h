// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

namespace regolith::dg
{
  /**
   * Shock capturing and positivity, applied after every Runge–Kutta stage
   * (DGOperatorBase::limit()).
   *
   * Shock capturing: the modal-energy indicator of Hennemann et al. (2021,
   * eqs. 35–37) on rho p gives a blending factor alpha in [0, alpha_max] per
   * cell, and the cell's polynomial is pulled towards its mean,
   * w <- w_mean + (1 - alpha)(w - w_mean). Smooth cells (alpha = 0) keep
   * full order. Positivity: the scaling limiter of Zhang & Shu (2010)
   * towards the cell mean, so that density and specific internal energy are
   * admissible (rho > eps, e > the EOS's minimum_internal_energy(rho)) at
   * the points of PositivityPoints (the unphysical-state guard checks the
   * same points). Local density bounds: the same scaling keeps rho at those
   * points within the means of the cell and its face neighbours. All
   * conserve each cell's mean.
   */
  struct LimiterSettings
  {
    bool   shock_capturing = false;
    double alpha_max       = 0.05;
    double alpha_min       = 1e-3;
    bool   positivity      = false;
    /// Keep rho at the positivity points within the smallest and largest
    /// mean density of the cell and its face neighbours.
    bool density_bounds = false;

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    /// Reads subsection "Shock capturing" at the current level.
    void
    parse_parameters(dealii::ParameterHandler &prm);
  };
} // namespace regolith::dg
