// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Free surfaces of solids against a tenuous phase of the same material
// (issue 18), degrees 1-3, HLLC, SSP RK3, Courant 0.3, indicator blending,
// positivity limiter and local density bounds, in a 1 m wide column
// (4 x 64 cells, walls all round, so mass is conserved exactly).
//  A) CI/CM Tillotson half-space y < 0 (2500 kg/m^3) under 1 kg/m^3 of the
//     same material, density 1 + 2499 (1 - tanh(y/0.05))/2, at rest, 1e5 Pa,
//     granular: no tension (Minimum pressure = 0, no tensile cold pressure),
//     to 2 ms. The state at rest is the exact solution: the largest pressure
//     error at the quadrature points must stay below 1e4 Pa, a tenth of the
//     pressure itself (measured: 0.8-1.2e3 Pa; without the fixes it reached
//     1e9 Pa), and the speed below 10 m/s (a pressure error dp moves the
//     solid by dp/(rho c) = 0.0013 m/s per 1e4 Pa and the tenuous phase,
//     with its sound-speed floor of 1556 m/s, by 6.4 m/s per 1e4 Pa;
//     measured 1.2-2.1 m/s); mass to round-off.
//  B) The same with Tillotson's default tension cutoff (the issue's
//     parameters): there the initial data puts up to 2.5e9 J/m^3 of heat
//     into the layer 0.8 < rho/rho0 < 1 to hold 1e5 Pa against the cold
//     tension, which no 0.125 m cell represents at uniform pressure; the
//     check is that it runs to 2 ms admissibly and conserves mass.
//  C) A Mie-Gruneisen steel block (7870 kg/m^3, y < 0) under 1 kg/m^3 of
//     steel at rest, 1e5 Pa, without tension (as A; with its tension the
//     smoothed surface needs the heat that balances up to 29 GPa of it), to
//     2 ms: runs admissibly, mass to round-off, pressure error below 1e6 Pa
//     (6e-6 of the bulk modulus rho0 c0^2 = 1.6e11 Pa; measured 7e3 to
//     1.1e5 Pa) and speed below 1 m/s (measured 4e-4 to 0.16 m/s).
// FREE_SURFACE_VALUES=1 in the environment also prints the measured values.
//  D) A compressed granular CI/CM slab (|y| < 0.5 m, 2600 kg/m^3, 1 GPa,
//     near its reference isentrope) releasing into 1 kg/m^3 at 1e5 Pa, to
//     0.5 ms: no inadmissible state, mass to round-off.
#include <deal.II/base/mpi.h>

