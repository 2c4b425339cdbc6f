// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/point.h>

#include <memory>
#include <string>

namespace regolith::mesh
{
  /**
   * A closed surface read from a shape-model file (Wavefront OBJ or STL,
   * ASCII or binary) through CGAL, for material regions such as an
   * asteroid's body: CGAL reads the polygon soup, merges repeated
   * vertices, orients the faces consistently and builds a surface mesh;
   * inside() asks CGAL::Side_of_triangle_mesh (an AABB tree, O(log n) per
   * point). Points outside the bounding box are outside at once.
   */
  class SurfaceShape
  {
  public:
    /**
     * Reads @p file and maps every vertex v to scale * v + offset. Errors
     * (unreadable file, no polygons, a surface that is not closed or
     * cannot be oriented) throw InputError naming @p parameter.
     */
    SurfaceShape(const std::string      &file,
                 double                  scale,
                 const dealii::Point<3> &offset,
                 const std::string      &parameter);

    bool
    inside(const dealii::Point<3> &x) const;

    /// The volume the surface encloses (divergence theorem), > 0.
    double
    enclosed_volume() const;

    /// Triangles after CGAL's triangulation of the faces.
    unsigned int
    n_triangles() const
    {
      return n_faces;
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
    struct Implementation;
    std::shared_ptr<const Implementation> shape;
    unsigned int                          n_faces = 0;
    double                                volume  = 0.;
    dealii::Point<3>                      lower, upper;
  };
} // namespace regolith::mesh
