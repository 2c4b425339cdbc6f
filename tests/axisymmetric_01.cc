// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// 2D r-z (Geometry/Coordinate system = axisymmetric, issue 14), Euler:
// - a gas at rest at uniform pressure in [0, 1]^2 (axis, walls), degree 2,
//   50 steps: the hoop force p/r balances the r-weighted pressure gradient
//   exactly, so density and pressure stay uniform and the gas at rest to
//   round-off (1e-11, the 12 digits of statistics.csv);
// - a uniform flow along the axis (u_z = 0.5, periodic in z): the same;
// - the spherical Sedov blast (gamma 1.4, rho0 1, p0 1e-6, E = 0.851072 for
//   the whole sphere, so the shock radius is 1 at t = 1: R = (E t^2 /
//   (alpha rho0))^(1/5), alpha = 0.85107; Kamm & Timmes 2007) in the
//   quadrant r, z in [0, 1.2] with symmetry at z = 0, 48 x 48 cells,
//   degree 1, both limiters: along the diagonal, the captured front spans
//   from the density peak (3.06 against the exact 6, printed) out to the
//   half-jump crossing, two cells further; the exact radius lies between
//   them and the front's centre (their mid-point) is within 1 % of 1
//   (measured: peak 0.988, half jump 1.025 at 48^2; 0.990 and 1.006 at
//   96^2);
// - the spherical Noh implosion (gamma 5/3, u0 = 1, t = 1.8) on [0, 1]^2,
//   48 x 48, degree 1, the exact solution as inflow on the outer sides:
//   the plateau density (mean over 0.2 < |x| < 0.5, away from the wall
//   heating at the centre) within 10 % of 64 and the half-jump shock radius
//   within 3 % of t/3 = 0.6 (the Cartesian cylindrical Noh at the same
//   resolution: plateau 4.7 % low, shock 2.7 % ahead at t = 1.2).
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
  const char *common = R"(set Dimension = 2
subsection Material
  subsection Equation of state
    set Model = ideal gas
    subsection Ideal gas
      set Gamma = GAMMA
    end
  end
end
subsection Geometry
  set Coordinate system = axisymmetric
  subsection Box
    set Lower corner = 0, 0
    set Upper corner = SIZE, SIZE
    set Subdivisions = CELLS, CELLS
  end
end
subsection Shock capturing
  set Indicator blending = true
  set Positivity limiter = true
end
subsection Time stepping
  set Scheme         = SSP RK3
  set Courant number = 0.4
  set End time       = END
end
subsection Output
  set Screen output    = quiet
  set Write fields     = false
  subsection Line probe
    set Number of points = 601
    set Start point      = 0, 0
    set End point        = PROBE, PROBE
  end
end
)";

  std::string
  replace(std::string text, const std::string &key, const std::string &value)
  {
    for (std::size_t at; (at = text.find(key)) != std::string::npos;)
      text.replace(at, key.size(), value);
    return text;
  }

  /// Columns of the last row of statistics.csv by name.
  double
  last_statistic(const std::string &directory, const std::string &name)
  {
    std::ifstream in(directory + "/statistics.csv");
    std::string   header, line, last;
    std::getline(in, header);
    while (std::getline(in, line))
      last = line;
    std::vector<std::string> names, values;
    std::stringstream        h(header), v(last);
    for (std::string f; std::getline(h, f, ',');)
      names.push_back(f);
    for (std::string f; std::getline(v, f, ',');)
      values.push_back(f);
    for (unsigned int i = 0; i < names.size(); ++i)
      if (names[i] == name)
        return std::stod(values[i]);
    return std::nan("");
  }

  /// Distance from the origin and density along the final line probe.
  void
  read_probe(const std::string   &file,
             std::vector<double> &r,
             std::vector<double> &rho)
  {
    std::ifstream in(file);
    std::string   line;
    std::getline(in, line);
    while (std::getline(in, line))
      {
        std::vector<double> v;
        std::stringstream   fields(line);
        for (std::string f; std::getline(fields, f, ',');)
          v.push_back(std::stod(f));
        r.push_back(std::hypot(v[0], v[1]));
        rho.push_back(v[3]);
      }
  }

  /// Outermost crossing of half-way between the ambient (last) density and
  /// @p peak, coming in from outside.
  double
  half_jump_radius(const std::vector<double> &r,
                   const std::vector<double> &rho,
                   const double               peak)
  {
    const double half = 0.5 * (peak + rho.back());
    for (std::size_t i = rho.size() - 1; i > 0; --i)
      if (rho[i - 1] >= half)
        return r[i - 1] +
               (half - rho[i - 1]) / (rho[i] - rho[i - 1]) * (r[i] - r[i - 1]);
    return 0.;
  }

  const char *
  yes(const bool b)
  {
    return b ? "yes" : "no";
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::cout << std::setprecision(4);

  // Rest and axial flow: uniform states with an exact-solution check of
  // the extrema in statistics.csv (12 digits).
  const std::string uniform = replace(
    replace(replace(replace(replace(common, "GAMMA", "1.4"), "SIZE", "1"),
                    "CELLS",
                    "4"),
            "END",
            "1"),
    "PROBE",
    "0.7");
  const std::string uniform_tail = R"(
subsection Discretization
  set Polynomial degree = 2
end
subsection Initial conditions
  set Type = expressions
  subsection Expressions
    set Density  = 1
    set Velocity = 0; UZ
    set Pressure = 1
  end
end
subsection Time stepping
  set Maximum number of steps = 50
end
)";
  std::ofstream("rest.prm") << uniform << replace(uniform_tail, "UZ", "0") + R"(
