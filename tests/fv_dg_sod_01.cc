// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// DG and FV agree on Sod: the same parameter file run with Driver = dg
// (degree 1, HLLC, SSP RK3, 256 cells) and Driver = finite volume
// (MUSCL-Hancock, van Leer, exact Riemann solver, 256 cells) writes line
// probes of 501 points at t = 0.2. Checks, with L1 norms along the probe
// (mean |.| times the length 1): the DG-FV density difference is below the
// FV error against the exact solution, i.e. the two codes agree within the
// FV error. Then bad input for the FV driver: the exact Riemann solver with
// a Tillotson EOS, and an unknown limiter, must fail with exit status 1 and
// a message naming the entry.
#include <deal.II/base/mpi.h>

#include <regolith/base/application.h>
#include <regolith/physics/exact_riemann_solver.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  const std::string sod = R"(set Dimension = 1
subsection Material
  subsection Equation of state
    set Model = ideal gas
  end
end
subsection Geometry
  set Global refinements = 8
end
subsection Initial conditions
  set Type = Riemann problem
end
subsection Boundary conditions
  set Types = 0: outflow, 1: outflow
end
subsection Discretization
  set Polynomial degree = 1
end
subsection Finite volume
  set Reconstruction limiter = van Leer
  set Riemann solver         = exact
end
subsection Time stepping
  set Scheme   = SSP RK3
  set End time = 0.2
end
subsection Output
  set Screen output = quiet
  set Write fields  = false
  subsection Line probe
    set Number of points = 501
  end
end
)";

  /// Density column of a line_probe CSV.
  std::vector<double>
  read_density(const std::string &file_name)
  {
    std::ifstream       in(file_name);
    std::string         line;
    std::vector<double> rho;
    std::getline(in, line);
    while (std::getline(in, line))
      {
        std::stringstream row(line);
        std::string       value;
        for (unsigned int k = 0; k < 4; ++k)
          std::getline(row, value, ',');
        rho.push_back(std::stod(value));
      }
    return rho;
  }

  /// Runs the command line; stderr is kept in @p messages.
  int
  run(const std::vector<std::string> &arguments, std::string &messages)
  {
    std::ostringstream errors;
    auto *const        old    = std::cerr.rdbuf(errors.rdbuf());
    const int          status = regolith::run_application(arguments);
    std::cerr.rdbuf(old);
    messages = errors.str();
    return status;
  }

  void
  bad_input(const std::string &title,
            const std::string &setting,
            const std::string &entry)
  {
    std::string messages;
    const int   status = run({"sod.prm",
                              "--set",
                              "Driver=finite volume",
                              "--set",
                              setting,
                              "--set",
                              "Output/Output directory=bad"},
                           messages);
    std::cout << "== " << title << "\nexit status " << status
              << ", message names " << entry << ": "
              << (messages.find(entry) != std::string::npos ? "yes" : "no")
              << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  {
    std::ofstream file("sod.prm");
    file << sod;
  }
  std::string messages;
  const int   dg = run({"sod.prm",
                        "--set",
                        "Driver=dg",
                        "--set",
                        "Time stepping/Courant number=0.5",
                        "--set",
                        "Output/Output directory=dg"},
                     messages);
  const int   fv = run({"sod.prm",
                        "--set",
                        "Driver=finite volume",
                        "--set",
                        "Time stepping/Courant number=0.8",
                        "--set",
                        "Output/Output directory=fv"},
                     messages);
  std::cout << "exit status DG " << dg << ", FV " << fv << std::endl;

  const auto rho_dg = read_density("dg/line_probe_0001.csv");
  const auto rho_fv = read_density("fv/line_probe_0001.csv");
  const regolith::physics::ExactRiemannSolver exact({1., 0., 1.},
                                                    {0.125, 0., 0.1},
                                                    {1.4, 0.},
                                                    {1.4, 0.});
  double             difference = 0., fv_error = 0., dg_error = 0.;
  const unsigned int n = rho_fv.size();
  for (unsigned int i = 0; i < n; ++i)
    {
      const double x      = i / (n - 1.);
      const double rho_ex = exact.sample((x - 0.5) / 0.2).density;
      difference += std::abs(rho_dg[i] - rho_fv[i]) / n;
      fv_error += std::abs(rho_fv[i] - rho_ex) / n;
      dg_error += std::abs(rho_dg[i] - rho_ex) / n;
    }
  std::printf("probe points %u\n", n);
  std::printf("density L1 error along the probe: FV %.4e, DG %.4e\n",
              fv_error,
              dg_error);
  std::printf("density L1 DG-FV difference %.4e below the FV error: %s\n",
              difference,
              difference <= fv_error ? "yes" : "no");

  bad_input("exact Riemann solver with a Tillotson EOS",
            "Material/Equation of state/Model=Tillotson",
            "Finite volume/Riemann solver");
  bad_input("unknown limiter",
            "Finite volume/Reconstruction limiter=superbee",
            "Finite volume/Reconstruction limiter");
}
