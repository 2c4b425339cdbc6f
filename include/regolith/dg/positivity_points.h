// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>

#include <deal.II/fe/fe_dgq.h>

#include <array>
#include <vector>

namespace regolith::dg
{
  /**
   * The points of a cell at which the positivity limiter makes the state
   * admissible and the unphysical-state guard checks it, and whose wave
   * speeds bound the time step: the same set for all three.
   *
   * Zhang & Shu (2010) and Zhang, Xia & Shu (2012) write the new cell mean
   * of a forward-Euler step (an SSP Runge–Kutta stage) as a convex
   * combination of first-order Lax–Friedrichs updates of point values on the
   * tensor products of N Gauss–Lobatto points in one direction and the
   * face quadrature (here k + 2 Gauss points) in the others, N the smallest
   * number with 2N - 3 >= k. The mean stays admissible if all of these
   * values are (the N Gauss–Lobatto end points are the face quadrature
   * points: the traces the numerical flux sees) and
   * \f$\Delta t \sum_d \lambda_d / h_d \le \hat w_1\f$, \f$\hat w_1 =
   * 1/(N(N-1))\f$ the first Gauss–Lobatto weight on [0, 1]. To these the set
   * adds the k + 2 Gauss points of the cell integrals, where the EOS is
   * evaluated, and the nodes of FE_DGQ, where output and the indicator read
   * the state. Values come from the nodal DoFs by one-dimensional
   * interpolation, direction by direction (sum factorization).
   */
  template <int dim, int k>
  class PositivityPoints
  {
  public:
    static constexpr unsigned int n_nodes_1d   = k + 1;
    static constexpr unsigned int n_gauss_1d   = k + 2;
    static constexpr unsigned int n_lobatto_1d = (k + 4) / 2;
    static constexpr unsigned int n_nodes =
      dealii::Utilities::pow(n_nodes_1d, dim);
    static constexpr unsigned int n_gauss =
      dealii::Utilities::pow(n_gauss_1d, dim);
    static constexpr unsigned int n_mixed =
      n_lobatto_1d * dealii::Utilities::pow(n_gauss_1d, dim - 1);
    static constexpr unsigned int n_points = n_nodes + n_gauss + dim * n_mixed;
    /// The smallest Gauss–Lobatto weight on [0, 1].
    static constexpr double smallest_lobatto_weight =
      1. / (n_lobatto_1d * (n_lobatto_1d - 1.));

    PositivityPoints()
    {
      const dealii::FE_DGQ<1>        fe(k);
      const dealii::QGauss<1>        gauss(n_gauss_1d);
      const dealii::QGaussLobatto<1> lobatto(n_lobatto_1d);
      for (unsigned int q = 0; q < n_gauss_1d; ++q)
        for (unsigned int i = 0; i < n_nodes_1d; ++i)
          to_gauss[q * n_nodes_1d + i] = fe.shape_value(i, gauss.point(q));
      for (unsigned int q = 0; q < n_lobatto_1d; ++q)
        for (unsigned int i = 0; i < n_nodes_1d; ++i)
          to_lobatto[q * n_nodes_1d + i] = fe.shape_value(i, lobatto.point(q));
    }

    /**
     * Values of @p n_components fields at all points: @p nodal holds each
     * component's n_nodes values (FE_DGQ's lexicographic order) one after
     * the other, @p values receives each component's n_points values (the
     * nodes, the Gauss points, then the mixed sets of directions 0 to dim-1).
     */
    template <typename Number>
    void
    evaluate(const unsigned int n_components,
             const Number      *nodal,
             Number            *values) const
    {
      std::array<Number, n_gauss> scratch_a, scratch_b;
      for (unsigned int c = 0; c < n_components; ++c)
        {
          const Number *in  = nodal + c * n_nodes;
          Number       *out = values + c * n_points;
          for (unsigned int i = 0; i < n_nodes; ++i)
            out[i] = in[i];
          out += n_nodes;
          for (int set = -1; set < dim; ++set)
            {
              // set -1: Gauss in every direction; set d: Lobatto in d.
              std::array<unsigned int, 3> shape = {{1, 1, 1}};
              for (unsigned int d = 0; d < dim; ++d)
                shape[d] = n_nodes_1d;
              const Number *source = in;
              for (unsigned int d = 0; d < dim; ++d)
                {
                  const bool lobatto = static_cast<int>(d) == set;
                  Number    *target =
                    d + 1 == dim ?
                         out :
                         (d % 2 == 0 ? scratch_a.data() : scratch_b.data());
                  contract(lobatto ? to_lobatto.data() : to_gauss.data(),
                           lobatto ? n_lobatto_1d : n_gauss_1d,
                           d,
                           shape,
                           source,
                           target);
                  source = target;
                }
              out += set < 0 ? n_gauss : n_mixed;
            }
        }
    }

  private:
    /// out = M in along direction @p d, M of size m x shape[d]; updates
    /// shape[d] to m.
    template <typename Number>
    static void
    contract(const double                *M,
             const unsigned int           m,
             const unsigned int           d,
             std::array<unsigned int, 3> &shape,
             const Number                *in,
             Number                      *out)
    {
      unsigned int stride = 1;
      for (unsigned int e = 0; e < d; ++e)
        stride *= shape[e];
      unsigned int outer = 1;
      for (unsigned int e = d + 1; e < 3; ++e)
        outer *= shape[e];
      const unsigned int n = shape[d];
      for (unsigned int o = 0; o < outer; ++o)
        for (unsigned int r = 0; r < m; ++r)
          for (unsigned int i = 0; i < stride; ++i)
            {
              Number sum = Number();
              for (unsigned int j = 0; j < n; ++j)
                sum += M[r * n + j] * in[(o * n + j) * stride + i];
              out[(o * m + r) * stride + i] = sum;
            }
      shape[d] = m;
    }

    std::array<double, n_gauss_1d * n_nodes_1d>   to_gauss;
    std::array<double, n_lobatto_1d * n_nodes_1d> to_lobatto;
  };
} // namespace regolith::dg
