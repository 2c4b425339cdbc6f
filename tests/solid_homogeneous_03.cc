// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Isotropic compression in 2D r-z (Geometry/Coordinate system =
// axisymmetric, issue 14) in the DG solver and in the material-point driver
// (one model, two drivers): aluminium (Mie-Gruneisen, von Mises G = 27.6
// GPa, Y = 0.3 GPa) moving as x = (1 - rate t) X in r and z, u = -rate x at
// t = 0, rate = 1e3 1/s, to t = 50 us (stretch 0.95 in r, z and theta: the
// strain 1 - rho0/rho = 1 - 0.95^3), degree 2, 32 x 64 cells on r in
// [0, 2], z in [-2, 2] m, the axis a symmetry wall, open elsewhere. The
// hoop strain rate u_r/r = -rate completes the isotropic velocity gradient:
// B'e stays the identity and no shear stress arises (without it the
// deviatoric rate would be 2/3 rate, and the aluminium would yield at 0.6 %
// of the 14 % strain). Over r < 0.4, |z| < 0.4 (not reached by the waves
// from the open sides) the DG state must be uniform and equal the
// driver's (1000 steps) within 1e-4 of each quantity's scale: density and
// pressure (about 6.7 GPa), the von Mises equivalent stress (scale Y) and
// the plastic strain (scale 1e-3: none).
#include <deal.II/base/mpi.h>

#include "solid_homogeneous.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double                   rate = 1e3, t = 5e-5, stretch = 1. - rate * t;
  const double                   strain = 1. - stretch * stretch * stretch;
  const solid_homogeneous::State driver =
    solid_homogeneous::material_point("isotropic compression",
                                      rate,
                                      strain,
                                      1000);

  const std::string text = R"(set Dimension = 2
subsection Geometry
  set Coordinate system = axisymmetric
  subsection Box
    set Lower corner = 0, -2
    set Upper corner = 2, 2
    set Subdivisions = 32, 64
  end
end
subsection Boundary conditions
  set Types = 0: reflective wall, 1: outflow, 2: outflow, 3: outflow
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
    set Number of points = 81
    set Start point      = 0.01, -0.4
    set End point        = 0.4, 0.4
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
      set Velocity = -1e3*x; -1e3*y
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
  const double r = 0.41, tol = 1e-4;
  std::printf("driver: density %s the exact rho0/stretch^3\n",
              std::abs(driver.density / (2785. / (1. - strain)) - 1.) < 1e-8 ?
                "is" :
                "is not");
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
          1e-3,
          tol);
  return status;
}
