// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/point.h>

#include <regolith/problem/primitive_solution.h>

namespace regolith::problem
{
  /**
   * Noh's implosion (Noh 1987) in an ideal gas: cold gas of density rho0
   * flows radially towards @p center with speed u0 (planar in 1D,
   * cylindrical in 2D, spherical in 3D and in 2D r-z with @p axisymmetric,
   * the centre then on the axis). A shock of speed
   * D = (gamma - 1) u0 / 2 runs outwards and leaves gas at rest behind it.
   * With n the symmetry (dim, or 3 in r-z) and g = (gamma + 1)/(gamma - 1),
   * for p0 -> 0:
   *  - r > D t: rho = rho0 (1 + u0 t / r)^(n-1), u = -u0 (x - c)/r,
   *    p = p0 (rho/rho0)^gamma (isentropic compression of the cold gas);
   *  - r < D t: rho = rho0 g^n, u = 0, p = rho0 u0^2 g^(n-1) (gamma + 1)/2.
   * (Jump conditions with the pre-shock state at r = D t; Noh 1987 eqs. 2.1
   * to 2.5.) For gamma = 5/3 in 2D: D = u0/3, rho = 16 rho0, p = 16/3
   * rho0 u0^2; spherical: rho = 64 rho0, p = 64/3 rho0 u0^2. This is the exact
   * solution in the limit of a cold gas; the pressure p0 > 0 (needed for an
   * admissible state) changes it by O(p0).
   */
  template <int dim>
  class NohProblem : public PrimitiveSolution<dim>
  {
  public:
    NohProblem(double                    gamma,
               double                    density,
               double                    speed,
               double                    pressure,
               const dealii::Point<dim> &center,
               bool                      axisymmetric = false);

    PrimitiveState<dim>
    value(const dealii::Point<dim> &x, double time) const override;

    bool
    is_exact() const override
    {
      return true;
    }

    /// Shock radius D t.
    double
    shock_radius(double time) const;

  private:
    double             gamma, density, speed, pressure;
    dealii::Point<dim> center;
    /// The symmetry n: dim, or 3 in r-z (a spherical implosion).
    int n;
  };
} // namespace regolith::problem
