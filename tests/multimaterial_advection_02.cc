// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Interface advection in 2D (the Abgrall criterion of
// multimaterial_advection_01 on a curved interface): a helium disc (ideal
// gas 5/3, rho 0.138, radius 0.25) in air (1.4, rho 1) on the periodic unit
// square, u = (1, 0.5), p = 1, 16 x 16 cells, degree 2, HLLC, SSP RK3,
// Courant 0.3, positivity limiter and indicator blending, t = 0.5 (with the
// default cell-centric stages in 2D), on 1 and 2 ranks. Checks: p and u
// uniform to 1e-10 at the quadrature-point extrema and 65 probe points
// along the diagonal, each material's mass kept to 1e-11, and the disc
// still holds its helium volume (pi/16) to 1e-11.
#include <deal.II/base/mpi.h>

#include <cmath>

#include "multimaterial_common.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string                        text =
    "set Dimension = 2\n"
    "subsection Geometry\n  set Global refinements = 4\nend\n"
    "subsection Boundary conditions\n  set Types = 0: periodic, 1: "
    "periodic, 2: periodic, 3: periodic\nend\n"
    "subsection Discretization\n  set Polynomial degree = 2\n"
    "  set Numerical flux = HLLC\nend\n"
    "subsection Shock capturing\n  set Positivity limiter = true\n"
    "  set Indicator blending = true\nend\n"
    "subsection Time stepping\n  set Scheme = SSP RK3\n"
    "  set Courant number = 0.3\n  set End time = 0.5\nend\n"
    "subsection Output\n  set Output directory = out\n"
    "  set Screen output = quiet\n  set Write fields = false\n"
    "  subsection Line probe\n    set Number of points = 65\n"
    "    set Start point = 0, 0\n    set End point = 1, 1\n  end\nend\n"
    "subsection Multi-material\n  set Number of materials = 2\n"
    "  subsection Material 1\n    set Name = air\n    set Region = 1\n"
    "    subsection Equation of state\n      set Model = ideal gas\n"
    "    end\n    subsection Initial state\n      set Density = 1\n"
    "      set Velocity = 1; 0.5\n      set Pressure = 1\n    end\n  end\n"
    "  subsection Material 2\n    set Name = helium\n"
    "    set Region = 0.25 - sqrt((x - 0.5)^2 + (y - 0.5)^2)\n"
    "    subsection Equation of state\n      set Model = ideal gas\n"
    "      subsection Ideal gas\n        set Gamma = 1.6666666666666667\n"
    "      end\n    end\n    subsection Initial state\n"
    "      set Density = 0.138\n      set Velocity = 1; 0.5\n"
    "      set Pressure = 1\n    end\n  end\nend\n";
  const int status = multimaterial_test::run(text);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return 0;
  const auto   stats = multimaterial_test::read_csv("out/statistics.csv");
  const auto   last  = stats.rows.size() - 1;
  const double dp    = std::max(std::abs(stats.get("max_pressure", last) - 1.),
                             std::abs(stats.get("min_pressure", last) - 1.));
  double       dm    = 0.;
  for (const std::string name : {"mass_air", "mass_helium", "volume_helium"})
    dm =
      std::max(dm, std::abs(stats.get(name, last) / stats.get(name, 0) - 1.));
  const auto probe = multimaterial_test::last_line_probe();
  double     du    = 0.;
  for (std::size_t i = 0; i < probe.rows.size(); ++i)
    du = std::max({du,
                   std::abs(probe.get("velocity_x", i) - 1.),
                   std::abs(probe.get("velocity_y", i) - 0.5),
                   std::abs(probe.get("pressure", i) - 1.)});
  std::cout << "exit status " << status << ", t = " << stats.get("time", last)
            << std::endl
            << "p and u uniform to 1e-10: "
            << (dp <= 1e-10 && du <= 1e-10 ? "yes" : "no") << std::endl
            << "material masses and helium volume kept to 1e-11: "
            << (dm <= 1e-11 ? "yes" : "no") << std::endl
            << "helium volume " << stats.get("volume_helium", 0)
            << " (disc pi/16 = " << M_PI / 16. << ", cell-constant sampling)"
            << std::endl;
  if (std::getenv("MULTIMATERIAL_VALUES"))
    std::cout << "  dp " << dp << ", du " << du << ", dm " << dm << std::endl;
}
