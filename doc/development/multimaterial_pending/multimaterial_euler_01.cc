// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// The multi-material system with two copies of one gas is the Euler system:
// for ideal gases of the same gamma, sum a_k p_k = (gamma - 1) rho e and
// sum Y_k c_k^2 = gamma p / rho however the energy is shared, so the mixture
// (rho, rho u, rho E) sees the same fluxes and must evolve as one gas to
// round-off. Sod's shock tube (1D, 128 cells, x0 = 0.5, t = 0.2, outflow
// ends, HLLC, SSP RK3, Courant 0.5, indicator blending) at degrees 1-3, once
// with the Euler system and once with "left" (x < 0.5) and "right" gases.
// Checks: density, velocity and pressure at 257 probe points and the final
// quadrature-point extrema agree to 1e-10 (relative to the largest value).
#include "multimaterial_common.h"

namespace
{
  std::string
  common(const unsigned int degree)
  {
    return "set Dimension = 1\n"
           "subsection Geometry\n  set Global refinements = 7\nend\n"
           "subsection Boundary conditions\n"
           "  set Types = 0: outflow, 1: outflow\nend\n"
           "subsection Discretization\n  set Polynomial degree = " +
           std::to_string(degree) +
           "\n  set Numerical flux = HLLC\nend\n"
           "subsection Shock capturing\n  set Indicator blending = true\nend\n"
           "subsection Time stepping\n  set Scheme = SSP RK3\n"
           "  set Courant number = 0.5\n  set End time = 0.2\nend\n"
           "subsection Output\n  set Output directory = out\n"
           "  set Screen output = quiet\n  set Write fields = false\n"
           "  subsection Line probe\n    set Number of points = 257\n"
           "  end\nend\n";
  }

  std::string
  euler(const unsigned int degree)
  {
    return common(degree) +
           "subsection Initial conditions\n  set Type = Riemann problem\n"
           "  subsection Riemann problem\n    set Left state = 1, 0, 1\n"
           "    set Right state = 0.125, 0, 0.1\n"
           "    set Interface position = 0.5\n  end\nend\n";
  }

  std::string
  two_gases(const unsigned int degree)
  {
    auto gas = [](const unsigned int index,
                  const std::string &name,
                  const std::string &region,
                  const std::string &density,
                  const std::string &pressure) {
      return "  subsection Material " + std::to_string(index) +
             "\n    set Name = " + name + "\n    set Region = " + region +
             "\n    subsection Equation of state\n      set Model = ideal "
             "gas\n    end\n    subsection Initial state\n      set Density "
             "= " +
             density + "\n      set Pressure = " + pressure +
             "\n    end\n  end\n";
    };
    return common(degree) +
           "subsection Multi-material\n  set Number of materials = 2\n" +
           gas(1, "left", "1", "1", "1") +
           gas(2, "right", "x - 0.5", "0.125", "0.1") + "end\n";
  }

  struct Result
  {
    int                        status;
    multimaterial_test::Table  probe, statistics;
  };

  Result
  run(const std::string &text)
  {
    Result r;
    r.status     = multimaterial_test::run(text);
    r.probe      = multimaterial_test::last_line_probe();
    r.statistics = multimaterial_test::read_csv("out/statistics.csv");
    return r;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (unsigned int degree = 1; degree <= 3; ++degree)
    {
      const Result a = run(euler(degree));
      const Result b = run(two_gases(degree));
      double       difference = 0.;
      for (const std::string name : {"density", "velocity_x", "pressure"})
        {
          double scale = 0., diff = 0.;
          for (std::size_t i = 0; i < a.probe.rows.size(); ++i)
            {
              scale = std::max(scale, std::abs(a.probe.get(name, i)));
              diff  = std::max(diff,
                              std::abs(a.probe.get(name, i) -
                                       b.probe.get(name, i)));
            }
          difference = std::max(difference, diff / scale);
        }
      const std::size_t la = a.statistics.rows.size() - 1,
                        lb = b.statistics.rows.size() - 1;
      for (const std::string name :
           {"min_density", "max_density", "min_pressure", "max_pressure"})
        difference = std::max(difference,
                              std::abs(a.statistics.get(name, la) -
                                       b.statistics.get(name, lb)) /
                                std::abs(a.statistics.get(name, la)));
      std::cout << "degree " << degree << ": exit statuses " << a.status
                << " " << b.status << ", " << a.probe.rows.size()
                << " probe points, two gases = one gas to 1e-10: "
                << (a.probe.rows.size() == 257 && difference <= 1e-10 ? "yes" :
                                                                        "no")
                << std::endl;
      if (std::getenv("MULTIMATERIAL_VALUES"))
        std::cout << "  largest relative difference " << difference
                  << std::endl;
    }
}
