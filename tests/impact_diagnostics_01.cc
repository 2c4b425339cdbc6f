// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Impact diagnostics (statistics.csv columns, issue 14) on a state whose
// answers are known, in r-z on [0, 2] x [-2, 2] m, 16 x 32 cells, degree 1,
// the first row (t = 0, the projected initial state, which at the k + 1
// Gauss points is the initial state itself):
// - a target (Tillotson CI/CM, 1260 kg/m^3) filling z < 0 except a
//   hemispherical cavity of radius 0.5 m around the origin (gas), moving
//   down at 1 m/s; a target blob (r < 0.5, 0.5 < z < 1) moving up at 1 m/s;
//   a buried gas pocket (the square 1.25 < r < 1.5, -1.75 < z < -1.5, on cell
//   faces);
// - crater depth and radius, the cavity connected to the impact point in
//   0.125 m bins: within 0.03 m of the cavity's 0.5 (the bins' cavity
//   shares resolve the interface within a bin); the pocket is not crater;
// - escaping mass: the blob's, 1260 pi 0.5^2 0.5 = 494.8 kg, within 1e-6;
// - target momentum along -z without the escaping ejecta: the lower
//   target's mass, mass_target - the blob's (statistics.csv's own target
//   mass; the cavity cuts cells, so that differs from 1260 (8 pi - 2/3 pi
//   0.5^3) by the quadrature); ejecta momentum: the blob's mass times
//   1 m/s; beta = lower / (lower - blob) (the initial momentum is the lower
//   target's minus the blob's) and beta_ejecta = 1 + blob / (lower - blob),
//   the same: within 1e-5 (the diagnostics integrate at the k + 1 Gauss
//   points, the statistics with the operator's quadrature, and the
//   integrand, partial density times m/rho, is rational: measured 4e-6);
// - shock pressure and depth: the target's pressure has a Gaussian peak of
//   1e9 Pa (width 0.1 m) at depth 1 m: the largest value at the Gauss
//   points within the axis band is within 10 % of it and its depth within
//   a cell (0.125 m).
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
  set Numerical flux    = local Lax-Friedrichs
end
subsection Time stepping
  set End time = 1e-9
end
subsection Output
  set Output directory = out
  set Screen output    = quiet
  set Write fields     = false
end
subsection Impact diagnostics
  set Target = target
  set Crater bin size = 0.125
end
subsection Multi-material
  set Number of materials = 2
)" +
    multimaterial_test::material_section(1,
                                         "gas",
                                         "1",
                                         multimaterial_test::monatomic_gas,
                                         "1",
                                         "0; 0",
                                         "1e5") +
    multimaterial_test::material_section(
      2,
      "target",
      "max(min(min(-y, sqrt(x^2 + y^2) - 0.5), "
      "max(abs(x - 1.375), abs(y + 1.625)) - 0.125), "
      "min(min(y - 0.5, 1 - y), 0.5 - x))",
      "set Model = Tillotson\nsubsection Tillotson\n"
      "  set Parameter set = CI/CM chondrite\n"
      "  set Reference density = 1260\nend\n",
      "1260",
      "0; y > 0 ? 1 : -1",
      "1e5 + 1e9 * exp(-((y + 1) / 0.1)^2)") +
    "end\n";
  const int status = multimaterial_test::run(text);
  std::printf("exit status %d\n", status);
  const auto   rows  = multimaterial_test::read_csv("out/statistics.csv");
  const double pi    = M_PI;
  const double blob  = 1260. * pi * 0.25 * 0.5;
  const double lower = rows.get("mass_target", 0) - blob;
  const auto   near  = [](const double a, const double b, const double tol) {
    return std::abs(a - b) <= tol ? "yes" : "no";
  };
  std::printf("crater depth %.4f, 0.5 within 0.03: %s\n",
              rows.get("crater_depth", 0),
              near(rows.get("crater_depth", 0), 0.5, 0.03));
  std::printf("crater radius %.4f, 0.5 within 0.03 (pocket not crater): %s\n",
              rows.get("crater_radius", 0),
              near(rows.get("crater_radius", 0), 0.5, 0.03));
  std::printf("escaping mass %.2f kg, the blob's %.2f within 1e-6: %s\n",
              rows.get("escaping_mass", 0),
              blob,
              near(rows.get("escaping_mass", 0) / blob, 1., 1e-6));
  std::printf("target momentum %.1f, the lower target's %.1f within "
              "1e-5: %s\n",
              rows.get("target_momentum", 0),
              lower,
              near(rows.get("target_momentum", 0) / lower, 1., 1e-5));
  std::printf("ejecta momentum %.2f, the blob's %.2f within 1e-6: %s\n",
              rows.get("ejecta_momentum", 0),
              blob,
              near(rows.get("ejecta_momentum", 0) / blob, 1., 1e-6));
  const double beta = lower / (lower - blob);
  std::printf("beta %.6f, beta_ejecta %.6f, lower / (lower - blob) %.6f "
              "within 1e-5: %s %s\n",
              rows.get("beta", 0),
              rows.get("beta_ejecta", 0),
              beta,
              near(rows.get("beta", 0), beta, 1e-5),
              near(rows.get("beta_ejecta", 0), beta, 1e-5));
  std::printf("shock pressure %.3e Pa at depth %.3f m, 1e9 within 10 %% and "
              "1 within a cell: %s %s\n",
              rows.get("shock_pressure", 0),
              rows.get("shock_depth", 0),
              near(rows.get("shock_pressure", 0) / 1e9, 1., 0.1),
              near(rows.get("shock_depth", 0), 1., 0.125));
  std::printf("compaction front (no porosity): %g %g\n",
              rows.get("compaction_front_depth", 0),
              rows.get("compaction_front_radius", 0));
  return status;
}
