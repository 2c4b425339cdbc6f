// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Shared by the solid_* tests: the exact states of a piston driving an
// elastic-plastic solid in uniaxial strain, for any EOS and the
// neo-Hookean von Mises model of the solver (material::VonMises).
#pragma once

#include <regolith/eos/equation_of_state.h>

#include <cmath>
#include <functional>

namespace solid_test
{
  /// Root of f in [a, b] by bisection (f(a), f(b) of opposite signs).
  inline double
  bisect(const std::function<double(double)> &f, double a, double b)
  {
    const bool fa = f(a) > 0.;
    for (unsigned int k = 0; k < 200; ++k)
      {
        const double c              = 0.5 * (a + b);
        ((f(c) > 0.) == fa ? a : b) = c;
      }
    return 0.5 * (a + b);
  }

  /// A uniaxial-strain state: density, total specific energy (with the
  /// stored part), normal stress sigma_xx (tension positive), pressure,
  /// stored elastic energy per volume.
  struct UniaxialState
  {
    double rho, e, sigma, p, W = 0.;
  };

  struct Exact
  {
    UniaxialState yield, plastic;
    double        u_y, elastic_speed, plastic_speed;
  };

  /// Rankine-Hugoniot states of the piston problem for our EOS and model.
  inline Exact
  piston_solution(const regolith::eos::EquationOfState &eos,
                  const double                          rho0,
                  const double                          G,
                  const double                          Y,
                  const double                          u_piston)
  {
    // Stress and stored energy per volume of a state on the elastic branch
    // (l = rho0/rho) or on the yield surface (plastic).
    const auto deviator =
      [&](const double rho, const bool plastic, double &s_xx, double &W) {
        if (!plastic)
          {
            const double l  = rho0 / rho;
            const double bx = std::pow(l, 4. / 3.), by = std::pow(l, -2. / 3.);
            s_xx = G * 2. / 3. * (bx - by);
            W    = 0.5 * G * (bx + 2. * by - 3.);
            return;
          }
        const double y    = Y / G;
        const double beta = bisect(
          [&](const double b) {
            return (b - 2. * y / 3.) * (b + y / 3.) * (b + y / 3.) - 1.;
          },
          0.5,
          2.);
        s_xx = -2. / 3. * Y;
        W    = 1.5 * G * (beta - 1.);
      };
    // The state at density rho behind a jump from (rho1, e1, sigma1):
    // e from the energy condition e - e1 = -(sigma + sigma1)/2 (1/rho1 -
    // 1/rho) by fixed-point iteration.
    const auto behind =
      [&](const UniaxialState &ahead, const double rho, const bool plastic) {
        double s_xx, W;
        deviator(rho, plastic, s_xx, W);
        UniaxialState s{rho, ahead.e, 0., 0., W};
        for (unsigned int it = 0; it < 100; ++it)
          {
            s.p     = eos.pressure(rho, s.e - W / rho);
            s.sigma = -s.p + s_xx;
            s.e     = ahead.e -
                  0.5 * (s.sigma + ahead.sigma) * (1. / ahead.rho - 1. / rho);
          }
        return s;
      };
    Exact               x;
    const UniaxialState rest{rho0, 0., 0., 0., 0.};
    // Elastic limit: G (l^-2/3 - l^4/3) = Y.
    const double l_y = bisect(
      [&](const double l) {
        return G * (std::pow(l, -2. / 3.) - std::pow(l, 4. / 3.)) - Y;
      },
      0.9,
      1.);
    x.yield = behind(rest, rho0 / l_y, false);
    // Mass and momentum: rho0 D = rho (D - u), -sigma = rho0 D u.
    x.elastic_speed =
      std::sqrt(-x.yield.sigma / (rho0 * (1. - rho0 / x.yield.rho)));
    x.u_y = -x.yield.sigma / (rho0 * x.elastic_speed);
    // Plastic wave to u = u_piston: the density at which the momentum
    // condition sigma1 - sigma2 = m (u2 - u1), m = rho1 rho2 (u2 - u1) /
    // (rho2 - rho1), holds.
    const auto residual = [&](const double rho2) {
      const UniaxialState s  = behind(x.yield, rho2, true);
      const double        du = u_piston - x.u_y;
      const double        m  = x.yield.rho * rho2 * du / (rho2 - x.yield.rho);
      return x.yield.sigma - s.sigma - m * du;
    };
    const double rho2 = bisect(residual, x.yield.rho * 1.0001, 1.1 * rho0);
    x.plastic         = behind(x.yield, rho2, true);
    const double m =
      x.yield.rho * rho2 * (u_piston - x.u_y) / (rho2 - x.yield.rho);
    x.plastic_speed = x.u_y + m / x.yield.rho;
    return x;
  }
} // namespace solid_test
