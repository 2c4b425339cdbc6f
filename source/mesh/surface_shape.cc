// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Shape files through CGAL (which Debian's deal.II links): CGAL reads the
// polygon soup (OBJ, STL, OFF, PLY), repairs and orients it into a surface
// mesh, and answers inside/outside with an AABB tree
// (CGAL::Side_of_triangle_mesh).
#include <regolith/base/exceptions.h>
#include <regolith/mesh/surface_shape.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

namespace regolith::mesh
{
  namespace
  {
    using Kernel     = CGAL::Exact_predicates_inexact_constructions_kernel;
    using CgalPoint  = Kernel::Point_3;
    using Mesh       = CGAL::Surface_mesh<CgalPoint>;
    using InsideTest = CGAL::Side_of_triangle_mesh<Mesh, Kernel>;
    namespace PMP    = CGAL::Polygon_mesh_processing;
  } // namespace


  struct SurfaceShape::Implementation
  {
    Mesh                        surface;
    std::unique_ptr<InsideTest> inside;
  };



  SurfaceShape::SurfaceShape(const std::string      &file,
                             const double            scale,
                             const dealii::Point<3> &offset,
                             const std::string      &parameter)
  {
    check_input(static_cast<bool>(std::ifstream(file)),
                parameter,
                "cannot open the shape file '" + file + "'");
    std::string extension = file.substr(file.find_last_of('.') + 1);
    std::transform(extension.begin(),
                   extension.end(),
                   extension.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    check_input(extension == "obj" || extension == "stl",
                parameter,
                "'" + file + "': the shape file must end in .obj or .stl");
    std::vector<CgalPoint>                points;
    std::vector<std::vector<std::size_t>> polygons;
    check_input(CGAL::IO::read_polygon_soup(file, points, polygons) &&
                  !polygons.empty(),
                parameter,
                "'" + file + "' holds no polygons CGAL can read");
    // Merge the repeated vertices of STL's independent facets.
    PMP::repair_polygon_soup(points, polygons);
    check_input(PMP::orient_polygon_soup(points, polygons),
                parameter,
                "'" + file +
                  "' is not a closed surface: its faces cannot be "
                  "oriented consistently (a non-manifold edge)");
    auto  implementation = std::make_shared<Implementation>();
    Mesh &surface        = implementation->surface;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, surface);
    check_input(CGAL::is_closed(surface),
                parameter,
                "'" + file +
                  "' is not a closed surface: some edge belongs to one face "
                  "only");
    PMP::triangulate_faces(surface);
    for (const auto v : surface.vertices())
      {
        const CgalPoint &p = surface.point(v);
        surface.point(v)   = CgalPoint(scale * p.x() + offset[0],
                                     scale * p.y() + offset[1],
                                     scale * p.z() + offset[2]);
      }
    n_faces    = surface.number_of_faces();
    volume     = std::abs(PMP::volume(surface));
    bool first = true;
    for (const auto v : surface.vertices())
      {
        const CgalPoint &p = surface.point(v);
        for (unsigned int d = 0; d < 3; ++d)
          {
            lower[d] = first ? p[d] : std::min(lower[d], p[d]);
            upper[d] = first ? p[d] : std::max(upper[d], p[d]);
          }
        first = false;
      }
    implementation->inside = std::make_unique<InsideTest>(surface);
    shape                  = implementation;
  }



  bool
  SurfaceShape::inside(const dealii::Point<3> &x) const
  {
    for (unsigned int d = 0; d < 3; ++d)
      if (x[d] < lower[d] || x[d] > upper[d])
        return false;
    return (*shape->inside)(CgalPoint(x[0], x[1], x[2])) ==
           CGAL::ON_BOUNDED_SIDE;
  }



  double
  SurfaceShape::enclosed_volume() const
  {
    return volume;
  }
} // namespace regolith::mesh
