// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Interface sharpening (Multi-material/Interface sharpening = THINC) on a
// long advection: 1D, periodic [0, 1], 64 cells, a slab 0.21 < x < 0.81 of
// the second material advected five periods with a uniform velocity and
// pressure (HLLC, SSP RK3, Courant 0.3, positivity limiter and indicator
// blending on), degrees 1 and 2, without and with sharpening:
//  - air (ideal gas 1.4, rho 1) | helium (ideal gas 5/3, rho 0.138),
//    u = 1, p = 1, t = 5;
//  - water (stiffened gas 4.4, 6e8 Pa, rho 1000) | air (1.4, rho 1),
//    u = 500 m/s, p = 1e5 Pa, t = 10 ms.
// The width of each interface is the length over which the slab's volume
// fraction lies in [0.01, 0.99] (641 probe points), in cells, the mean of
// the two interfaces. Checks: with THINC every interface is at most 3.5
// cells wide ("about 3": at degree 1 the steepest admissible profile is a
// ramp across one cell, measured 3.3; 2.5 at degree 2) and narrower than
// without; with and without, p and u stay uniform (max |p - p0|/p0 <=
// tol (1 + gamma pi/p0), tol = 1e-12 without and 1e-10 with THINC, whose
// reconstruction adds round-off every stage: 1e-11 measured; max |u -
// u0|/u0 <= 1e-10, as in multimaterial_advection_01) and the mass is kept
// (< 1e-11). Printed widths are rounded to 0.1 cell.
#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "multimaterial_common.h"

namespace
{
  struct Case
  {
    std::string name, eos_1, eos_2, rho_1, rho_2, velocity, pressure, end;
    double      stiffness;
  };

  std::string
  prm_text(const Case &c, const unsigned int degree, const bool sharpening)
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
           "  subsection Line probe\n    set Number of points = 641\n"
           "  end\nend\n"
           "subsection Multi-material\n  set Number of materials = 2\n"
           "  set Interface sharpening = " +
           std::string(sharpening ? "THINC" : "none") + "\n" +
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
    {"air | helium", ideal, helium, "1", "0.138", "1", "1", "5", 0.},
    {"water | air", water, ideal, "1000", "1", "500", "1e5", "1e-2", 26400.}};
  const double h = 1. / 64.;

  for (const Case &c : cases)
    for (unsigned int degree = 1; degree <= 2; ++degree)
      {
        double width[2];
        for (const bool sharpening : {false, true})
          {
            const int status =
              multimaterial_test::run(prm_text(c, degree, sharpening));
            const double p0 = std::stod(c.pressure), u0 = std::stod(c.velocity);
            const auto   statistics =
              multimaterial_test::read_csv("out/statistics.csv");
            const std::size_t last = statistics.rows.size() - 1;
            const double      dp =
              std::max(std::abs(statistics.get("max_pressure", last) - p0),
                       std::abs(statistics.get("min_pressure", last) - p0)) /
              p0;
            const double mass0 = statistics.get("mass", 0);
            const double mass_change =
              std::abs(statistics.get("mass", last) - mass0) / mass0;
            const auto probe = multimaterial_test::last_line_probe();
            double     du = 0., mixed = 0.;
            for (std::size_t i = 0; i < probe.rows.size(); ++i)
              {
                du =
                  std::max(du, std::abs(probe.get("velocity_x", i) - u0) / u0);
                const double a = probe.get("volume_fraction_slab", i);
                if (a >= 0.01 && a <= 0.99)
                  mixed += 1.;
              }
            // 641 points on [0, 1]: spacing 1/640; two interfaces.
            width[sharpening] = 0.5 * mixed / 640. / h;
            char text[32];
            std::snprintf(text, sizeof(text), "%.1f", width[sharpening]);
            std::cout << c.name << ", degree " << degree
                      << (sharpening ? ", THINC" : ", no sharpening")
                      << ": exit " << status
                      << ", t = " << statistics.get("time", last)
                      << ", interface width " << text << " cells"
                      << ", p uniform: "
                      << (dp <= (sharpening ? 1e-10 : 1e-12) *
                                  (1. + c.stiffness) ?
                            "yes" :
                            "no")
                      << ", u uniform: " << (du <= 1e-10 ? "yes" : "no")
                      << ", mass kept: " << (mass_change < 1e-11 ? "yes" : "no")
                      << std::endl;
            if (std::getenv("MULTIMATERIAL_VALUES"))
              std::cout << "  dp/p0 = " << dp << ", du/u0 = " << du
                        << ", mass change " << mass_change << std::endl;
          }
        std::cout << "  THINC at most 3.5 cells wide and narrower: "
                  << (width[1] <= 3.5 && width[1] < width[0] ? "yes" : "no")
                  << std::endl;
      }
}
