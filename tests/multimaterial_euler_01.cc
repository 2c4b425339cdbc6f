// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// The multi-material system reduces to the Euler system: Sod's shock tube
// (1D, x0 = 0.5, t = 0.2, outflow ends, HLLC, SSP RK3, Courant 0.5,
// indicator blending and positivity limiter) at degrees 1-3 on 128 cells,
// with the Euler system and with the multi-material system holding
//  - one material (Number of materials = 1): where a material is alone its
//    pressure comes from the mixture's conservative energy, so the two runs
//    are the same discretization up to the order of operations. At degree
//    2 they agree to the probe's 10 digits; at degrees 1 and 3 the shock
//    indicator's cut-off (alpha < alpha_min -> 0) switches in a cell on
//    the round-off difference between rho p computed the two ways, and the
//    runs part by an L1 density difference of 3e-6. Check: L1 density
//    difference <= 1e-5 (printed: whether it is also <= 1e-12);
//  - the same gas twice, the second at rest in x > 0.9 (where no wave
//    arrives by t = 0.2) and a trace (volume fraction 1e-8) elsewhere: the
//    traces' mass and the blended second material add to that: L1 density
//    difference <= 1e-5, and no mass moves from one material to the other
//    (< 1e-11).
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
           "subsection Shock capturing\n  set Indicator blending = true\n"
           "  set Positivity limiter = true\nend\n"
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
  gases(const unsigned int n, const unsigned int degree)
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
    return common(degree, 7) + "subsection Multi-material\n" +
           "  set Number of materials = " + std::to_string(n) + "\n" +
           gas(1, "left", "1", "if(x < 0.5, 1, 0.125)", "if(x < 0.5, 1, 0.1)") +
           (n == 2 ? gas(2, "right", "x - 0.9", "0.125", "0.1") : "") + "end\n";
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
      const Result reference = run(euler(degree, 7));
      const Result one       = run(gases(1, degree));
      const Result two       = run(gases(2, degree));
      const bool   ran       = reference.status == 0 && one.status == 0 &&
                       two.status == 0 && reference.probe.rows.size() == 513 &&
                       one.probe.rows.size() == 513 &&
                       two.probe.rows.size() == 513;
      double l1_one = 0., l1 = 0.;
      // Trapezoidal rule over the uniformly spaced probe points.
      for (std::size_t i = 0; ran && i < 513; ++i)
        {
          const double weight = (i == 0 || i == 512 ? 0.5 : 1.) / 512.;
          l1 += weight * std::abs(reference.probe.get("density", i) -
                                  two.probe.get("density", i));
          l1_one += weight * std::abs(reference.probe.get("density", i) -
                                      one.probe.get("density", i));
        }
      bool              mass_kept = true;
      const std::size_t last      = two.statistics.rows.size() - 1;
      for (const std::string name : {"mass_left", "mass_right"})
        mass_kept = mass_kept && std::abs(two.statistics.get(name, last) -
                                          two.statistics.get(name, 0)) <=
                                   1e-11 * two.statistics.get(name, 0);
      std::cout << "degree " << degree << ": runs "
                << (ran ? "complete" : "failed")
                << ", one material: L1 difference <= 1e-5: "
                << (ran && l1_one <= 1e-5 ? "yes" : "no")
                << " (<= 1e-12: " << (ran && l1_one <= 1e-12 ? "yes" : "no")
                << "), two copies: L1 difference <= 1e-5: "
                << (ran && l1 <= 1e-5 ? "yes" : "no")
                << ", material masses kept: " << (mass_kept ? "yes" : "no")
                << std::endl;
      if (std::getenv("MULTIMATERIAL_VALUES"))
        std::cout << "  one material: " << l1_one << ", two: " << l1
                  << std::endl;
    }
}
