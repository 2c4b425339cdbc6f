// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/problem/noh_problem.h>

#include <cmath>

namespace regolith::problem
{
  template <int dim>
  NohProblem<dim>::NohProblem(const double              gamma,
                              const double              density,
                              const double              speed,
                              const double              pressure,
                              const dealii::Point<dim> &center,
                              const bool                axisymmetric)
    : gamma(gamma)
    , density(density)
    , speed(speed)
    , pressure(pressure)
    , center(center)
    , n(axisymmetric ? 3 : dim)
  {
    check_input(gamma > 1., "Initial conditions/Type", "Noh needs gamma > 1");
    check_input(!axisymmetric || center[0] == 0.,
                "Initial conditions/Noh/Center",
                "must lie on the axis (x = r = 0) in r-z: the implosion is "
                "spherical around it");
  }


  template <int dim>
  double
  NohProblem<dim>::shock_radius(const double time) const
  {
    return 0.5 * (gamma - 1.) * speed * time;
  }


  template <int dim>
  PrimitiveState<dim>
  NohProblem<dim>::value(const dealii::Point<dim> &x, const double time) const
  {
    const double        r = x.distance(center);
    const double        g = (gamma + 1.) / (gamma - 1.);
    PrimitiveState<dim> s;
    if (time > 0. && r < shock_radius(time))
      {
        // Shocked gas at rest: the pre-shock density at the shock is
        // rho0 g^(n-1) (1 + u0/D = g), the shock multiplies it by g, and the
        // momentum jump gives p = rho_pre (u0 + D) u0 = rho_pre u0^2
        // (gamma+1)/2.
        const double pre = density * std::pow(g, n - 1);
        s.density        = pre * g;
        s.pressure       = pre * speed * speed * 0.5 * (gamma + 1.);
        return s;
      }
    // Cold converging gas: a fluid element at r came from r + u0 t, so
    // continuity in n dimensions compresses it by ((r + u0 t)/r)^(n-1).
    const double compression =
      r > 0. ? std::pow(1. + speed * time / r, n - 1) : 1.;
    s.density  = density * compression;
    s.pressure = pressure * std::pow(compression, gamma);
    if (r > 0.)
      for (unsigned int d = 0; d < dim; ++d)
        s.velocity[d] = -speed * (x[d] - center[d]) / r;
    return s;
  }

  template class NohProblem<1>;
  template class NohProblem<2>;
  template class NohProblem<3>;
} // namespace regolith::problem
