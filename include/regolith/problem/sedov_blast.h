// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/point.h>

#include <regolith/problem/primitive_solution.h>

#include <vector>

namespace regolith::problem
{
  /**
   * The Sedov-Taylor point blast in an ideal gas at rest (Sedov 1959, ch. IV;
   * Taylor 1950), planar in 1D, cylindrical in 2D, spherical in 3D and in
   * 2D r-z (@p axisymmetric: n = 3, the centre on the axis, E the energy of
   * the whole sphere, deposited in the cylinder r < a, |z - c| < a).
   *
   * t = 0: the blast energy E (for the whole line, plane or space; per unit
   * area in 1D, per unit length in 2D) is spread uniformly over the box
   * |x_d - c_d| < a around the centre c, on top of the ambient state
   * (rho0, 0, p0). If the box faces lie on cell faces, a DG projection holds
   * the energy exactly: E times the part of the box inside the domain (E/4
   * for a quadrant with c in its corner) plus p0/(gamma-1) |domain|.
   *
   * t > 0: the self-similar solution of a point blast into cold gas
   * (p0 -> 0): with n = dim, delta = 2/(n + 2), shock radius
   * R(t) = (E t^2 / (alpha rho0))^(1/(n+2)), xi = r/R, rho = rho0 G(xi),
   * u = R' U(xi), p = rho0 R'^2 P(xi). G, U, P solve the similarity ODEs
   *   (U - xi) G' + G (U' + (n-1) U/xi) = 0,
   *   (delta-1)/delta U + (U - xi) U' + P'/G = 0,
   *   2 (delta-1)/delta + (U - xi) (P'/P - gamma G'/G) = 0,
   * integrated inwards from the strong-shock state G = (gamma+1)/(gamma-1),
   * U = P = 2/(gamma+1) at xi = 1; alpha = sigma_n delta^2
   * int_0^1 (G U^2/2 + P/(gamma-1)) xi^(n-1) dxi (sigma = 2, 2 pi, 4 pi)
   * makes the energy E. For gamma = 1.4 this gives alpha = 1.0775, 0.98407,
   * 0.85107 in 1D/2D/3D (Kamm & Timmes 2007 list 0.9840 and 0.8510).
   * It is the limit of the deposit for t >> the deposit's time scale, so
   * errors against it measure the shock position and profile.
   */
  template <int dim>
  class SedovBlast : public PrimitiveSolution<dim>
  {
  public:
    SedovBlast(double                    gamma,
               double                    energy,
               double                    half_width,
               double                    density,
               double                    pressure,
               const dealii::Point<dim> &center,
               bool                      axisymmetric = false);

    PrimitiveState<dim>
    value(const dealii::Point<dim> &x, double time) const override;

    /// The similarity solution for t > 0 (see the class documentation).
    bool
    is_exact() const override
    {
      return true;
    }

    /// R(t) of the similarity solution.
    double
    shock_radius(double time) const;

    /// The similarity constant alpha.
    double
    alpha() const
    {
      return alpha_value;
    }

  private:
    double             gamma, energy, half_width, density, pressure;
    dealii::Point<dim> center;
    /// r-z (2D): a spherical blast (n = 3) with its centre on the axis.
    bool axisymmetric;
    /// The symmetry: 1 planar, 2 cylindrical, 3 spherical.
    int    n;
    double alpha_value = 0.;
    /// G, U, P on the uniform grid xi_i = xi_min + i dxi, i = 0..n.
    double              xi_min = 0., dxi = 0.;
    std::vector<double> G, U, P;
  };
} // namespace regolith::problem
