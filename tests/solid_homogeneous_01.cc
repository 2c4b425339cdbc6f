// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Uniaxial compression at a constant rate in the DG solver and in the
// material-point driver (one model, two drivers; issue 13): aluminium
// (Mie-Gruneisen, von Mises G = 27.6 GPa, Y = 0.3 GPa) moving as
// x = (1 - rate t) X, i.e. u(x, 0) = -rate x, rate = 1e3 1/s, to 10 %
// strain (t = 100 us, 1 - rho0/rho = rate t as the driver's strain), 1D,
// degree 1, 128 cells on [-2, 2] m with open ends. The path goes through
// the elastic limit (strain 0.6 %) to about 10 GPa with 5 % plastic strain.
// Waves from the open ends (the far field is the initial state) reach
// |x| = 1.3 by the end; over |x| < 0.5 the DG state must be uniform and
// equal the driver's (1000 steps) within 1e-4 of each quantity's scale:
// density and pressure, the von Mises equivalent stress (scale Y) and the
// plastic strain. Measured 2026-12-21: pressure 10.48138 GPa (driver
// 10.48138), plastic strain 0.0663702 (0.0663678), density to 3e-8.
#include <deal.II/base/mpi.h>

#include "solid_homogeneous.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double                   rate = 1e3, strain = 0.1, t = strain / rate;
  const solid_homogeneous::State driver =
    solid_homogeneous::material_point("uniaxial strain", rate, strain, 1000);

  const std::string text = R"(set Dimension = 1
subsection Geometry
  subsection Box
    set Lower corner = -2
    set Upper corner = 2
    set Subdivisions = 128
  end
end
subsection Boundary conditions
  set Types = 0: outflow, 1: outflow
end
subsection Discretization
  set Polynomial degree = 1
  set Numerical flux    = local Lax-Friedrichs
end
subsection Time stepping
  set Scheme         = SSP RK3
  set Courant number = 0.3
  set End time       = )" + std::to_string(t) +
                           R"(
end
subsection Output
  set Output directory = out
  set Screen output    = quiet
  set Write fields     = false
  subsection Line probe
    set Number of points = 401
    set Start point      = -2
    set End point        = 2
  end
end
subsection Multi-material
  set Number of materials = 1
  subsection Material 1
    set Name   = aluminium
    set Region = 1
)" + solid_homogeneous::aluminium +
                           R"(    subsection Initial state
      set Density  = 2785
      set Velocity = -1e3*x
      set Pressure = 0
    end
  end
end
)";
  const int status = multimaterial_test::run(text);
  std::printf("exit status %d\n", status);
  const auto probe = multimaterial_test::last_line_probe();
  using solid_homogeneous::compare;
  using solid_homogeneous::sample;
  const double r = 0.5, tol = 1e-4;
  std::printf("driver: density %s the exact rho0/(1 - strain)\n",
              std::abs(driver.density / (2785. / (1. - strain)) - 1.) < 1e-8 ?
                "is" :
                "is not");
  compare("density",
          sample(probe, "x", "density", r),
          driver.density,
          driver.density,
          tol);
  compare("pressure",
          sample(probe, "x", "pressure", r),
          driver.pressure,
          driver.pressure,
          tol);
  compare("equivalent stress",
          sample(probe, "x", "equivalent_stress_aluminium", r),
          driver.equivalent_stress,
          0.3e9,
          tol);
  compare("plastic strain",
          sample(probe, "x", "plastic_strain_aluminium", r),
          driver.plastic_strain,
          driver.plastic_strain,
          tol);
  return status;
}
