// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Self-gravity (issue 15): the potential of a uniform sphere (radius 1 m,
// 1260 kg/m^3, in a gas of 1e-3 kg/m^3) in r-z on [0, 2] x [-2, 2], 16 x 32
// cells, FE_Q degree 2, CG with Trilinos AMG, the far field -G M / |x - c|
// on the outer boundaries. Against the analytic potential of the sphere,
// -G M (3 R^2 - r^2) / (2 R^3) inside and -G M / r outside (M = 4/3 pi R^3
// rho): at the centre, on the surface at the pole and at the equator, and
// at r = 2, within 1 % (the cells cut by the surface carry sampled volume
// fractions, weighted by radius: the run's mass is 0.28 % above M). The bound
// mass is all the mass at rest. Run on 1 and 2 ranks: the same output.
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
    R"(set Dimension = 2
subsection Geometry
  set Coordinate system = axisymmetric
  subsection Box
    set Lower corner = 0, -2
    set Upper corner = 2, 2
    set Subdivisions = 16, 32
  end
end
subsection Boundary conditions
  set Types = 0: reflective wall, 1: outflow, 2: outflow, 3: outflow
end
subsection Discretization
  set Polynomial degree = 1
end
subsection Time stepping
  set End time = 1e-9
end
subsection Output
  set Output directory = out
  set Screen output    = quiet
  set Write fields     = false
end
subsection Gravity
  set Self-gravity  = true
  set Report points = 0, 0; 0, 1; 1, 0; 2, 0
end
subsection Multi-material
  set Number of materials = 2
)" +
    multimaterial_test::material_section(1,
                                         "gas",
                                         "1",
                                         multimaterial_test::monatomic_gas,
                                         "1e-3",
                                         "0; 0",
                                         "100") +
    multimaterial_test::material_section(
      2,
      "body",
      "1 - sqrt(x^2 + y^2)",
      "set Model = Tillotson\nsubsection Tillotson\n"
      "  set Parameter set = CI/CM chondrite\n"
      "  set Reference density = 1260\nend\n",
      "1260",
      "0; 0",
      "100") +
    "end\n";
  const int    status   = multimaterial_test::run(text);
  const auto   rows     = multimaterial_test::read_csv("out/statistics.csv");
  const double gm       = 6.674e-11 * 1260. * 4. / 3. * M_PI;
  const double exact[4] = {-1.5 * gm, -gm, -gm, -gm / 2.};
  const char  *where[4] = {"centre", "pole", "equator", "r = 2"};
  if (root)
    {
      std::printf("exit status %d\n", status);
      for (unsigned int i = 0; i < 4; ++i)
        {
          const double phi = rows.get("potential_" + std::to_string(i), 0);
          std::printf("%s: potential %.4e, analytic %.4e, within 1 %%: %s\n",
                      where[i],
                      phi,
                      exact[i],
                      std::abs(phi - exact[i]) <= 0.01 * std::abs(exact[i]) ?
                        "yes" :
                        "no");
        }
      std::printf("bound mass = the mass within 1e-12: %s\n",
                  std::abs(rows.get("bound_mass", 0) - rows.get("mass", 0)) <=
                      1e-12 * rows.get("mass", 0) ?
                    "yes" :
                    "no");
    }
}
