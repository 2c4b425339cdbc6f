// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/problem/primitive_solution.h>

#include <array>

namespace regolith::problem
{
  /**
   * The isentropic vortex of Shu (1998) / Yee et al. (1999) in an ideal gas,
   * an exact solution translating with the background velocity u_inf:
   * with r the distance to the moving centre,
   * \f$\delta u = \frac{\epsilon}{2\pi} e^{(1-r^2)/2} (-(y-y_c), x-x_c)\f$,
   * \f$T = 1 - \frac{(\gamma-1)\epsilon^2}{8\gamma\pi^2} e^{1-r^2}\f$,
   * \f$\rho = T^{1/(\gamma-1)}\f$, \f$p = \rho T\f$ (background rho = p = 1).
   * Directions flagged periodic wrap the centre with the box period.
   */
  template <int dim>
  class IsentropicVortex : public PrimitiveSolution<dim>
  {
  public:
    IsentropicVortex(double                         gamma,
                     double                         strength,
                     const dealii::Point<dim>      &center,
                     const dealii::Tensor<1, dim>  &background_velocity,
                     const std::array<double, dim> &periods);

    PrimitiveState<dim>
    value(const dealii::Point<dim> &x, double time) const override;

    bool
    is_exact() const override
    {
      return true;
    }

  private:
    double                  gamma, strength;
    dealii::Point<dim>      center;
    dealii::Tensor<1, dim>  background_velocity;
    std::array<double, dim> periods; ///< 0 where not periodic
  };
} // namespace regolith::problem
