// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Energy deposition of a point burst (issue 15) in 3D, against the
// analytic surface integral of the fluence: a sphere of radius 1 (Tillotson
// CI/CM, 1260 kg/m^3, with von Mises strength: the 3D solid system) in a
// tenuous gas on [-1.5, 1.5]^3, 6^3 cells of 0.5 m, degree 1; the burst at
// (3, 0, 0), device yield 1e-6 kt, e-fold depth 0.8 mm (unresolved): the
// body absorbs (1 - sqrt(1 - (1/3)^2)) / 2 = 0.0285955 of the output,
// within 0.1 % (measured -1.5e-4: the face integrals stop at 2^6 sub-faces
// per direction where the shadow's edge crosses a face). The deposited
// energy is printed to 10 digits: the 1-rank and 2-rank outputs are the
// same file (each face's integral does not depend on the partition).
#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>

#include "multimaterial_common.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool                               root =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  const std::string text =
    R"(set Dimension = 3
subsection Geometry
  subsection Box
    set Lower corner = -1.5, -1.5, -1.5
    set Upper corner = 1.5, 1.5, 1.5
    set Subdivisions = 6, 6, 6
  end
end
subsection Boundary conditions
  set Types = 0: outflow, 1: outflow, 2: outflow, 3: outflow, 4: outflow, 5: outflow
end
subsection Discretization
  set Polynomial degree = 1
  set Numerical flux    = local Lax-Friedrichs
end
subsection Shock capturing
  set Positivity limiter = true
end
subsection Time stepping
  set Scheme   = SSP RK3
  set End time = 1e-9
end
subsection Output
  set Output directory = out
  set Screen output    = quiet
  set Write fields     = false
end
subsection Multi-material
  set Number of materials = 3
)" +
    multimaterial_test::material_section(1,
                                         "gas",
                                         "1",
                                         multimaterial_test::monatomic_gas,
                                         "1e-3",
                                         "0; 0; 0",
                                         "100") +
    R"(  subsection Material 2
    set Name = body
    set Region = 1 - sqrt(x^2 + y^2 + z^2)
    subsection Equation of state
      set Model = Tillotson
      subsection Tillotson
        set Parameter set = CI/CM chondrite
        set Reference density = 1260
      end
    end
    subsection Constitutive model
      set Model = von Mises
      subsection Von Mises
        set Shear modulus  = 1e9
        set Yield strength = 1e6
      end
    end
    subsection Initial state
      set Density  = 1260
      set Pressure = 100
    end
  end
)" +
    multimaterial_test::material_section(3,
                                         "unused",
                                         "-1",
                                         multimaterial_test::monatomic_gas,
                                         "1e-3",
                                         "0; 0; 0",
                                         "100") +
    R"(end
subsection Energy deposition
  set Model = point burst
  set Burst position = 3, 0, 0
  set Energy = 1e-6
  set Energy is = device yield
  set Profile = custom
  set Attenuation length = 0.1
  set Ray step = 0.05
end
)";
  const int    status = multimaterial_test::run(text);
  const double deposited =
    multimaterial_test::summary_value("deposited_energy");
  const double analytic = 1e-6 * 4.184e12 * (1. - std::sqrt(1. - 1. / 9.)) / 2.;
  if (root)
    {
      std::printf("exit status %d\n", status);
      std::printf("deposited %.10e J, analytic %.6e J, within 0.1 %%: %s\n",
                  deposited,
                  analytic,
                  std::abs(deposited - analytic) <= 1e-3 * analytic ? "yes" :
                                                                      "no");
    }
}
