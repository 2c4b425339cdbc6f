// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Bad Mesh refinement input: each case must return exit status 1, name the
// entry and what is accepted, and leave no output directory behind.
#include <deal.II/base/mpi.h>

#include <regolith/base/application.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
  const std::string valid = R"(set Dimension = 2
subsection Geometry
  set Global refinements = 3
end
subsection Discretization
  set Polynomial degree = 1
end
subsection Time stepping
  set End time = 0.01
end
subsection Mesh refinement
  set Enable        = true
  set Minimum level = 2
  set Maximum level = 5
end
subsection Output
  set Output directory = bad_amr_results
  set Screen output    = quiet
end
)";

  void
  run_case(const std::string &title, const std::string &text)
  {
    std::filesystem::remove_all("bad_amr_results");
    {
      std::ofstream file("case.prm");
      file << text;
    }
    std::cout << "== " << title << std::endl;
    const int status = regolith::run_application({"case.prm"});
    std::cerr.flush();
    std::cout << "exit status " << status << ", output directory created: "
              << (std::filesystem::exists("bad_amr_results") ? "yes" : "no")
              << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::cout << std::unitbuf;

  run_case("maximum level below the global refinements",
           valid + "subsection Mesh refinement\n  set Maximum level = 2\n"
                   "end\n");
  run_case("minimum level above the global refinements",
           valid + "subsection Mesh refinement\n  set Minimum level = 4\n"
                   "end\n");
  run_case("coarsen threshold above the refine threshold",
           valid + "subsection Mesh refinement\n  set Coarsen threshold = "
                   "0.6\nend\n");
  run_case("fractions adding up to more than 1",
           valid + "subsection Mesh refinement\n  set Strategy = fixed "
                   "fraction\n  set Refine fraction = 0.6\n  set Coarsen "
                   "fraction = 0.6\nend\n");
  run_case("unknown criterion",
           valid + "subsection Mesh refinement\n  set Criteria = vorticity\n"
                   "end\n");
  run_case("shock indicator without blending",
           valid + "subsection Mesh refinement\n  set Criteria = shock "
                   "indicator\nend\nsubsection Discretization\n  set "
                   "Polynomial degree = 2\nend\n");
  run_case("shock indicator at degree 0",
           valid + "subsection Mesh refinement\n  set Criteria = shock "
                   "indicator\nend\nsubsection Shock capturing\n  set "
                   "Indicator blending = true\nend\nsubsection "
                   "Discretization\n  set Polynomial degree = 0\nend\n");
  run_case("local refinements in 1D",
           "set Dimension = 1\nsubsection Geometry\n  set Local refinements "
           "= 1\nend\nsubsection Output\n  set Output directory = "
           "bad_amr_results\nend\n");
  return 0;
}
