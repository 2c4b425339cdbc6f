// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/point.h>

#include <regolith/mesh/box_geometry.h>

#include <array>
#include <cmath>
#include <cstddef>

namespace regolith::fv
{
  /**
   * The uniform Cartesian grid of the finite-volume solver, independent of
   * the DG mesh: the box of Geometry/Box with
   * \f$N_d = \text{subdivisions}_d \cdot 2^{\text{refinements}}\f$ cells in
   * direction d and n_ghost layers of ghost cells on each side of every
   * direction of the problem (none in the unused directions of 1D/2D).
   *
   * Cells are addressed by a signed index triple i with 0 <= i_d < N_d in
   * the interior and -n_ghost <= i_d < 0, N_d <= i_d < N_d + n_ghost in
   * the ghost layers; index() maps it to the position in the storage.
   */
  template <int dim>
  struct CartesianGrid
  {
    /// MUSCL–Hancock needs the slopes of the first ghost cell: two layers.
    static constexpr int n_ghost = 2;

    using Index = std::array<int, 3>;

    CartesianGrid(const mesh::BoxGeometry<dim> &box,
                  const unsigned int            extra_refinements)
      : lower(box.lower)
      , upper(box.upper)
    {
      const unsigned int refinements =
        box.global_refinements + extra_refinements;
      n_cells.fill(1);
      n_padded.fill(1);
      h.fill(1.);
      for (unsigned int d = 0; d < dim; ++d)
        {
          n_cells[d]  = box.subdivisions[d] << refinements;
          n_padded[d] = n_cells[d] + 2 * n_ghost;
          h[d]        = (upper[d] - lower[d]) / n_cells[d];
        }
      stride = {
        {1, std::size_t(n_padded[0]), std::size_t(n_padded[0]) * n_padded[1]}};
    }

    /// Number of interior cells.
    std::size_t
    n_active_cells() const
    {
      return std::size_t(n_cells[0]) * n_cells[1] * n_cells[2];
    }

    /// Number of stored cells, ghosts included.
    std::size_t
    n_stored_cells() const
    {
      return std::size_t(n_padded[0]) * n_padded[1] * n_padded[2];
    }

    /// Ghost layers in direction d (0 in the unused directions).
    int
    ghosts(const unsigned int d) const
    {
      return d < dim ? n_ghost : 0;
    }

    std::size_t
    index(const Index &i) const
    {
      std::size_t result = 0;
      for (unsigned int d = 0; d < 3; ++d)
        result += std::size_t(i[d] + ghosts(d)) * stride[d];
      return result;
    }

    /// Offset in the storage between neighbours in direction d.
    std::size_t
    step(const unsigned int d) const
    {
      return stride[d];
    }

    dealii::Point<dim>
    center(const Index &i) const
    {
      dealii::Point<dim> x;
      for (unsigned int d = 0; d < dim; ++d)
        x[d] = lower[d] + (i[d] + 0.5) * h[d];
      return x;
    }

    /// The interior cell containing x (clamped to the grid).
    Index
    locate(const dealii::Point<dim> &x) const
    {
      Index i{{0, 0, 0}};
      for (unsigned int d = 0; d < dim; ++d)
        {
          const int k = int(std::floor((x[d] - lower[d]) / h[d]));
          i[d]        = std::min(std::max(k, 0), int(n_cells[d]) - 1);
        }
      return i;
    }

    double
    cell_volume() const
    {
      double v = 1.;
      for (unsigned int d = 0; d < dim; ++d)
        v *= h[d];
      return v;
    }

    /**
     * Calls f(i) for every cell whose index in direction d lies in
     * [first[d], last[d]) (the "range" of a loop).
     */
    template <typename F>
    static void
    for_each(const Index &first, const Index &last, const F &f)
    {
      Index i;
      for (i[2] = first[2]; i[2] < last[2]; ++i[2])
        for (i[1] = first[1]; i[1] < last[1]; ++i[1])
          for (i[0] = first[0]; i[0] < last[0]; ++i[0])
            f(i);
    }

    /// The interior range, widened by @p layers in the given directions.
    std::pair<Index, Index>
    range(const std::array<int, 3> &layers) const
    {
      Index first, last;
      for (unsigned int d = 0; d < 3; ++d)
        {
          first[d] = -layers[d];
          last[d]  = int(n_cells[d]) + layers[d];
        }
      return {first, last};
    }

    dealii::Point<dim>          lower, upper;
    std::array<unsigned int, 3> n_cells, n_padded;
    std::array<double, 3>       h;
    std::array<std::size_t, 3>  stride;
  };
} // namespace regolith::fv
