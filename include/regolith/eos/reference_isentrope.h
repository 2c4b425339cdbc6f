// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace regolith::eos
{
  /**
   * A reference isentrope \f$e_c(\rho)\f$ through \f$(\rho_0, e_0)\f$,
   * \f$de_c/d\rho = p(\rho, e_c)/\rho^2\f$ (PHYSICS_NOTES §5). It is the
   * "cold" energy that a temperature model subtracts from the specific
   * internal energy: \f$e_{th} = e - e_c(\rho)\f$.
   *
   * The ODE is integrated once with RK4 on a grid uniform in
   * \f$\ln(\rho/\rho_0)\f$; evaluation is a cubic Hermite interpolation that
   * uses the exact slope \f$p/\rho^2\f$ at the nodes, so it is C1 and
   * allocation-free. Outside the table the energy is extended linearly.
   */
  class ReferenceIsentrope
  {
  public:
    ReferenceIsentrope() = default;

    /**
     * Tabulate for \f$\rho/\rho_0 \in [\eta_{min}, \eta_{max}]\f$ with
     * @p n_intervals intervals; @p pressure is \f$p(\rho, e)\f$ in Pa and
     * the isentrope passes through \f$(\rho_0, e_0)\f$.
     */
    void
    initialize(const std::function<double(double, double)> &pressure,
               double                                       rho0,
               double                                       e0          = 0.,
               double                                       eta_min     = 0.3,
               double                                       eta_max     = 6.,
               unsigned int                                 n_intervals = 4000);

    /// Cold energy \f$e_c(\rho)\f$ in J/kg (0 before initialize()).
    double
    energy(const double rho) const
    {
      if (energies.empty())
        return 0.;
      const double x = std::log(rho / rho0);
      if (x <= x_min)
        return energies.front() + slopes.front() * (rho - rho_at(0));
      const unsigned int n = energies.size() - 1;
      if (x >= x_min + n * dx)
        return energies.back() + slopes.back() * (rho - rho_at(n));
      const unsigned int i =
        std::min<unsigned int>(static_cast<unsigned int>((x - x_min) / dx),
                               n - 1);
      // Hermite on x = ln(rho/rho0): de/dx = rho de/drho.
      const double t   = (x - x_min) / dx - i;
      const double m0  = slopes[i] * rho_at(i) * dx;
      const double m1  = slopes[i + 1] * rho_at(i + 1) * dx;
      const double h00 = (1. + 2. * t) * (1. - t) * (1. - t);
      const double h10 = t * (1. - t) * (1. - t);
      const double h01 = t * t * (3. - 2. * t);
      const double h11 = t * t * (t - 1.);
      return h00 * energies[i] + h10 * m0 + h01 * energies[i + 1] + h11 * m1;
    }

  private:
    double
    rho_at(const unsigned int i) const
    {
      return rho0 * std::exp(x_min + i * dx);
    }

    double              rho0  = 1.;
    double              x_min = 0.;
    double              dx    = 1.;
    std::vector<double> energies; // e_c at the nodes, J/kg
    std::vector<double> slopes;   // de_c/drho = p/rho^2 at the nodes
  };
} // namespace regolith::eos
