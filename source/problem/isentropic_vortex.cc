// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/numbers.h>

#include <regolith/base/exceptions.h>
#include <regolith/problem/isentropic_vortex.h>

#include <cmath>

namespace regolith::problem
{
  template <int dim>
  IsentropicVortex<dim>::IsentropicVortex(
    const double                   gamma,
    const double                   strength,
    const dealii::Point<dim>      &center,
    const dealii::Tensor<1, dim>  &background_velocity,
    const std::array<double, dim> &periods)
    : gamma(gamma)
    , strength(strength)
    , center(center)
    , background_velocity(background_velocity)
    , periods(periods)
  {
    check_input(dim >= 2,
                "Initial conditions/Type",
                "the isentropic vortex needs dimension 2 or 3");
  }


  template <int dim>
  PrimitiveState<dim>
  IsentropicVortex<dim>::value(const dealii::Point<dim> &x,
                               const double              time) const
  {
    using dealii::numbers::PI;
    // Offset from the moving centre, wrapped into [-L/2, L/2) if periodic.
    dealii::Tensor<1, dim> r;
    for (unsigned int d = 0; d < dim; ++d)
      {
        r[d] = x[d] - center[d] - background_velocity[d] * time;
        if (periods[d] > 0.)
          r[d] -= periods[d] * std::floor(r[d] / periods[d] + 0.5);
      }
    const double r2   = r[0] * r[0] + r[1] * r[1];
    const double bump = std::exp(0.5 * (1. - r2));
    const double du   = strength / (2. * PI) * bump;
    const double T    = 1. - (gamma - 1.) * strength * strength /
                            (8. * gamma * PI * PI) * bump * bump;

    PrimitiveState<dim> s;
    s.density  = std::pow(T, 1. / (gamma - 1.));
    s.velocity = background_velocity;
    s.velocity[0] -= du * r[1];
    s.velocity[1] += du * r[0];
    s.pressure = s.density * T;
    return s;
  }

  template class IsentropicVortex<1>;
  template class IsentropicVortex<2>;
  template class IsentropicVortex<3>;
} // namespace regolith::problem
