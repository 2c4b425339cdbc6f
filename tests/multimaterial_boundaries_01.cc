// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Two materials keep a uniform pressure and velocity through every boundary
// type a multi-material run has (outflow with the pointwise initial state
// as far field, reflective wall, periodic), at degrees 1 to 3, in 1D (32
// cells) and 2D (8 x 8 cells): air (ideal gas 1.4, rho 1) and helium (5/3,
// 0.138) at p = 1, at rest, in subsonic flow (|u| = 0.5) and in supersonic
// flow (|u| = 3, where the helium slab or disc leaves through an outflow
// boundary and air enters), HLLC, SSP RK3, Courant 0.3, positivity limiter
// and indicator blending. Abgrall's criterion across an interface and the
// boundaries' ghost states for a uniform p and u: max |p - 1| over the
// quadrature points and max |u - u0| / (|u0| + c_air) over the line probe
// must stay at round-off (<= 1e-12); the mass must be kept to 1e-11 where
// no boundary is open (walls, periodic). Each line prints both over all
// degrees.
#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "multimaterial_common.h"

namespace
{
  struct Case
  {
    int         dim;
    std::string name, velocity, boundaries, end;
    double      u_x, u_y;
    bool        closed;
  };

  std::string
  prm_text(const Case &c, const unsigned int degree)
  {
    const std::string geometry =
      c.dim == 1 ? "subsection Geometry\n  set Global refinements = 5\nend\n" :
                   "subsection Geometry\n  set Global refinements = 0\n"
                   "  subsection Box\n    set Lower corner = 0, 0\n"
                   "    set Upper corner = 1, 1\n"
                   "    set Subdivisions = 8, 8\n  end\nend\n";
    const std::string probe = c.dim == 1 ? "" :
                                           "    set Start point = 0.01, 0.43\n"
                                           "    set End point = 0.99, 0.57\n";
    const std::string helium_region =
      c.dim == 1 ? "0.2 - abs(x - 0.5)" :
                   "0.25 - sqrt((x - 0.5)^2 + (y - 0.5)^2)";
    const std::string helium =
      "      set Model = ideal gas\n      subsection Ideal gas\n"
      "        set Gamma = 1.6666666666666667\n      end\n";
    return "set Dimension = " + std::to_string(c.dim) + "\n" + geometry +
           "subsection Boundary conditions\n  set Types = " + c.boundaries +
           "\nend\n"
           "subsection Discretization\n  set Polynomial degree = " +
           std::to_string(degree) +
           "\n  set Numerical flux = HLLC\nend\n"
           "subsection Shock capturing\n  set Positivity limiter = true\n"
           "  set Indicator blending = true\nend\n"
           "subsection Time stepping\n  set Scheme = SSP RK3\n"
           "  set Courant number = 0.3\n  set End time = " +
           c.end +
           "\nend\n"
           "subsection Output\n  set Output directory = out\n"
           "  set Screen output = quiet\n  set Write fields = false\n"
           "  set Report = statistics\n"
           "  subsection Line probe\n    set Number of points = 101\n" +
           probe +
           "  end\nend\n"
           "subsection Multi-material\n  set Number of materials = 2\n" +
           multimaterial_test::material_section(1,
                                                "air",
                                                "1",
                                                "      set Model = ideal gas\n",
                                                "1",
                                                c.velocity,
                                                "1") +
           multimaterial_test::material_section(2,
                                                "helium",
                                                helium_region,
                                                helium,
                                                "0.138",
                                                c.velocity,
                                                "1") +
           "end\n";
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string open_2d = "0: outflow, 1: outflow, 2: outflow, 3: outflow";
  const std::vector<Case> cases = {
    {1, "rest", "0", "0: outflow, 1: outflow", "0.5", 0., 0., false},
    {1,
     "subsonic flow",
     "0.5",
     "0: outflow, 1: outflow",
     "0.5",
     0.5,
     0.,
     false},
    {1, "supersonic flow", "3", "0: outflow, 1: outflow", "0.3", 3., 0., false},
    {1,
     "rest",
     "0",
     "0: reflective wall, 1: reflective wall",
     "0.5",
     0.,
     0.,
     true},
    {1, "subsonic flow", "0.5", "0: periodic, 1: periodic", "1", 0.5, 0., true},
    {2, "rest", "0; 0", open_2d, "0.3", 0., 0., false},
    {2, "subsonic flow", "0.4; 0.3", open_2d, "0.4", 0.4, 0.3, false},
    {2, "supersonic flow", "2.4; -1.8", open_2d, "0.15", 2.4, -1.8, false},
    {2,
     "rest",
     "0; 0",
     "0: reflective wall, 1: reflective wall, 2: reflective wall, 3: "
     "reflective wall",
     "0.3",
     0.,
     0.,
     true},
    {2,
     "tangential flow",
     "0.5; 0",
     "0: periodic, 1: periodic, 2: reflective wall, 3: reflective wall",
     "0.4",
     0.5,
     0.,
     true},
    {2,
     "supersonic flow",
     "2.4; 1.8",
     "0: periodic, 1: periodic, 2: outflow, 3: outflow",
     "0.15",
     2.4,
     1.8,
     false}};

  bool all = true;
  for (const Case &c : cases)
    {
      double dp = 0., du = 0., dm = 0.;
      int    status = 0;
      for (unsigned int degree = 1; degree <= 3; ++degree)
        {
          status =
            std::max(status, multimaterial_test::run(prm_text(c, degree)));
          const auto statistics =
            multimaterial_test::read_csv("out/statistics.csv");
          const std::size_t last = statistics.rows.size() - 1;
          dp                     = std::max({dp,
                                             std::abs(statistics.get("max_pressure", last) - 1.),
                                             std::abs(statistics.get("min_pressure", last) - 1.)});
          const double mass0     = statistics.get("mass", 0);
          dm                     = std::max(dm,
                        std::abs(statistics.get("mass", last) - mass0) / mass0);
          const auto   probe     = multimaterial_test::last_line_probe();
          const double scale     = std::hypot(c.u_x, c.u_y) + std::sqrt(1.4);
          for (std::size_t i = 0; i < probe.rows.size(); ++i)
            du =
              std::max({du,
                        std::abs(probe.get("velocity_x", i) - c.u_x) / scale,
                        std::abs(probe.get("velocity_y", i) - c.u_y) / scale});
        }
      const bool good =
        status == 0 && dp <= 1e-12 && du <= 1e-12 && (!c.closed || dm < 1e-11);
      all = all && good;
      if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        {
          std::cout << c.dim << "D " << c.name << " (" << c.boundaries
                    << "), degrees 1-3: exit " << status
                    << ", max |p - 1| <= 1e-12: "
                    << (dp <= 1e-12 ? "yes" : "no")
                    << ", max |u - u0| / (|u0| + c) <= 1e-12: "
                    << (du <= 1e-12 ? "yes" : "no");
          if (c.closed)
            std::cout << ", |mass change| < 1e-11: "
                      << (dm < 1e-11 ? "yes" : "no");
          std::cout << std::endl;
          if (std::getenv("MULTIMATERIAL_VALUES"))
            std::cout << "  dp = " << dp << ", du = " << du << ", mass change "
                      << dm << std::endl;
        }
    }
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << (all ? "OK" : "FAILED") << std::endl;
}
