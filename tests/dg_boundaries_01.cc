// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Uniform states stay uniform through every boundary type (issue 11). An
// ideal gas (gamma 1.4, rho 1, p 1, c = 1.18) at rest, in subsonic flow
// (|u| = 0.5) and in supersonic flow (|u| = 3) runs with HLLC, SSP RK3,
// Courant 0.5 and no limiter at degrees 1 to 5, in 1D (50 cells, t = 1) and
// 2D (6 x 6 cells, t = 0.5), through outflow, inflow, reflective-wall,
// exact-solution and periodic boundaries (walls only where the flow is
// tangential). The state is the exact solution, so the largest error at the
// quadrature points, relative to rho, p and |u| + c, must stay at
// round-off: each line prints it over all degrees and checks <= 1e-12.
// Before the characteristic outflow boundary, outflow at rest grew from
// round-off to 1e-5 at degree 3 and stopped the run at degree 5.
// The last line: a stationary contact (1.4, 0, 1) | (1, 0, 1) on a cell face
// with outflow ends, degree 3, t = 1: pressure and velocity at round-off.
#include <deal.II/base/mpi.h>

#include <regolith/drivers/dg_driver.h>
#include <regolith/eos/library.h>

#include <algorithm>
#include <iostream>
#include <string>

namespace
{
  using namespace regolith;

  // Lines of case_text() that the pulse replaces.
  const std::string text_pressure = "    set Pressure = 1\n";
  const std::string text_exact    = "    set Is exact solution = true\n";
  const std::string text_end_time = "  set End time = 1\n";

