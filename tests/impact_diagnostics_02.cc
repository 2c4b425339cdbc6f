// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Momentum through the boundaries (issue 14: beta of a half-space larger
// than the domain). In r-z on [0, 1] x [-1, 1] m, 4 x 8 cells, degree 1, a
// uniform target (Tillotson CI/CM, 1260 kg/m^3, 1e5 Pa) moves down at
// U = 10 m/s with every side open: the far field is that same state, so the
// flow stays uniform, and by t = 1e-4 s the exact outward fluxes are
// - bottom (id 2): mass rho U pi R^2 t, z momentum -(rho U^2 + p) pi R^2 t,
//   of which -rho U^2 pi R^2 t without the far field's pressure force;
// - top (id 3): the opposite mass, z momentum +rho U^2 pi R^2 t without it;
// - the side (id 1): none.
// So target_momentum_out (Target boundaries = 1, 2) and
// ejecta_momentum_out (Ejecta boundaries = 3) are both rho U^2 pi R^2 t,
// and the domain's momentum does not change: beta_total = beta + rho U^2
// pi R^2 t / (m U) with m = rho pi R^2 2 (the initial momentum's mass).
#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>

#include "multimaterial_common.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string                        text =
    R"(set Dimension = 2
subsection Geometry
  set Coordinate system = axisymmetric
  subsection Box
    set Lower corner = 0, -1
    set Upper corner = 1, 1
    set Subdivisions = 4, 8
  end
end
subsection Boundary conditions
  set Types = 0: reflective wall, 1: outflow, 2: outflow, 3: outflow
end
subsection Discretization
  set Polynomial degree = 1
  set Numerical flux    = local Lax-Friedrichs
end
subsection Time stepping
  set End time = 1e-4
end
subsection Output
  set Output directory = out
  set Screen output    = quiet
  set Write fields     = false
end
subsection Impact diagnostics
  set Target            = target
  set Target boundaries = 1, 2
  set Ejecta boundaries = 3
end
subsection Multi-material
  set Number of materials = 2
)" +
    multimaterial_test::material_section(1,
                                         "gas",
                                         "-1",
                                         multimaterial_test::monatomic_gas,
                                         "1",
                                         "0; 0",
                                         "1e5") +
    multimaterial_test::material_section(
      2,
      "target",
      "1",
      "set Model = Tillotson\nsubsection Tillotson\n"
      "  set Parameter set = CI/CM chondrite\n"
      "  set Reference density = 1260\nend\n",
      "1260",
      "0; -10",
      "1e5") +
    "end\n";
  const int status = multimaterial_test::run(text);
  std::printf("exit status %d\n", status);
  const auto   rows = multimaterial_test::read_csv("out/statistics.csv");
  const auto   last = rows.rows.size() - 1;
  const double t = rows.get("time", last), area = M_PI, rho = 1260., U = 10.;
  const auto   relative = [](const double a, const double b) {
    return std::abs(a - b) / std::abs(b);
  };
  const auto check = [&](const char *name, const double exact) {
    const double value = rows.get(name, last);
    std::printf("%s %.6e, exact %.6e: relative difference below 1e-6: %s\n",
                name,
                value,
                exact,
                relative(value, exact) < 1e-6 ? "yes" : "no");
  };
  std::printf("t = %g\n", t);
  check("boundary2_flux_mass", rho * U * area * t);
  check("boundary3_flux_mass", -rho * U * area * t);
  // The whole boundary's far-field forces cancel: its z momentum flux is 0.
  const double scale = rho * U * U * area * t;
  std::printf("whole boundary: z momentum flux below 1e-9 of rho U^2 pi R^2 "
              "t: %s\n",
              std::abs(rows.get("boundary_flux_momentum_y", last)) <
                  1e-9 * scale ?
                "yes" :
                "no");
  check("boundary2_flux_momentum_y", -rho * U * U * area * t);
  check("boundary3_flux_momentum_y", rho * U * U * area * t);
  check("target_momentum_out", rho * U * U * area * t);
  check("ejecta_momentum_out", rho * U * U * area * t);
  std::printf("side (id 1): mass and z momentum below 1e-9 of the "
              "bottom's: %s\n",
              std::abs(rows.get("boundary1_flux_mass", last)) <
                    1e-9 * rho * U * area * t &&
                  std::abs(rows.get("boundary1_flux_momentum_y", last)) <
                    1e-9 * scale ?
                "yes" :
                "no");
  const double m_v = rho * area * 2. * U;
  check("beta_total", rows.get("beta", last) + rho * U * U * area * t / m_v);
  return status;
}
