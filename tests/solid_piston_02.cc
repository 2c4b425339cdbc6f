// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// The elastic-plastic piston of solid_piston_01 in 2D on an adaptive mesh:
// the strip [0, 1] x [0, 1/32] m, 200 x 2 coarse cells, density-gradient
// refinement (Noise filter 1e-4: a solid's density jumps by 0.5 %) to
// level 1 every 5 steps (finest cells as the 400-cell 1D run, hanging
// faces at every front), reflecting walls at x = 0 and on both
// sides (B'e mirrored there), open at x = 1; t = 100 us. Then the same run
// resumed from its checkpoint at step 3000 of 3480 (on 1 rank). On 1
// rank, and on 2 in the .mpirun=2 variant (the same output, without the
// restart). Checks: the plateaus and both
// fronts within 1 % of the exact states (solid_common.h) as in 1D; v = 0
// to round-off (1e-9 m/s); the mesh adapted (hanging faces: fewer cells
// than the uniform finest mesh); the resumed run's statistics.csv and last
// line probe are those of the straight run, bitwise.
#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "multimaterial_common.h"
#include "solid_common.h"

namespace
{
  const char *const aluminium_eos = R"(      set Model = Mie-Gruneisen
      subsection Mie-Gruneisen
        set Reference density   = 2790
        set Bulk sound speed    = 5330
        set Hugoniot slope      = 1.34
        set Gruneisen parameter = 2
      end
)";

  const std::string case_text = std::string(R"(set Dimension = 2
subsection Geometry
  set Global refinements = 0
  subsection Box
    set Lower corner = 0, 0
    set Upper corner = 1, 0.03125
    set Subdivisions = 200, 2
  end
end
subsection Boundary conditions
  set Types = 0: reflective wall, 1: outflow, 2: reflective wall, 3: reflective wall
end
subsection Discretization
  set Polynomial degree = 1
  set Numerical flux    = local Lax-Friedrichs
end
subsection Shock capturing
  set Indicator blending = true
  set Positivity limiter = true
end
subsection Time stepping
  set Scheme         = SSP RK3
  set Courant number = 0.3
  set End time       = 1e-4
end
subsection Mesh refinement
  set Enable                    = true
  set Criteria                  = density gradient
  set Interval                  = 5
  set Minimum level             = 0
  set Maximum level             = 1
  set Initial refinement cycles = 0
  subsection Density gradient
    set Noise filter = 1e-4
  end
end
subsection Checkpointing
  set Interval = 1000
end
subsection Multi-material
  set Number of materials = 1
  subsection Material 1
    set Name   = aluminium
    set Region = 1
    subsection Equation of state
)") + aluminium_eos + R"(    end
    subsection Constitutive model
      set Model = von Mises
      subsection Von Mises
        set Shear modulus  = 28.6e9
        set Yield strength = 0.26e9
      end
    end
    subsection Initial state
      set Density  = 2790
      set Velocity = -100; 0
      set Pressure = 0
    end
  end
end
)";

  std::string
  contents(const std::string &file)
  {
    std::ifstream      in(file);
    std::ostringstream text;
    text << in.rdbuf();
    return in ? text.str() : "<missing " + file + ">";
  }

  int
  run(const std::string &directory, const std::string &extra)
  {
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::ofstream("case.prm")
        << case_text
        << "subsection Output\n  set Output directory = " << directory
        << "\n  set Screen output = quiet\n  set Write fields = false\n"
           "  subsection Line probe\n    set Number of points = 2001\n"
           "    set Start point = 0, 0.015625\n"
           "    set End point = 1, 0.015625\n  end\nend\n"
        << extra;
    MPI_Barrier(MPI_COMM_WORLD);
    return regolith::run_application({"case.prm"});
  }

  std::string
  last_probe(const std::string &directory)
  {
    std::string file;
    for (const auto &entry : std::filesystem::directory_iterator(directory))
      if (entry.path().filename().string().rfind("line_probe_", 0) == 0)
        file = std::max(file, entry.path().string());
    return file;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool                               root =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  if (root)
    for (const std::string directory : {"straight", "split"})
      std::filesystem::remove_all(directory);
  MPI_Barrier(MPI_COMM_WORLD);
  // The restart on one rank only (CI time; checkpoint_01 and _03 resume
  // on two ranks).
  const bool one_rank =
    dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) == 1;
  int status = run("straight", "");
  if (one_rank)
    {
      // The straight run leaves checkpoints every 1000 steps and at its
      // end: resumed from a copy of its directory, without the one at the
      // end, the run must end as it did
      // (the resumed run drops the statistics rows after the checkpoint and
      // writes the line probe again, deleted here).
      std::filesystem::copy("straight",
                            "split",
                            std::filesystem::copy_options::recursive);
      for (const auto &entry : std::filesystem::directory_iterator("split"))
        if (entry.path().filename().string().rfind("line_probe_", 0) == 0)
          std::filesystem::remove(entry.path());
      // Without the checkpoint at the end: it resumes from step 3000.
      std::string last;
      for (const auto &entry :
           std::filesystem::directory_iterator("split/checkpoints"))
        last = std::max(last, entry.path().string());
      std::filesystem::remove_all(last);
      status +=
        run("split", "subsection Checkpointing\n  set Resume = true\nend\n");
    }
  if (!root)
    return 0;

  const auto              eos = multimaterial_test::make_eos(aluminium_eos);
  const double            u_piston = 100., t = 1e-4;
  const solid_test::Exact x =
    solid_test::piston_solution(*eos, 2790., 28.6e9, 0.26e9, u_piston);
  const auto   probe     = multimaterial_test::read_csv(last_probe("straight"));
  const double x_elastic = (x.elastic_speed - u_piston) * t,
               x_plastic = (x.plastic_speed - u_piston) * t;
  const auto mean        = [&](const std::string &name, double a, double b) {
    double       sum = 0.;
    unsigned int n   = 0;
    for (std::size_t i = 0; i < probe.rows.size(); ++i)
      if (probe.get("x", i) > a && probe.get("x", i) < b)
        sum += probe.get(name, i), ++n;
    return sum / n;
  };
  const double gap = 10. / 400, mid = 0.5 * (x_plastic + x_elastic),
               half = 0.25 * (x_elastic - x_plastic);
  const double p2   = mean("pressure", gap, x_plastic - gap),
               rho2 = mean("density", gap, x_plastic - gap),
               u2   = mean("velocity_x", gap, x_plastic - gap),
               p_y  = mean("pressure", mid - half, mid + half),
               u_y  = mean("velocity_x", mid - half, mid + half);
  const auto front  = [&](const double level) {
    double at = 0.;
    for (std::size_t i = 1; i < probe.rows.size(); ++i)
      if ((probe.get("velocity_x", i - 1) - level) *
            (probe.get("velocity_x", i) - level) <=
          0.)
        at = probe.get("x", i);
    return at;
  };
  const double elastic_at = front(0.5 * (-u_piston + x.u_y - u_piston));
  const double plastic_at = front(0.5 * (x.u_y - u_piston));
  double       v_max      = 0.;
  for (std::size_t i = 0; i < probe.rows.size(); ++i)
    v_max = std::max(v_max, std::abs(probe.get("velocity_y", i)));
  // The final mesh size (summary.json).
  const std::string summary = contents("straight/summary.json");
  const auto        at      = summary.find("\"n_cells\"");
  const double      cells   = at == std::string::npos ?
                                0. :
                                std::stod(summary.substr(summary.find(':', at) + 1));
  const auto near = [](const double a, const double b, const double tol) {
    return std::abs(a / b - 1.) < tol;
  };

  std::cout << "exit statuses " << status << std::endl;
  std::printf("plastic plateau within 1 %%: p %s, rho %s, u %s\n",
              near(p2, x.plastic.p, 0.01) ? "yes" : "no",
              near(rho2, x.plastic.rho, 0.01) ? "yes" : "no",
              std::abs(u2) < 0.01 * u_piston ? "yes" : "no");
  std::printf("elastic precursor within 1 %%: p_y %s, u_y %s\n",
              near(p_y, x.yield.p, 0.01) ? "yes" : "no",
              std::abs(u_y - (x.u_y - u_piston)) < 0.01 * u_piston ? "yes" :
                                                                     "no");
  std::printf("fronts within 1 %%: elastic %s, plastic %s\n",
              near(elastic_at, x_elastic, 0.01) ? "yes" : "no",
              near(plastic_at, x_plastic, 0.01) ? "yes" : "no");
  std::printf("v = 0 to 1e-9 m/s: %s\n", v_max < 1e-9 ? "yes" : "no");
  std::printf("adapted (400 < cells < 1600 of the uniform finest mesh): "
              "%s\n",
              cells > 400. && cells < 1600. ? "yes" : "no");
  if (one_rank)
    std::printf("resumed run bitwise the straight one: statistics %s, line "
                "probe %s\n",
                contents("straight/statistics.csv") ==
                    contents("split/statistics.csv") ?
                  "yes" :
                  "no",
                contents(last_probe("straight")) ==
                    contents(last_probe("split")) ?
                  "yes" :
                  "no");
  if (std::getenv("MULTIMATERIAL_VALUES"))
    std::printf("DG: p_y %.6g u_y %.6g p2 %.6g rho2 %.7g u2 %.4g elastic at "
                "%.5g (%.5g) plastic at %.5g (%.5g), |v| %.3g, cells %g\n",
                p_y,
                u_y,
                p2,
                rho2,
                u2,
                elastic_at,
                x_elastic,
                plastic_at,
                x_plastic,
                v_max,
                cells);
}
