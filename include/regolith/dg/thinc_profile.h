// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/tensor.h>

#include <cmath>
#include <vector>

namespace regolith::dg
{
  /**
   * The THINC profile of a volume fraction in one cell (Xiao, Honma &
   * Kono 2005, Int. J. Numer. Meth. Fluids 48:1023; the multi-dimensional
   * form with a plane through the cell of Ii et al. 2012, JCP 231:2328):
   *
   *   phi(xi) = (1 + tanh(beta (n . (xi - c) + d))) / 2
   *
   * in the unit coordinates xi of the cell (c its centre), with n the unit
   * normal along which the material increases and beta the steepness (the
   * profile rises from 0.12 to 0.88 over 2/beta of the cell). The offset d
   * is chosen so that the quadrature mean of phi over the k + 1 Gauss
   * points per direction, with the cell's weights, equals the requested
   * mean: interpolating phi at those points gives a polynomial of degree k
   * with exactly that mean.
   */
  template <int dim>
  class ThincProfile
  {
  public:
    explicit ThincProfile(const unsigned int n_points_1d)
      : quadrature(n_points_1d)
    {}

    unsigned int
    n_points() const
    {
      return quadrature.size();
    }

    /**
     * phi at the Gauss points (in deal.II's lexicographic order, x
     * fastest) for the unit @p normal and a @p mean in (0, 1), with the
     * quadrature @p weights of the cell (JxW, summing to 1). The offset
     * is found by bisection (monotone in d); a last constant shift of the
     * order of round-off makes the mean exact.
     */
    void
    evaluate(const dealii::Tensor<1, dim> &normal,
             const double                  mean,
             const double                  beta,
             const double                 *weights,
             double                       *phi) const
    {
      double reach = 0.;
      for (unsigned int d = 0; d < dim; ++d)
        reach += 0.5 * std::abs(normal[d]);
      // Beyond |d| = reach + 20/beta, phi is 0 or 1 to round-off at every
      // point.
      double     lo = -reach - 20. / beta, hi = reach + 20. / beta;
      const auto n  = quadrature.size();
      const auto at = [&](const double offset) {
        double sum = 0.;
        for (unsigned int q = 0; q < n; ++q)
          {
            double s = offset;
            for (unsigned int d = 0; d < dim; ++d)
              s += normal[d] * (quadrature.point(q)[d] - 0.5);
            phi[q] = 0.5 * (1. + std::tanh(beta * s));
            sum += weights[q] * phi[q];
          }
        return sum;
      };
      for (unsigned int it = 0; it < 64; ++it)
        {
          const double mid           = 0.5 * (lo + hi);
          (at(mid) < mean ? lo : hi) = mid;
        }
      const double shift = mean - at(0.5 * (lo + hi));
      for (unsigned int q = 0; q < n; ++q)
        phi[q] += shift;
    }

  private:
    dealii::QGauss<dim> quadrature;
  };
} // namespace regolith::dg
