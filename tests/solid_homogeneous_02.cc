// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Simple shear at a constant rate in the DG solver and in the
// material-point driver (one model, two drivers; issue 13): aluminium
// (Mie-Gruneisen, von Mises G = 27.6 GPa, Y = 0.3 GPa) with u_x = rate y
// (steady: L is nilpotent), rate = 1e3 1/s, to shear 0.1 (t = 100 us), 2D,
// degree 2 (the kinetic energy is quadratic in y: at degree 1 its
// projection error moves the small pressure, 32 MPa, by 2 % in each cell),
// periodic in x (2 cells), 64 cells on y in [-1, 1] m with open ends. The
// off-diagonal stretching of B'e, the yield at Y/sqrt(3) shear stress
// (shear 1.1 %) and the plastic flow to shear 0.1 are exercised; the
// neo-Hookean normal stresses also load the open ends. Over |y| < 0.2 (not yet
// reached by the waves from the ends) the DG state must be uniform and equal
// the driver's (1000 steps) within 1e-5 of each quantity's scale: density
// (rho0), pressure (its heating by the plastic work, scale the driver's value),
// the von Mises equivalent stress (scale Y) and the plastic strain. Measured
// 2026-12-21: pressure 32.46629 MPa (driver 32.46627), plastic strain
// 0.05411262 (0.05411262).
#include <deal.II/base/mpi.h>

#include "solid_homogeneous.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double                   rate = 1e3, strain = 0.1, t = strain / rate;
  const solid_homogeneous::State driver =
    solid_homogeneous::material_point("simple shear", rate, strain, 1000);

  const std::string text = R"(set Dimension = 2
subsection Geometry
  subsection Box
    set Lower corner = 0, -1
    set Upper corner = 0.0625, 1
    set Subdivisions = 2, 64
  end
end
subsection Boundary conditions
  set Types = 0: periodic, 1: periodic, 2: outflow, 3: outflow
end
subsection Discretization
  set Polynomial degree = 2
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
    set Start point      = 0.03, -1
    set End point        = 0.03, 1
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
      set Velocity = 1e3*y; 0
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
  const double r = 0.2, tol = 1e-5;
  compare("density",
          sample(probe, "y", "density", r),
          driver.density,
          driver.density,
          tol);
  compare("pressure",
          sample(probe, "y", "pressure", r),
          driver.pressure,
          driver.pressure,
          tol);
  compare("equivalent stress",
          sample(probe, "y", "equivalent_stress_aluminium", r),
          driver.equivalent_stress,
          0.3e9,
          tol);
  compare("plastic strain",
          sample(probe, "y", "plastic_strain_aluminium", r),
          driver.plastic_strain,
          driver.plastic_strain,
          tol);
  return status;
}
