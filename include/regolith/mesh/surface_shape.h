// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/point.h>

#include <array>
#include <string>
#include <vector>

namespace regolith::mesh
{
  /**
   * A closed triangulated surface read from a shape-model file (Wavefront
   * OBJ: `v` and `f` lines, polygons split into fans; STL: ASCII or
   * binary), for material regions such as an asteroid's body. A point is
   * inside where the generalized winding number of the surface (the sum of
   * the triangles' solid angles over 4 pi; Van Oosterom & Strackee 1983,
   * IEEE Trans. Biomed. Eng. 30:125) exceeds 1/2, which does not depend
   * on the orientation of the triangles. Points outside the bounding box
   * are outside without the sum.
   */
  class SurfaceShape
  {
  public:
    /**
     * Reads @p file and maps every vertex v to scale * v + offset. Errors
     * (unreadable file, no triangles, a surface that is not closed: an
     * edge not shared by exactly two triangles) throw InputError naming
     * @p parameter.
     */
    SurfaceShape(const std::string      &file,
                 double                  scale,
                 const dealii::Point<3> &offset,
                 const std::string      &parameter);

    bool
    inside(const dealii::Point<3> &x) const;

    /// sum over triangles of x . n / 3 (divergence theorem), > 0.
    double
    enclosed_volume() const;

    unsigned int
    n_triangles() const
    {
      return triangles.size();
    }

    const dealii::Point<3> &
    lower_corner() const
    {
      return lower;
    }
    const dealii::Point<3> &
    upper_corner() const
    {
      return upper;
    }

  private:
    std::vector<std::array<dealii::Point<3>, 3>> triangles;
    dealii::Point<3>                             lower, upper;
  };
} // namespace regolith::mesh
