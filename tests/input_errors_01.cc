// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Bad input: each case runs the regolith command line on a broken parameter
// file and must (1) return exit status 1, (2) print a message naming the
// file and the entry, and what is accepted, and (3) leave no output
// directory behind.
#include <deal.II/base/mpi.h>

#include <regolith/base/application.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace
{
  const std::string valid = R"(set Dimension = 1
subsection Geometry
  set Global refinements = 5
end
subsection Discretization
  set Polynomial degree = 0
end
subsection Initial conditions
  set Type = Riemann problem
end
subsection Time stepping
  set End time = 0.01
end
subsection Output
  set Output directory = bad_input_results
  set Screen output    = quiet
end
)";

  void
  run_case(const std::string              &title,
           const std::string              &text,
           const std::vector<std::string> &arguments = {"case.prm"})
  {
    std::filesystem::remove_all("bad_input_results");
    {
      std::ofstream file("case.prm");
      file << text;
    }
    std::cout << "== " << title << std::endl;
    std::cout.flush();
    const int status = regolith::run_application(arguments);
    std::cerr.flush();
    std::cout << "exit status " << status << ", output directory created: "
              << (std::filesystem::exists("bad_input_results") ? "yes" : "no")
              << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // stderr unbuffered and merged in order with stdout by the test driver.
  std::cout << std::unitbuf;

  run_case("unknown entry", valid + "set Polynomial degre = 2\n");
  run_case("unknown subsection entry",
           valid + "subsection Discretization\n  set Flux = HLLC\nend\n");
  run_case("value out of range",
           valid + "subsection Discretization\n  set Polynomial degree = "
                   "9\nend\n");
  run_case("value not in selection",
           valid + "subsection Discretization\n  set Numerical flux = Roe\n"
                   "end\n");
  run_case("malformed expression",
           valid + "subsection Initial conditions\n  set Type = expressions\n"
                   "  subsection Expressions\n    set Density = 1 + (x\n"
                   "  end\nend\n");
  run_case("negative density in a Riemann state",
           valid + "subsection Initial conditions\n  subsection Riemann "
                   "problem\n    set Left state = -1, 0, 1\n  end\nend\n");
  run_case("gamma out of range",
           valid + "subsection Material\n  subsection Equation of state\n"
                   "    subsection Ideal gas\n      set Gamma = 0.5\n    end\n"
                   "  end\nend\n");
  run_case("one-sided periodic boundary",
           valid + "subsection Boundary conditions\n  set Types = 0: "
                   "periodic, 1: outflow\nend\n");
  run_case("boundary id that does not exist",
           valid + "subsection Boundary conditions\n  set Types = 3: "
                   "outflow\nend\n");
  run_case("wrong number of corner coordinates",
           valid + "subsection Geometry\n  subsection Box\n    set Upper "
                   "corner = 1, 2\n  end\nend\n");
  run_case("unknown entry in --set",
           valid,
           {"case.prm", "--set", "Time stepping/CFL=0.3"});
  run_case("out-of-range value in --set",
           valid,
           {"case.prm", "--set", "Dimension=4"});
  run_case("parameter file that does not exist", valid, {"no_such_file.prm"});
  run_case("bad --refinement-study",
           valid,
           {"case.prm", "--refinement-study", "x"});
  run_case("refinement study without exact solution",
           valid + "subsection Initial conditions\n  set Type = expressions\n"
                   "end\n",
           {"case.prm", "--refinement-study", "2"});
  // r-z (Geometry/Coordinate system = axisymmetric).
  run_case("axisymmetric in 1D",
           valid + "subsection Geometry\n  set Coordinate system = "
                   "axisymmetric\nend\n");
  const std::string valid_2d =
    valid + "set Dimension = 2\nsubsection Initial conditions\n  set Type = "
            "expressions\nend\nsubsection Geometry\n  set Global "
            "refinements = 1\n  set Coordinate system = axisymmetric\nend\n";
  run_case("axisymmetric with a negative radius",
           valid_2d + "subsection Geometry\n  subsection Box\n    set Lower "
                      "corner = -1, 0\n  end\nend\n");
  run_case("axisymmetric axis that is not a symmetry wall",
           valid_2d + "subsection Boundary conditions\n  set Types = 0: "
                      "outflow\nend\n");
  run_case("axisymmetric with the finite-volume driver",
           valid_2d + "set Driver = finite volume\n");
  std::filesystem::remove("case.prm");
}
