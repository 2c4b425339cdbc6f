// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/numbers.h>

#include <regolith/base/exceptions.h>
#include <regolith/problem/sedov_blast.h>

#include <array>
#include <cmath>

namespace regolith::problem
{
  namespace
  {
    using Similarity = std::array<double, 3>; // G, U, P

    /// d(G, U, P)/dxi of the similarity ODEs (class documentation), solved
    /// for the derivatives: eliminating G' and P' leaves one equation for U'.
    Similarity
    similarity_rhs(const double      xi,
                   const Similarity &y,
                   const double      gamma,
                   const int         n)
    {
      const double delta   = 2. / (n + 2.);
      const double a       = (delta - 1.) / delta;
      const auto [G, U, P] = y;
      const double W       = U - xi;
      const double dU =
        (-a * U * W + (n - 1) * gamma * P * U / (G * xi) + 2. * a * P / G) /
        (W * W - gamma * P / G);
      const double dG = -G * (dU + (n - 1) * U / xi) / W;
      const double dP = P * (gamma * dG / G - 2. * a / W);
      return {{dG, dU, dP}};
    }
  } // namespace


  template <int dim>
  SedovBlast<dim>::SedovBlast(const double              gamma,
                              const double              energy,
                              const double              half_width,
                              const double              density,
                              const double              pressure,
                              const dealii::Point<dim> &center,
                              const bool                axisymmetric)
    : gamma(gamma)
    , energy(energy)
    , half_width(half_width)
    , density(density)
    , pressure(pressure)
    , center(center)
    , axisymmetric(axisymmetric)
    , n(axisymmetric ? 3 : dim)
  {
    check_input(gamma > 1., "Initial conditions/Type", "Sedov needs gamma > 1");
    check_input(!axisymmetric || center[0] == 0.,
                "Initial conditions/Sedov blast/Center",
                "must lie on the axis (x = r = 0) in r-z: the blast is a "
                "sphere around it");

    // Classical RK4 inwards from the shock; the profile is smooth on (0, 1]
    // and G falls like a power of xi, so a uniform grid suffices.
    const unsigned int n_steps = 20000;
    xi_min                     = 1e-3;
    dxi                        = (1. - xi_min) / n_steps;
    G.resize(n_steps + 1);
    U.resize(n_steps + 1);
    P.resize(n_steps + 1);
    Similarity y = {
      {(gamma + 1.) / (gamma - 1.), 2. / (gamma + 1.), 2. / (gamma + 1.)}};
    const auto store = [&](const unsigned int i) {
      G[i] = y[0];
      U[i] = y[1];
      P[i] = y[2];
    };
    store(n_steps);
    const auto axpy = [](const Similarity &y, double h, const Similarity &k) {
      return Similarity{{y[0] + h * k[0], y[1] + h * k[1], y[2] + h * k[2]}};
    };
    for (unsigned int i = n_steps; i > 0; --i)
      {
        const double xi = xi_min + i * dxi, h = -dxi;
        const auto   k1 = similarity_rhs(xi, y, gamma, n);
        const auto   k2 =
          similarity_rhs(xi + 0.5 * h, axpy(y, 0.5 * h, k1), gamma, n);
        const auto k3 =
          similarity_rhs(xi + 0.5 * h, axpy(y, 0.5 * h, k2), gamma, n);
        const auto k4 = similarity_rhs(xi + h, axpy(y, h, k3), gamma, n);
        for (unsigned int c = 0; c < 3; ++c)
          y[c] += h / 6. * (k1[c] + 2. * k2[c] + 2. * k3[c] + k4[c]);
        store(i - 1);
      }

    // Energy integral (trapezoidal rule; below xi_min the pressure is flat
    // and the kinetic energy negligible).
    double integral =
      P[0] / (gamma - 1.) * std::pow(xi_min, n) / static_cast<double>(n);
    for (unsigned int i = 0; i <= n_steps; ++i)
      {
        const double xi = xi_min + i * dxi;
        const double f  = (0.5 * G[i] * U[i] * U[i] + P[i] / (gamma - 1.)) *
                         std::pow(xi, n - 1.);
        integral += (i == 0 || i == n_steps ? 0.5 : 1.) * dxi * f;
      }
    const double sigma = n == 1 ? 2. :
                         n == 2 ? 2. * dealii::numbers::PI :
                                  4. * dealii::numbers::PI;
    const double delta = 2. / (n + 2.);
    alpha_value        = sigma * delta * delta * integral;
  }


  template <int dim>
  double
  SedovBlast<dim>::shock_radius(const double time) const
  {
    return std::pow(energy * time * time / (alpha_value * density),
                    1. / (n + 2.));
  }


  template <int dim>
  PrimitiveState<dim>
  SedovBlast<dim>::value(const dealii::Point<dim> &x, const double time) const
  {
    PrimitiveState<dim> s;
    s.density  = density;
    s.pressure = pressure;
    if (time <= 0.)
      {
        // The deposit: uniform internal energy E / V in the box, of volume
        // (2a)^dim, or in r-z 2 pi a^3 (the cylinder r < a, |z - c| < a).
        bool inside = true;
        for (unsigned int d = 0; d < dim; ++d)
          inside = inside && std::abs(x[d] - center[d]) < half_width;
        const double volume =
          axisymmetric ? 2. * dealii::numbers::PI * std::pow(half_width, 3) :
                         std::pow(2. * half_width, dim);
        if (inside)
          s.pressure += (gamma - 1.) * energy / volume;
        return s;
      }

    const double R  = shock_radius(time);
    const double r  = x.distance(center);
    const double xi = r / R;
    if (xi >= 1.)
      return s;
    const double dR = 2. / (n + 2.) * R / time;
    double       g, u, p;
    if (xi <= xi_min)
      {
        // Centre: flat pressure, velocity linear in r, density ~ 0.
        g = G[0];
        u = U[0] * xi / xi_min;
        p = P[0];
      }
    else
      {
        const double       position = (xi - xi_min) / dxi;
        const unsigned int i = std::min<unsigned int>(position, G.size() - 2);
        const double       w = position - i;
        g                    = (1. - w) * G[i] + w * G[i + 1];
        u                    = (1. - w) * U[i] + w * U[i + 1];
        p                    = (1. - w) * P[i] + w * P[i + 1];
      }
    s.density  = density * g;
    s.pressure = density * dR * dR * p;
    if (r > 0.)
      for (unsigned int d = 0; d < dim; ++d)
        s.velocity[d] = dR * u * (x[d] - center[d]) / r;
    return s;
  }

  template class SedovBlast<1>;
  template class SedovBlast<2>;
  template class SedovBlast<3>;
} // namespace regolith::problem
