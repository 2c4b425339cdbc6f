// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Interface advection with two materials (Abgrall 1996; Saurel & Abgrall
// 1999): a uniform velocity and pressure across density and EOS jumps must
// stay uniform. 1D, periodic [0, 1], 64 cells, a slab 0.21 < x < 0.81 of the
// second material (both interfaces inside cells: mixed cells from the
// start), HLLC, SSP RK3, Courant 0.3, positivity limiter and indicator
// blending on, one period, degrees 1-3:
//  - air (ideal gas 1.4, rho 1) | helium (ideal gas 5/3, rho 0.138),
//    u = 1, p = 1, t = 1;
//  - water (stiffened gas 4.4, 6e8 Pa, rho 1000) | air (1.4, rho 1),
//    u = 500 m/s, p = 1e5 Pa, t = 2 ms.
// Checks: max |p - p0|/p0 over all quadrature points (the run's final
// extrema) <= 1e-12 (1 + gamma pi / p0): the stiffened-gas pressure
// (gamma - 1) rho e - gamma pi loses the digits of gamma pi / p0 = 26400
// to cancellation; max |u - u0|/|u0| over 201 probe points <= 1e-10; mass
// changes by < 1e-11 (the statistics file's 12 digits).
#include <deal.II/base/mpi.h>

#include <cstdlib>

#include "multimaterial_common.h"

namespace
{
  struct Case
  {
    std::string name, eos_1, eos_2, rho_1, rho_2, velocity, pressure, end;
    /// gamma pi / p0 of the stiffest material.
    double stiffness;
  };

  std::string
  prm_text(const Case &c, const unsigned int degree)
  {
    return "set Dimension = 1\n"
           "subsection Geometry\n  set Global refinements = 6\nend\n"
           "subsection Boundary conditions\n"
           "  set Types = 0: periodic, 1: periodic\nend\n"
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
           "  set Report = statistics, conservation\n"
           "  subsection Line probe\n    set Number of points = 201\n"
           "  end\nend\n"
           "subsection Multi-material\n  set Number of materials = 2\n" +
           multimaterial_test::material_section(1,
                                                "outer",
                                                "1",
                                                c.eos_1,
                                                c.rho_1,
                                                c.velocity,
                                                c.pressure) +
           multimaterial_test::material_section(2,
                                                "slab",
                                                "0.3 - abs(x - 0.51)",
                                                c.eos_2,
                                                c.rho_2,
                                                c.velocity,
                                                c.pressure) +
           "end\n";
  }

} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string ideal = "      set Model = ideal gas\n";
  const std::string helium =
    "      set Model = ideal gas\n      subsection Ideal gas\n"
    "        set Gamma = 1.6666666666666667\n      end\n";
  const std::string water =
    "      set Model = stiffened gas\n      subsection Stiffened gas\n"
    "        set Gamma = 4.4\n        set Reference pressure = 6e8\n"
    "      end\n";
  const std::vector<Case> cases = {
    {"air | helium", ideal, helium, "1", "0.138", "1", "1", "1", 0.},
    {"water | air", water, ideal, "1000", "1", "500", "1e5", "2e-3", 26400.}};

  for (const Case &c : cases)
    for (unsigned int degree = 1; degree <= 3; ++degree)
      {
        const int    status = multimaterial_test::run(prm_text(c, degree));
        const double p0 = std::stod(c.pressure), u0 = std::stod(c.velocity);
        // Final extrema over the quadrature points: the last statistics row.
        const auto statistics =
          multimaterial_test::read_csv("out/statistics.csv");
        const std::size_t last = statistics.rows.size() - 1;
        const double      dp =
          std::max(std::abs(statistics.get("max_pressure", last) - p0),
                   std::abs(statistics.get("min_pressure", last) - p0)) /
          p0;
        const double mass0 = statistics.get("mass", 0);
        const double mass_change =
          std::abs(statistics.get("mass", last) - mass0) / mass0;
        // Velocity at the points of the last line probe.
        const auto probe = multimaterial_test::last_line_probe();
        double     du    = 0.;
        for (std::size_t i = 0; i < probe.rows.size(); ++i)
          du = std::max(du, std::abs(probe.get("velocity_x", i) - u0) / u0);

        std::cout << c.name << ", degree " << degree << ": exit " << status
                  << ", t = " << statistics.get("time", last)
                  << ", max |p - p0|/p0 <= 1e-12 (1 + gamma pi/p0): "
                  << (dp <= 1e-12 * (1. + c.stiffness) ? "yes" : "no")
                  << ", max |u - u0|/u0 <= 1e-10: "
                  << (du <= 1e-10 ? "yes" : "no") << ", |mass change| < 1e-11: "
                  << (mass_change < 1e-11 ? "yes" : "no") << std::endl;
        if (std::getenv("MULTIMATERIAL_VALUES"))
          std::cout << "  dp/p0 = " << dp << ", du/u0 = " << du
                    << ", mass change " << mass_change << std::endl;
      }
}
