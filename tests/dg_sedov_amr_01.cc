// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Adaptive mesh refinement on a strong shock (issue 3): the 2D Sedov blast
// (gamma 1.4, rho0 1, p0 1e-6, E = 0.311357 for the plane, quadrant with
// symmetry walls, degree 1, both limiters) to t = 0.5, once on the uniform
// 48x48 mesh and once adaptively (12x12 coarse cells, levels 0 to 2, so the
// finest cells are those of the uniform mesh). The adaptive run must reach
// the shock radius of the uniform run within 1 % while never using more
// than a third of its cells. The radius is where the density along the
// diagonal, coming in from outside, first reaches half-way between the
// ambient density and the peak. The similarity radius at t = 0.5 is
// 0.5303 (R = (E t^2 / (alpha rho0))^(1/4), alpha = 0.98407).
#include <deal.II/base/mpi.h>

#include <regolith/base/application.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  const char *case_text = R"(set Dimension = 2
subsection Material
  subsection Equation of state
    set Model = ideal gas
    subsection Ideal gas
      set Gamma = 1.4
    end
  end
end
subsection Geometry
  subsection Box
    set Lower corner = 0, 0
    set Upper corner = 1.2, 1.2
    set Subdivisions = 12, 12
  end
end
subsection Initial conditions
  set Type = Sedov blast
  subsection Sedov blast
    set Center             = 0, 0
    set Energy             = 0.311357
    set Deposit half width = 0.1
    set Ambient density    = 1
    set Ambient pressure   = 1e-6
  end
end
subsection Boundary conditions
  set Types = 0: reflective wall, 1: outflow, 2: reflective wall, 3: outflow
end
subsection Discretization
  set Polynomial degree = 1
end
subsection Shock capturing
  set Indicator blending = true
  set Positivity limiter = true
end
subsection Time stepping
  set Scheme         = SSP RK3
  set Courant number = 0.5
  set End time       = 0.5
end
subsection Output
  set Screen output    = quiet
  set Write fields     = false
  subsection Line probe
    set Number of points = 601
    set Start point      = 0, 0
    set End point        = 0.8485, 0.8485
  end
end
)";

  /// Half-jump shock radius from the final line probe of @p directory.
  double
  shock_radius(const std::string &directory)
  {
    std::ifstream       in(directory + "/line_probe_0001.csv");
    std::string         line;
    std::vector<double> r, rho;
    std::getline(in, line); // header
    while (std::getline(in, line))
      {
        std::vector<double> v;
        std::stringstream   fields(line);
        for (std::string f; std::getline(fields, f, ',');)
          v.push_back(std::stod(f));
        r.push_back(std::hypot(v[0], v[1]));
        rho.push_back(v[3]);
      }
    const double peak    = *std::max_element(rho.begin(), rho.end());
    const double ambient = rho.back();
    const double half    = 0.5 * (peak + ambient);
    for (std::size_t i = rho.size() - 1; i > 0; --i)
      if (rho[i - 1] >= half)
        return r[i - 1] +
               (half - rho[i - 1]) / (rho[i] - rho[i - 1]) * (r[i] - r[i - 1]);
    return 0.;
  }

  /// Largest number of cells in statistics.csv (its column n_cells).
  unsigned long
  largest_mesh(const std::string &directory)
  {
    std::ifstream in(directory + "/statistics.csv");
    std::string   line;
    unsigned long largest = 0;
    std::getline(in, line);
    // The index of n_cells among the comma-separated names.
    unsigned int column = 0;
    for (std::size_t at = 0; at < line.find("n_cells"); ++at)
      column += line[at] == ',';
    while (std::getline(in, line))
      {
        std::size_t at = 0;
        for (unsigned int c = 0; c < column; ++c)
          at = line.find(',', at) + 1;
        largest = std::max(largest, std::stoul(line.substr(at)));
      }
    return largest;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream("sedov.prm") << case_text;
  const int uniform =
    regolith::run_application({"sedov.prm",
                               "--set",
                               "Output/Output directory=uniform",
                               "--set",
                               "Geometry/Global refinements=2"});
  const int adaptive = regolith::run_application(
    {"sedov.prm",
     "--set",
     "Output/Output directory=adaptive",
     "--set",
     "Mesh refinement/Enable=true",
     "--set",
     "Mesh refinement/Interval=4",
     "--set",
     "Mesh refinement/Criteria=density gradient, pressure gradient",
     "--set",
     "Mesh refinement/Minimum level=0",
     "--set",
     "Mesh refinement/Maximum level=2",
     "--set",
     "Mesh refinement/Initial refinement cycles=2",
     "--set",
     "Mesh refinement/Refine threshold=0.1",
     "--set",
     "Mesh refinement/Coarsen threshold=0.02"});

  const double r_uniform = shock_radius("uniform");
  const double r_adapt   = shock_radius("adaptive");
  const auto   n_uniform = largest_mesh("uniform");
  const auto   n_adapt   = largest_mesh("adaptive");
  const double ratio     = double(n_adapt) / n_uniform;
  const double gap       = std::abs(r_adapt / r_uniform - 1.);
  std::cout << std::setprecision(4) << "exit statuses " << uniform << ", "
            << adaptive << "\nuniform: " << n_uniform << " cells, radius "
            << r_uniform << "\nadaptive: at most "
            << (ratio < 1. / 3. ? "a third" : "MORE than a third")
            << " of the uniform cells, radius within 1 %: "
            << (gap < 0.01 ? "yes" : "no")
            << ", within 0.1 %: " << (gap < 0.001 ? "yes" : "no") << std::endl;
}
