// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// The multi-material system with one gas is a discretization of the Euler
// equations: Sod's shock tube (1D, x0 = 0.5, t = 0.2, outflow ends, HLLC,
// SSP RK3, Courant 0.5, indicator blending) at degrees 1-3, once with the
// Euler system and once with the multi-material system holding the whole
// tube in one ideal gas and a second copy of it, at rest, in x > 0.9
// (where no wave arrives by t = 0.2). The two differ only in where the
// pressure comes from (the mixture energy vs the material energies, equal
// at the Gauss points after each stage's energy reset, not between them),
// an O(h^(k+1)) difference in smooth flow that is largest at the shock.
// Checks, on 128 and 256 cells: the L1 difference of the density profiles
// (513 probe points) is below 1e-3 on 128 cells (1/875 of the density jump
// over the unit tube) and shrinks by at least 1.5 under refinement; no
// mass moves from one material to the other.
#include "multimaterial_common.h"

namespace
{
  std::string
  common(const unsigned int degree, const unsigned int refinements)
  {
    return "set Dimension = 1\n"
           "subsection Geometry\n  set Global refinements = " +
           std::to_string(refinements) +
           "\nend\n"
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
           "  subsection Line probe\n    set Number of points = 513\n"
           "  end\nend\n";
  }

  std::string
  euler(const unsigned int degree, const unsigned int refinements)
  {
    return common(degree, refinements) +
           "subsection Initial conditions\n  set Type = Riemann problem\n"
           "  subsection Riemann problem\n    set Left state = 1, 0, 1\n"
           "    set Right state = 0.125, 0, 0.1\n"
           "    set Interface position = 0.5\n  end\nend\n";
  }

  std::string
  two_gases(const unsigned int degree, const unsigned int refinements)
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
    return common(degree, refinements) +
           "subsection Multi-material\n  set Number of materials = 2\n" +
           gas(1, "left", "1", "if(x < 0.5, 1, 0.125)", "if(x < 0.5, 1, 0.1)") +
           gas(2, "right", "x - 0.9", "0.125", "0.1") + "end\n";
  }

  struct Result
  {
    int                       status;
    multimaterial_test::Table probe, statistics;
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
      double      difference[2];
      bool        ran = true, mass_kept = true;
      std::size_t points = 0;
      for (unsigned int level = 0; level < 2; ++level)
        {
          const Result a = run(euler(degree, 7 + level));
          const Result b = run(two_gases(degree, 7 + level));
          ran            = ran && a.status == 0 && b.status == 0;
          points         = std::min(a.probe.rows.size(), b.probe.rows.size());
          // Trapezoidal rule over the uniformly spaced probe points.
          double l1 = 0.;
          for (std::size_t i = 0; i < points; ++i)
            l1 +=
              (i == 0 || i + 1 == points ? 0.5 : 1.) *
              std::abs(a.probe.get("density", i) - b.probe.get("density", i));
          difference[level]      = l1 / (points - 1.);
          const std::size_t last = b.statistics.rows.size() - 1;
          for (const std::string name : {"mass_left", "mass_right"})
            mass_kept = mass_kept && std::abs(b.statistics.get(name, last) -
                                              b.statistics.get(name, 0)) <=
                                       1e-11 * b.statistics.get(name, 0);
        }
      std::cout << "degree " << degree << ": runs "
                << (ran && points == 513 ? "complete" : "failed")
                << ", L1 difference on 128 cells < 1e-3: "
                << (difference[0] < 1e-3 ? "yes" : "no")
                << ", shrinks by >= 1.5 on 256 cells: "
                << (difference[1] * 1.5 <= difference[0] ? "yes" : "no")
                << ", material masses kept: " << (mass_kept ? "yes" : "no")
                << std::endl;
      if (std::getenv("MULTIMATERIAL_VALUES"))
        std::cout << "  L1 differences " << difference[0] << " "
                  << difference[1] << std::endl;
    }
}
