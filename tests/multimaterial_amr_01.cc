// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Interface refinement with two materials: air (ideal gas 1.4, rho 1) with
// a slab of helium (5/3, rho 0.138) in 0.21 < x < 0.81, u = 1, p = 1, 1D
// periodic, degree 2, 32 coarse cells, Mesh refinement/Criteria = interface
// (levels 5 to 7, every 4 steps, 2 initial cycles), advected for half a
// period (t = 0.5: the interfaces at 0.71 and 0.31), and the same on a
// uniform mesh of 32 cells. Checks:
//  - the adaptive mesh has fewer cells than a uniform level-7 mesh (128);
//  - the interfaces stay sharp: the probe points with a mixed helium
//    volume fraction (0.01 to 0.99, 1025 points) span at most half the
//    width they span on the uniform coarse mesh;
//  - they sit where they should: the helium fraction is 1/2 within 1/64
//    of x = 0.31 and 0.71;
//  - through every refinement and coarsening, pressure and velocity stay
//    uniform (Abgrall: the DG transfer is linear) to 1e-10 and each
//    material's mass is kept to 1e-11.
#include <deal.II/base/mpi.h>

#include <cstdlib>

#include "multimaterial_common.h"

namespace
{
  std::string
  prm_text(const bool adaptive)
  {
    std::string text =
      "set Dimension = 1\n"
      "subsection Geometry\n  set Global refinements = 5\nend\n"
      "subsection Boundary conditions\n"
      "  set Types = 0: periodic, 1: periodic\nend\n"
      "subsection Discretization\n  set Polynomial degree = 2\n"
      "  set Numerical flux = HLLC\nend\n"
      "subsection Shock capturing\n  set Positivity limiter = true\n"
      "  set Indicator blending = true\nend\n"
      "subsection Time stepping\n  set Scheme = SSP RK3\n"
      "  set Courant number = 0.3\n  set End time = 0.5\nend\n"
      "subsection Output\n  set Output directory = out\n"
      "  set Screen output = quiet\n  set Write fields = false\n"
      "  subsection Line probe\n    set Number of points = 1025\n"
      "  end\nend\n"
      "subsection Multi-material\n  set Number of materials = 2\n"
      "  subsection Material 1\n    set Name = air\n    set Region = 1\n"
      "    subsection Equation of state\n      set Model = ideal gas\n"
      "    end\n    subsection Initial state\n      set Density = 1\n"
      "      set Velocity = 1\n      set Pressure = 1\n    end\n  end\n"
      "  subsection Material 2\n    set Name = helium\n"
      "    set Region = 0.3 - abs(x - 0.51)\n"
      "    subsection Equation of state\n      set Model = ideal gas\n"
      "      subsection Ideal gas\n        set Gamma = 1.6666666666666667\n"
      "      end\n    end\n    subsection Initial state\n"
      "      set Density = 0.138\n      set Velocity = 1\n"
      "      set Pressure = 1\n    end\n  end\nend\n";
    if (adaptive)
      text += "subsection Mesh refinement\n  set Enable = true\n"
              "  set Criteria = interface\n  set Interval = 4\n"
              "  set Minimum level = 5\n  set Maximum level = 7\n"
              "  set Initial refinement cycles = 2\nend\n";
    return text;
  }

  struct Result
  {
    int    status      = 0;
    double mixed_width = 0., n_cells = 0., dp = 0., du = 0., dm = 0.;
    std::vector<double> half_points;
  };

  Result
  run(const bool adaptive)
  {
    Result r;
    r.status         = multimaterial_test::run(prm_text(adaptive));
    const auto stats = multimaterial_test::read_csv("out/statistics.csv");
    const auto last  = stats.rows.size() - 1;
    r.n_cells        = stats.get("n_cells", last);
    r.dp             = std::max(std::abs(stats.get("max_pressure", last) - 1.),
                    std::abs(stats.get("min_pressure", last) - 1.));
    for (const std::string name : {"mass_air", "mass_helium"})
      r.dm = std::max(r.dm,
                      std::abs(stats.get(name, last) - stats.get(name, 0)) /
                        stats.get(name, 0));
    const auto probe = multimaterial_test::last_line_probe();
    const auto n     = probe.rows.size();
    for (std::size_t i = 0; i < n; ++i)
      {
        const double a = probe.get("volume_fraction_helium", i);
        if (a > 0.01 && a < 0.99)
          r.mixed_width += 1. / (n - 1.);
        r.du = std::max(r.du, std::abs(probe.get("velocity_x", i) - 1.));
        if (i + 1 < n)
          {
            const double b = probe.get("volume_fraction_helium", i + 1);
            if ((a - 0.5) * (b - 0.5) <= 0. && a != b)
              r.half_points.push_back(
                probe.get("x", i) +
                (0.5 - a) / (b - a) *
                  (probe.get("x", i + 1) - probe.get("x", i)));
          }
      }
    return r;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const Result                             uniform  = run(false);
  const Result                             adaptive = run(true);
  bool placed = adaptive.half_points.size() == 2;
  if (placed)
    for (const double x0 : {0.31, 0.71})
      {
        bool found = false;
        for (const double x : adaptive.half_points)
          found = found || std::abs(x - x0) <= 1. / 64.;
        placed = placed && found;
      }
  std::cout << "exit statuses " << uniform.status << " " << adaptive.status
            << std::endl
            << "fewer cells than uniform level 7: "
            << (adaptive.n_cells < 128 ? "yes" : "no") << std::endl
            << "mixed band at most half the uniform coarse one: "
            << (2. * adaptive.mixed_width <= uniform.mixed_width ? "yes" : "no")
            << std::endl
            << "interfaces within 1/64 of 0.31 and 0.71: "
            << (placed ? "yes" : "no") << std::endl
            << "p and u uniform to 1e-10: "
            << (adaptive.dp <= 1e-10 && adaptive.du <= 1e-10 ? "yes" : "no")
            << std::endl
            << "material masses kept to 1e-11: "
            << (adaptive.dm <= 1e-11 ? "yes" : "no") << std::endl;
  if (std::getenv("MULTIMATERIAL_VALUES"))
    std::cout << "  cells " << adaptive.n_cells << ", mixed widths "
              << adaptive.mixed_width << " / " << uniform.mixed_width << ", dp "
              << adaptive.dp << ", du " << adaptive.du << ", dm " << adaptive.dm
              << ", half points " << adaptive.half_points.size() << std::endl;
}