  std::string
  replace_all(std::string text, const std::string &from, const std::string &to)
  {
    for (auto at = text.find(from); at != std::string::npos;
         at      = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
    return text;
  }

  template <int dim>
  drivers::RunResult
  run(const std::string &text)
  {
    dealii::ParameterHandler prm;
    prm.declare_entry("Dimension", "2", dealii::Patterns::Integer(1, 3));
    prm.enter_subsection("Material");
    prm.enter_subsection("Equation of state");
    eos::declare_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    drivers::DGDriver<dim>::declare_parameters(prm);
    prm.parse_input_from_string(text, "", true);
    prm.enter_subsection("Material");
    prm.enter_subsection("Equation of state");
    std::shared_ptr<const eos::EquationOfState> eos =
      eos::create(prm, "Material/Equation of state");
    prm.leave_subsection();
    prm.leave_subsection();
    const drivers::DGDriver<dim> driver(prm, eos, MPI_COMM_WORLD);
    return driver.run("", 0, false);
  }

  /// The case text: a uniform state (or @p density) with @p boundaries.
  std::string
  case_text(const int          dim,
            const unsigned int degree,
            const std::string &velocity,
            const std::string &boundaries,
            const std::string &density = "1")
  {
    const std::string box =
      dim == 1 ? "  subsection Box\n    set Subdivisions = 50\n  end\n" :
                 "  subsection Box\n    set Lower corner = 0, 0\n"
                 "    set Upper corner = 1, 1\n"
                 "    set Subdivisions = 6, 6\n  end\n";
    const std::string state = "    set Density = " + density +
                              "\n    set Velocity = " + velocity +
                              "\n    set Pressure = 1\n";
    return "set Dimension = " + std::to_string(dim) +
           "\nsubsection Geometry\n  set Global refinements = 0\n" + box +
           "end\n"
           "subsection Initial conditions\n  subsection Expressions\n" +
           state +
           "    set Is exact solution = true\n  end\nend\n"
           "subsection Boundary conditions\n  set Types = " +
           boundaries + "\n  subsection Inflow\n" + state +
           "  end\nend\n"
           "subsection Discretization\n  set Polynomial degree = " +
           std::to_string(degree) +
           "\nend\n"
           "subsection Time stepping\n  set Scheme = SSP RK3\n"
           "  set Courant number = 0.5\n  set End time = " +
           (dim == 1 ? "1" : "0.5") +
           "\nend\n"
           "subsection Output\n  set Screen output = quiet\nend\n";
  }

  /// Largest Linf error of rho, |u| and p over degrees 1-5, relative.
  template <int dim>
  void
  check(const std::string &name,
        const std::string &velocity,
        const double       speed,
        const std::string &boundaries)
  {
    double error = 0.;
    for (unsigned int degree = 1; degree <= 5; ++degree)
      {
        const auto result =
          run<dim>(case_text(dim, degree, velocity, boundaries));
        const auto &e = result.errors->values;
        error         = std::max(
          {error, e[0][2], e[1][2] / (speed + std::sqrt(1.4)), e[2][2]});
      }
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << dim << "D " << name << " (" << boundaries
                << "): relative Linf error over degrees 1-5 "
                << (error <= 1e-12 ? "<= 1e-12: yes" :
                                     "> 1e-12: no, " + std::to_string(error))
                << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  const std::string open_1d = "0: outflow, 1: outflow";
  check<1>("rest", "0", 0., open_1d);
  check<1>("subsonic flow", "0.5", 0.5, open_1d);
  check<1>("supersonic flow", "3", 3., open_1d);
  check<1>("subsonic flow", "0.5", 0.5, "0: inflow, 1: outflow");
  check<1>("supersonic flow", "3", 3., "0: inflow, 1: outflow");
  check<1>("rest", "0", 0., "0: inflow, 1: inflow");
  check<1>("rest", "0", 0., "0: reflective wall, 1: reflective wall");
  check<1>("supersonic flow", "-3", 3., "0: exact solution, 1: exact solution");
  check<1>("subsonic flow", "0.5", 0.5, "0: periodic, 1: periodic");

  const std::string open_2d = "0: outflow, 1: outflow, 2: outflow, 3: outflow";
  check<2>("rest", "0; 0", 0., open_2d);
  check<2>("subsonic flow", "0.4; 0.3", 0.5, open_2d);
  check<2>("supersonic flow", "2.4; -1.8", 3., open_2d);
  check<2>("subsonic flow",
           "0.4; 0.3",
           0.5,
           "0: inflow, 1: outflow, 2: inflow, 3: outflow");
  check<2>("supersonic flow",
           "3; 0",
           3.,
           "0: inflow, 1: outflow, 2: reflective wall, 3: reflective wall");
  check<2>("rest",
           "0; 0",
           0.,
           "0: reflective wall, 1: reflective wall, 2: reflective wall, 3: "
           "reflective wall");
  check<2>("subsonic flow",
           "-0.3; 0.4",
           0.5,
           "0: exact solution, 1: exact solution, 2: exact solution, 3: exact "
           "solution");
  check<2>("supersonic flow",
           "2.4; 1.8",
           3.,
           "0: periodic, 1: periodic, 2: outflow, 3: inflow");

  // An acoustic pulse (amplitude 1e-3 in p, isentropic) leaves through
  // outflow ends: after its waves have left (t = 1.5), what remains is the
  // reflection, second order in the amplitude for a linearized
  // characteristic boundary (measured: 5e-5 of the amplitude); it must be
  // below 1e-3 of the amplitude (a wall would keep all of it).
  {
    std::string text = case_text(1,
                                 3,
                                 "0",
                                 open_1d,
                                 "(1 + 1e-3*exp(-((x-0.5)/0.05)^2))^(1/1.4)");
    text             = replace_all(text,
                       text_pressure,
                       "    set Pressure = 1 + 1e-3*exp(-((x-0.5)/0.05)^2)\n");
    text = replace_all(text, text_exact, "    set Is exact solution = false\n");
    text = replace_all(text, text_end_time, "  set End time = 1.5\n");
    const auto   pulse = run<1>(text);
    const double reflection =
      std::max(pulse.max_pressure - 1., 1. - pulse.min_pressure) / 1e-3;
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << "1D acoustic pulse through outflow ends (degree 3): "
                   "max |p - 1| / amplitude after it left < 1e-3: "
                << (reflection < 1e-3 ? "yes" : "no") << std::endl;
  }

  // A stationary contact with open ends.
  const auto contact =
    run<1>(case_text(1, 3, "0", open_1d, "x < 0.5 ? 1.4 : 1"));
  const auto &e = contact.errors->values;
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << "1D stationary contact (outflow ends, degree 3): Linf "
                 "errors of velocity and pressure <= 1e-12: "
              << (std::max(e[1][2], e[2][2]) <= 1e-12 ? "yes" : "no")
              << std::endl;
}
