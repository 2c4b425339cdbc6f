// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/eos/reference_isentrope.h>

#include <cmath>

namespace regolith::eos
{
  void
  ReferenceIsentrope::initialize(
    const std::function<double(double, double)> &pressure,
    const double                                 rho0_in,
    const double                                 e0,
    const double                                 eta_min,
    const double                                 eta_max,
    const unsigned int                           n_intervals)
  {
    rho0  = rho0_in;
    x_min = std::log(eta_min);
    dx    = (std::log(eta_max) - x_min) / n_intervals;
    energies.assign(n_intervals + 1, 0.);
    slopes.assign(n_intervals + 1, 0.);

    // In x = ln(rho/rho0): de/dx = rho de/drho = p(rho, e)/rho.
    const auto rhs = [&](const double x, const double e) {
      const double rho = rho0 * std::exp(x);
      return pressure(rho, e) / rho;
    };
    // Start at the node nearest to x = 0 (rho = rho0) and integrate both
    // ways; the start node is moved onto x = 0 exactly by one partial step.
    const unsigned int i0 =
      static_cast<unsigned int>(std::lround((0. - x_min) / dx));
    {
      const double x_target = x_min + i0 * dx;
      double       e        = e0;
      const double h        = x_target; // from x = 0 to the node
      const double k1       = rhs(0., e);
      const double k2       = rhs(0.5 * h, e + 0.5 * h * k1);
      const double k3       = rhs(0.5 * h, e + 0.5 * h * k2);
      const double k4       = rhs(h, e + h * k3);
      energies[i0]          = e + h / 6. * (k1 + 2. * k2 + 2. * k3 + k4);
    }
    for (int direction : {+1, -1})
      {
        const double h = direction * dx;
        for (int i = i0; i + direction >= 0 &&
                         i + direction <= static_cast<int>(n_intervals);
             i += direction)
          {
            const double x  = x_min + i * dx;
            const double e  = energies[i];
            const double k1 = rhs(x, e);
            const double k2 = rhs(x + 0.5 * h, e + 0.5 * h * k1);
            const double k3 = rhs(x + 0.5 * h, e + 0.5 * h * k2);
            const double k4 = rhs(x + h, e + h * k3);
            energies[i + direction] =
              e + h / 6. * (k1 + 2. * k2 + 2. * k3 + k4);
          }
      }
    for (unsigned int i = 0; i <= n_intervals; ++i)
      {
        const double rho = rho_at(i);
        slopes[i]        = pressure(rho, energies[i]) / (rho * rho);
      }
  }
} // namespace regolith::eos
