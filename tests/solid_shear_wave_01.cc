// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// A standing elastic shear wave in 2D: aluminium (Mie-Gruneisen 2790
// kg/m^3, c0 = 5330 m/s; von Mises G = 28.6 GPa with a yield strength too
// high to reach) on the periodic strip [0, 1] x [0, 0.125], 16 x 2 cells,
// degree 2, initial velocity u_y = U sin(2 pi x), U = 1 m/s. Linear
// elasticity: u_y = U sin(kx) cos(k c_s t), c_s = sqrt(G/rho) = 3201.7 m/s,
// and the shear stress sigma_xy = rho c_s U cos(kx) sin(k c_s t). At a
// quarter period t = 1/(4 c_s) the velocity vanishes (a 1 % error in c_s
// leaves 1.6 % of U) and the shear stress peaks: the von Mises stress
// sqrt(3) |sigma_xy| reaches sqrt(3) rho c_s U = 15.47 MPa at x = 0 and
// 1/2. Checks: max |u_y| < 1 % of U; the largest von Mises stress on the
// line probe within 2 % of sqrt(3) rho c_s U; no plastic strain; mass and
// total energy (kinetic + internal + stored) kept to 1e-10 (closed
// domain). Run on 1 and 2 ranks (same output): the xy components, the
// stretching term, and the shear traction across faces and ranks.
#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "multimaterial_common.h"

namespace
{
  const std::string prm_text = R"(set Dimension = 2
subsection Geometry
  set Global refinements = 0
  subsection Box
    set Lower corner = 0, 0
    set Upper corner = 1, 0.125
    set Subdivisions = 16, 2
  end
end
subsection Boundary conditions
  set Types = 0: periodic, 1: periodic, 2: periodic, 3: periodic
end
subsection Discretization
  set Polynomial degree = 2
  set Numerical flux    = local Lax-Friedrichs
end
subsection Time stepping
  set Scheme         = SSP RK3
  set Courant number = 0.3
  set End time       = 7.80810e-5
end
subsection Output
  set Output directory = out
  set Screen output    = quiet
  set Write fields     = false
  set Report           = conservation
  subsection Line probe
    set Number of points = 401
    set Start point      = 0, 0.0625
    set End point        = 1, 0.0625
  end
end
subsection Multi-material
  set Number of materials = 1
  subsection Material 1
    set Name   = aluminium
    set Region = 1
    subsection Equation of state
      set Model = Mie-Gruneisen
      subsection Mie-Gruneisen
        set Reference density   = 2790
        set Bulk sound speed    = 5330
        set Hugoniot slope      = 1.34
        set Gruneisen parameter = 2
      end
    end
    subsection Constitutive model
      set Model = von Mises
      subsection Von Mises
        set Shear modulus  = 28.6e9
        set Yield strength = 1e12
      end
    end
    subsection Initial state
      set Density  = 2790
      set Velocity = 0; sin(2*pi*x)
      set Pressure = 1e5
    end
  end
end
)";
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::string                              log;
  const int  status = multimaterial_test::run(prm_text, &log);
  const bool root =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  if (!root)
    return 0;
  const auto   probe = multimaterial_test::last_line_probe();
  const double rho = 2790., c_s = std::sqrt(28.6e9 / rho), U = 1.;
  double       u_max = 0., vm_max = 0., eps_max = 0.;
  for (std::size_t i = 0; i < probe.rows.size(); ++i)
    {
      u_max  = std::max(u_max, std::abs(probe.get("velocity_y", i)));
      vm_max = std::max(vm_max, probe.get("equivalent_stress_aluminium", i));
      eps_max =
        std::max(eps_max, std::abs(probe.get("plastic_strain_aluminium", i)));
    }
  const double      vm_exact = std::sqrt(3.) * rho * c_s * U;
  const auto        stats  = multimaterial_test::read_csv("out/statistics.csv");
  const std::size_t last   = stats.rows.size() - 1;
  const auto        change = [&](const std::string &name) {
    return std::abs(stats.get(name, last) / stats.get(name, 0) - 1.);
  };
  std::cout << "exit status " << status << std::endl;
  std::printf("velocity below 1 %% of U at a quarter period: %s\n",
              u_max < 0.01 * U ? "yes" : "no");
  std::printf("peak von Mises stress within 2 %% of sqrt(3) rho c_s U: %s\n",
              std::abs(vm_max / vm_exact - 1.) < 0.02 ? "yes" : "no");
  std::printf("no plastic strain: %s\n", eps_max < 1e-12 ? "yes" : "no");
  std::printf("mass and energy kept to 1e-10: %s\n",
              change("mass") < 1e-10 && change("energy") < 1e-10 ? "yes" :
                                                                   "no");
  if (std::getenv("MULTIMATERIAL_VALUES"))
    std::printf("max |u_y| %.4g, peak von Mises %.6g (exact %.6g), eps_p "
                "%.3g, mass %.3g, energy %.3g\n%s\n",
                u_max,
                vm_max,
                vm_exact,
                eps_max,
                change("mass"),
                change("energy"),
                log.c_str());
}
