// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Material regions from shape models (mesh::SurfaceShape, the "Shape file"
// of a material): the unit sphere and the Bennu-sized top shape of meshes/
// (scripts/make_shape_models.py).
//  - the volume enclosed by each surface (divergence theorem) against the
//    volume of the points the winding-number test puts inside, on a grid
//    of 64^3 points over the bounding box: within 0.5 %;
//  - the sphere's enclosed volume against 4 pi / 3: within 0.5 %;
//  - a 2D two-material run whose second material is the sphere scaled by
//    0.25 and centred at (0.5, 0.5) (the plane z = 0 cuts a disc of area
//    pi / 16) on 32 x 32 cells with 8 x 8 samples each: its volume in
//    statistics.csv within 0.5 % of pi / 16 (on 1 and 2 ranks);
//  - an ASCII STL of a cube (independent facets), scaled and moved:
//    volume 8, inside and outside points;
//  - an open surface (one triangle) and a missing file are input errors
//    naming the parameter.
#include <deal.II/base/mpi.h>

#include <regolith/base/exceptions.h>
#include <regolith/mesh/surface_shape.h>

#include <array>
#include <cmath>
#include <fstream>

#include "multimaterial_common.h"

namespace
{
  double
  sampled_volume(const regolith::mesh::SurfaceShape &shape)
  {
    const unsigned int n     = 64;
    const auto        &lower = shape.lower_corner();
    const auto        &upper = shape.upper_corner();
    double             cell  = 1.;
    for (unsigned int d = 0; d < 3; ++d)
      cell *= (upper[d] - lower[d]) / n;
    unsigned int count = 0;
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        for (unsigned int k = 0; k < n; ++k)
          {
            const unsigned int index[3] = {i, j, k};
            dealii::Point<3>   x;
            for (unsigned int d = 0; d < 3; ++d)
              x[d] = lower[d] + (index[d] + 0.5) * (upper[d] - lower[d]) / n;
            count += shape.inside(x);
          }
    return count * cell;
  }

  std::string
  error_of(const std::string &file)
  {
    try
      {
        regolith::mesh::SurfaceShape shape(file,
                                           1.,
                                           dealii::Point<3>(),
                                           "Material 2/Shape file");
      }
    catch (const regolith::InputError &error)
      {
        return error.what();
      }
    return "no error";
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool                               root =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const std::string meshes = std::string(REGOLITH_SOURCE_DIR) + "/meshes/";
  if (root)
    for (const std::string name : {"sphere", "bennu_like"})
      {
        const regolith::mesh::SurfaceShape shape(meshes + name + ".obj",
                                                 1.,
                                                 dealii::Point<3>(),
                                                 "Shape file");
        const double                       enclosed = shape.enclosed_volume();
        const double                       sampled  = sampled_volume(shape);
        std::cout << name << ": " << shape.n_triangles()
                  << " triangles, enclosed volume " << enclosed
                  << ", sampled within 0.5 %: "
                  << (std::abs(sampled / enclosed - 1.) < 5e-3 ? "yes" : "no");
        if (name == "sphere")
          std::cout << ", enclosed within 0.5 % of 4 pi/3: "
                    << (std::abs(enclosed / (4. * M_PI / 3.) - 1.) < 5e-3 ?
                          "yes" :
                          "no");
        std::cout << std::endl;
        if (std::getenv("MULTIMATERIAL_VALUES"))
          std::cout << "  sampled " << sampled << std::endl;
      }

  const std::string text =
    "set Dimension = 2\n"
    "subsection Geometry\n  set Global refinements = 5\nend\n"
    "subsection Boundary conditions\n  set Types = 0: periodic, 1: "
    "periodic, 2: periodic, 3: periodic\nend\n"
    "subsection Discretization\n  set Polynomial degree = 1\nend\n"
    "subsection Shock capturing\n  set Positivity limiter = true\nend\n"
    "subsection Time stepping\n  set End time = 1e-3\nend\n"
    "subsection Output\n  set Output directory = out\n"
    "  set Screen output = quiet\n  set Write fields = false\nend\n"
    "subsection Multi-material\n  set Number of materials = 2\n"
    "  subsection Material 1\n    set Name = gas\n"
    "    subsection Initial state\n      set Density = 1\n"
    "      set Pressure = 1\n    end\n  end\n"
    "  subsection Material 2\n    set Name = body\n    set Region = 1\n"
    "    set Shape file = " +
    meshes +
    "sphere.obj\n"
    "    set Shape scale = 0.25\n    set Shape offset = 0.5, 0.5, 0\n"
    "    subsection Initial state\n      set Density = 2\n"
    "      set Pressure = 1\n    end\n  end\nend\n";
  const int status = multimaterial_test::run(text);
  if (!root)
    return 0;
  const auto   stats  = multimaterial_test::read_csv("out/statistics.csv");
  const double volume = stats.get("volume_body", 0);
  std::cout << "2D run: exit status " << status
            << ", disc area within 0.5 % of pi/16: "
            << (std::abs(volume / (M_PI / 16.) - 1.) < 5e-3 ? "yes" : "no")
            << std::endl;
  if (std::getenv("MULTIMATERIAL_VALUES"))
    std::cout << "  area " << volume << std::endl;

  // An ASCII STL (independent facets, repeated vertices): the unit cube.
  {
    std::ofstream stl("cube.stl");
    stl << "solid cube\n";
    const int faces[6][4][3] = {{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}},
                                {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
                                {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},
                                {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},
                                {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}},
                                {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}};
    for (const auto &f : faces)
      for (const auto &tri :
           {std::array<int, 3>{{0, 1, 2}}, std::array<int, 3>{{0, 2, 3}}})
        {
          stl << "facet normal 0 0 0\nouter loop\n";
          for (const int c : tri)
            stl << "vertex " << f[c][0] << " " << f[c][1] << " " << f[c][2]
                << "\n";
          stl << "endloop\nendfacet\n";
        }
    stl << "endsolid cube\n";
  }
  {
    const regolith::mesh::SurfaceShape cube("cube.stl",
                                            2.,
                                            dealii::Point<3>(-1, -1, -1),
                                            "Shape file");
    std::cout << "cube.stl scaled by 2: " << cube.n_triangles()
              << " triangles, volume 8 to 1e-12: "
              << (std::abs(cube.enclosed_volume() - 8.) < 1e-12 ? "yes" : "no")
              << ", centre inside: "
              << (cube.inside(dealii::Point<3>(0.1, 0.2, 0.3)) ? "yes" : "no")
              << ", (1.1, 0, 0) outside: "
              << (cube.inside(dealii::Point<3>(1.1, 0, 0)) ? "no" : "yes")
              << std::endl;
  }

  std::ofstream("open.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  for (const std::string file : {"open.obj", "missing.obj"})
    {
      const std::string message = error_of(file);
      std::cout << file << ": names the parameter: "
                << (message.find("Material 2/Shape file") != std::string::npos ?
                      "yes" :
                      "no")
                << ", says why: "
                << (message.find(file == "open.obj" ?
                                   "not a closed surface" :
                                   "cannot open") != std::string::npos ?
                      "yes" :
                      "no")
                << std::endl;
    }
}
