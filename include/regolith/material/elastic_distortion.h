// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <cmath>

namespace regolith::material::elastic_distortion
{
  using dealii::SymmetricTensor;
  using dealii::Tensor;

  /**
   * Relative deformation gradient of one step with constant L, the Cayley
   * (midpoint) approximation of exp(L dt): F = (I - L dt/2)^{-1}(I + L dt/2).
   */
  inline Tensor<2, 3>
  relative_deformation(const Tensor<2, 3> &L, const double dt)
  {
    const Tensor<2, 3> I = dealii::unit_symmetric_tensor<3>();
    return dealii::invert(I - 0.5 * dt * L) * (I + 0.5 * dt * L);
  }

  /**
   * Elastic trial of paper eq. (7) with Gamma = 0: B'_e <- F B'_e F^T, made
   * unimodular again (the -(2/3)(D:I)B'_e term of eq. 7).
   */
  inline SymmetricTensor<2, 3>
  push_forward(const Tensor<2, 3> &F, const SymmetricTensor<2, 3> &Be)
  {
    const Tensor<2, 3> Bt         = F * Tensor<2, 3>(Be) * dealii::transpose(F);
    const SymmetricTensor<2, 3> B = dealii::symmetrize(Bt);
    return B / std::cbrt(dealii::determinant(B));
  }

  /// Von Mises equivalent of T' = G dev(B'_e): sqrt(3/2) |T'|.
  inline double
  equivalent_stress(const double G, const SymmetricTensor<2, 3> &Be)
  {
    return G * std::sqrt(1.5) * dealii::deviator(Be).norm();
  }

  /**
   * Rate-independent limit of eq. (7) with A_d of eq. (8) (PHYSICS_NOTES §3):
   * if the equivalent stress exceeds Y, scale dev(B'_e) onto the yield
   * surface and restore det(B'_e) = 1 by choosing the isotropic part beta
   * (root of beta^3 - (d:d/2) beta + det d = 1, d = scaled deviator).
   * Returns the equivalent plastic-strain increment Gamma dt = (sigma_e^tr -
   * Y)/(3G) (0 if elastic).
   */
  inline double
  return_to_yield(SymmetricTensor<2, 3> &Be, const double G, const double Y)
  {
    const double sigma_trial = equivalent_stress(G, Be);
    if (sigma_trial <= Y || sigma_trial == 0.)
      return 0.;
    const SymmetricTensor<2, 3> d =
      (std::max(Y, 0.) / sigma_trial) * dealii::deviator(Be);
    const double q    = 0.5 * (d * d);
    const double r    = dealii::determinant(d);
    double       beta = dealii::trace(Be) / 3.;
    for (unsigned int k = 0; k < 50; ++k)
      {
        const double f  = beta * beta * beta - q * beta + r - 1.;
        const double df = 3. * beta * beta - q;
        const double db = f / df;
        beta -= db;
        if (std::abs(db) < 1e-15 * beta)
          break;
      }
    Be = beta * dealii::unit_symmetric_tensor<3>() + d;
    return (sigma_trial - Y) / (3. * G);
  }
} // namespace regolith::material::elastic_distortion