subsection Boundary conditions
  set Types = 0: reflective wall, 1: reflective wall, 2: reflective wall, 3: reflective wall
end
)";
  std::ofstream("axial.prm")
    << uniform << replace(uniform_tail, "UZ", "0.5") + R"(
subsection Boundary conditions
  set Types = 0: reflective wall, 1: reflective wall, 2: periodic, 3: periodic
end
)";
  for (const std::string name : {"rest", "axial"})
    {
      const int status = regolith::run_application(
        {name + ".prm", "--set", "Output/Output directory=" + name});
      const double uz = name == "rest" ? 0. : 0.5;
      // Mass 2 pi int r = pi for rho = 1 on [0,1]^2.
      const double mass = last_statistic(name, "mass");
      const double deviation =
        std::max({std::abs(last_statistic(name, "min_density") - 1.),
                  std::abs(last_statistic(name, "max_density") - 1.),
                  std::abs(last_statistic(name, "min_pressure") - 1.),
                  std::abs(last_statistic(name, "max_pressure") - 1.),
                  std::abs(last_statistic(name, "momentum_x") / mass),
                  std::abs(last_statistic(name, "momentum_y") / mass - uz)});
      std::cout << name << ": exit status " << status
                << ", mass / pi = " << mass / M_PI
                << ", uniform state kept to 1e-11: " << yes(deviation < 1e-11)
                << std::endl;
    }

  // Sedov: spherical, shock radius 1 at t = 1.
  {
    std::ofstream("sedov.prm")
      << replace(replace(replace(replace(replace(common, "GAMMA", "1.4"),
                                         "SIZE",
                                         "1.2"),
                                 "CELLS",
                                 "48"),
                         "END",
                         "1"),
                 "PROBE",
                 "0.8485")
      << R"(
subsection Discretization
  set Polynomial degree = 1
end
subsection Initial conditions
  set Type = Sedov blast
  subsection Sedov blast
    set Center             = 0, 0
    set Energy             = 0.851072
    set Deposit half width = 0.05
    set Ambient density    = 1
    set Ambient pressure   = 1e-6
  end
end
subsection Boundary conditions
  set Types = 0: reflective wall, 1: outflow, 2: reflective wall, 3: outflow
end
)";
    const int status = regolith::run_application(
      {"sedov.prm", "--set", "Output/Output directory=sedov"});
    std::vector<double> r, rho;
    read_probe("sedov/line_probe_0001.csv", r, rho);
    const auto   at_peak = std::max_element(rho.begin(), rho.end());
    const double peak    = *at_peak;
    const double peak_r  = r[at_peak - rho.begin()];
    const double radius  = half_jump_radius(r, rho, peak);
    const double centre  = 0.5 * (peak_r + radius);
    std::cout << "sedov: exit status " << status << ", peak density " << peak
              << " at r = " << peak_r << ", half jump at r = " << radius
              << ", 1 between them: " << yes(peak_r < 1. && 1. < radius)
              << ", their mid-point " << centre
              << " within 1 % of 1: " << yes(std::abs(centre - 1.) < 0.01)
              << std::endl;
  }

  // Noh: spherical, rho 64 behind a shock at t/3.
  {
    std::ofstream("noh.prm")
      << replace(replace(replace(replace(replace(common,
                                                 "GAMMA",
                                                 "1.6666666666666667"),
                                         "SIZE",
                                         "1"),
                                 "CELLS",
                                 "48"),
                         "END",
                         "1.8"),
                 "PROBE",
                 "0.75")
      << R"(
subsection Discretization
  set Polynomial degree = 1
end
subsection Initial conditions
  set Type = Noh
  subsection Noh
    set Center = 0, 0
  end
end
subsection Boundary conditions
  set Types = 0: reflective wall, 1: exact solution, 2: reflective wall, 3: exact solution
end
)";
    const int status = regolith::run_application(
      {"noh.prm", "--set", "Output/Output directory=noh"});
    std::vector<double> r, rho;
    read_probe("noh/line_probe_0001.csv", r, rho);
    double       sum = 0.;
    unsigned int n   = 0;
    for (unsigned int i = 0; i < r.size(); ++i)
      if (r[i] > 0.2 && r[i] < 0.5)
        {
          sum += rho[i];
          ++n;
        }
    const double plateau = sum / n;
    const double radius  = half_jump_radius(r, rho, plateau);
    std::cout << "noh: exit status " << status << ", plateau density "
              << plateau << ", within 10 % of 64: "
              << yes(std::abs(plateau / 64. - 1.) < 0.1) << ", shock radius "
              << radius << ", within 3 % of 0.6: "
              << yes(std::abs(radius / 0.6 - 1.) < 0.03) << std::endl;
  }
}