#include <regolith/drivers/dg_driver.h>
#include <regolith/eos/library.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
  using namespace regolith;

  struct Result
  {
    bool               ran = false;
    drivers::RunResult result;
    std::string        error;
  };

  template <int dim>
  Result
  run(const std::string &text)
  {
    Result r;
    try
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
        r.result = driver.run("", 0, false);
        r.ran    = true;
      }
    catch (const std::exception &e)
      {
        r.error = e.what();
      }
    return r;
  }

  /// The column case; @p at_rest: the initial state is the exact solution.
  std::string
  column(const std::string &eos,
         const std::string &density,
         const std::string &pressure,
         const unsigned int degree,
         const double       end_time,
         const bool         at_rest = true)
  {
    return "set Dimension = 2\n"
           "subsection Material\n  subsection Equation of state\n" +
           eos +
           "  end\nend\n"
           "subsection Geometry\n  set Global refinements = 0\n"
           "  subsection Box\n    set Lower corner = -0.5, -6\n"
           "    set Upper corner = 0.5, 2\n    set Subdivisions = 4, 64\n"
           "  end\nend\n"
           "subsection Initial conditions\n  subsection Expressions\n"
           "    set Density = " +
           density +
           "\n    set Velocity = 0; 0\n    set Pressure = " + pressure +
           "\n    set Is exact solution = " + (at_rest ? "true" : "false") +
           "\n  end\nend\n"
           "subsection Discretization\n  set Polynomial degree = " +
           std::to_string(degree) +
           "\n  set Numerical flux = HLLC\nend\n"
           "subsection Shock capturing\n  set Indicator blending = true\n"
           "  set Positivity limiter = true\n"
           "  set Local density bounds = true\nend\n"
           "subsection Time stepping\n  set Scheme = SSP RK3\n"
           "  set Courant number = 0.3\n  set End time = " +
           std::to_string(end_time) +
           "\nend\nsubsection Output\n  set Screen output = quiet\nend\n";
  }

  const std::string tillotson_granular =
    "    set Model = Tillotson\n    subsection Tillotson\n"
    "      set Parameter set = CI/CM chondrite\n"
    "      set Minimum pressure = 0\n"
    "      set Tension cutoff start = 1\n"
    "      set Tension cutoff zero = 1\n    end\n";
  const std::string tillotson_default =
    "    set Model = Tillotson\n    subsection Tillotson\n"
    "      set Parameter set = CI/CM chondrite\n"
    "      set Minimum pressure = 0\n    end\n";
  const std::string steel =
    "    set Model = Mie-Gruneisen\n    subsection Mie-Gruneisen\n"
    "      set Minimum pressure = 0\n"
    "      set Tension cutoff start = 1\n"
    "      set Tension cutoff zero = 1\n    end\n";

  void
  report(const std::string &name,
         const Result      &r,
         const double       pressure_bound,
         const double       speed_bound)
  {
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
      return;
    std::cout << name << ": ";
    if (!r.ran)
      {
        std::cout << "stopped: " << r.error.substr(0, 200) << std::endl;
        return;
      }
    std::cout << "reached the end time, |mass change| < 1e-12: "
              << (std::abs(r.result.mass_change) < 1e-12 ? "yes" : "no");
    if (pressure_bound > 0.)
      {
        const auto &e = r.result.errors->values;
        std::cout << ", max |p - p0| < " << pressure_bound
                  << " Pa: " << (e[2][2] < pressure_bound ? "yes" : "no");
        if (speed_bound > 0.)
          std::cout << ", max |u| < " << speed_bound
                    << " m/s: " << (e[1][2] < speed_bound ? "yes" : "no");
      }
    if (std::getenv("FREE_SURFACE_VALUES"))
      std::cout << " [mass change " << r.result.mass_change << ", p error "
                << (r.result.errors ? r.result.errors->values[2][2] : 0.)
                << ", u error "
                << (r.result.errors ? r.result.errors->values[1][2] : 0.)
                << ", p range " << r.result.min_pressure << " "
                << r.result.max_pressure << ", steps " << r.result.n_steps
                << "]";
    std::cout << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string half_space = "1 + 2499*(1 - tanh(y/0.05))/2";
  for (unsigned int degree = 1; degree <= 3; ++degree)
    {
      const std::string k = ", degree " + std::to_string(degree);
      report("A granular CI/CM half-space at rest" + k,
             run<2>(
               column(tillotson_granular, half_space, "1e5", degree, 2e-3)),
             1e4,
             10.);
      report("B CI/CM half-space, default tension cutoff" + k,
             run<2>(column(tillotson_default, half_space, "1e5", degree, 2e-3)),
             0.,
             0.);
      report(
        "C steel block at rest" + k,
        run<2>(
          column(steel, "1 + 7869*(1 - tanh(y/0.05))/2", "1e5", degree, 2e-3)),
        1e6,
        1.);
      report("D compressed CI/CM slab releasing" + k,
             run<2>(column(tillotson_granular,
                           "abs(y) < 0.5 ? 2600 : 1",
                           "abs(y) < 0.5 ? 1e9 : 1e5",
                           degree,
                           5e-4,
                           false)),
             0.,
             0.);
    }
}
