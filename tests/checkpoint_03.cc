// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Adaptive restarts are bitwise (on the rank count of this run: 1, and 2
// with mpirun=2). A 2D Sedov blast on an adaptive mesh (the set-up of
// benchmarks/sedov_amr.prm, to t = 0.03: 317 steps, about 60 adaptations,
// checkpoints every 12 steps) runs straight, and again stopped at step 37 and
// resumed. Every statistics row, every line probe and the final checkpoint
// must be identical. Before the fixes of issue 11 the resumed run drifted by
// round-off from step 113 on 2 ranks (p4est's load partitions otherwise than
// the run did) and from step 244 on 1 (deal.II numbers a refined mesh's cells
// by its history, MatrixFree batches cells by those numbers).
#include <deal.II/base/mpi.h>

#include <regolith/base/application.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
  const char *case_text = R"(set Dimension = 2
subsection Geometry
  set Global refinements = 2
  subsection Box
    set Lower corner = 0, 0
    set Upper corner = 1.2, 1.2
    set Subdivisions = 3, 3
  end
end
subsection Initial conditions
  subsection Expressions
    set Constants = E=0.07783925, s=0.025, gamma=1.4, p0=1e-5
    set Density   = 1
    set Velocity  = 0; 0
    set Pressure  = (gamma - 1)*E*4/(pi*s^2)*exp(-(x^2 + y^2)/s^2) + p0
  end
end
subsection Boundary conditions
  set Types = 0: reflective wall, 1: outflow, 2: reflective wall, 3: outflow
end
subsection Shock capturing
  set Indicator blending = true
  set Positivity limiter = true
end
subsection Mesh refinement
  set Enable                    = true
  set Interval                  = 5
  set Minimum level             = 2
  set Maximum level             = 5
  set Criteria                  = pressure gradient, shock indicator
  set Refine threshold          = 0.3
  set Coarsen threshold         = 0.05
  set Initial refinement cycles = 3
end
subsection Time stepping
  set Scheme         = SSP RK3
  set Courant number = 0.5
  set End time       = 0.03
end
subsection Checkpointing
  set Interval = 12
end
subsection Output
  set Screen output       = quiet
  set Write fields        = false
  set Statistics interval = 1
  set Output interval     = 0.01
  subsection Line probe
    set Number of points = 101
    set Start point      = 0, 0
    set End point        = 1.2, 1.2
  end
end
)";

  std::string
  contents(const std::string &file_name)
  {
    std::ifstream      in(file_name, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return in ? text.str() : "<missing " + file_name + ">";
  }

  int
  run(const std::string &directory, const std::string &extra)
  {
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::ofstream("case.prm")
        << case_text
        << "subsection Output\n  set Output directory = " << directory
        << "\nend\n"
        << extra;
    MPI_Barrier(MPI_COMM_WORLD);
    return regolith::run_application({"case.prm"});
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // A clean start: files of an earlier run would be compared.
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    for (const std::string directory : {"straight", "split"})
      std::filesystem::remove_all(directory);
  int status = run("straight", "");
  status += run("split",
                "subsection Time stepping\n  set Maximum number of steps = "
                "37\nend\n");
  status +=
    run("split", "subsection Checkpointing\n  set Resume = true\nend\n");

  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return 0;
  const std::string rows    = contents("straight/statistics.csv");
  bool              same    = rows == contents("split/statistics.csv");
  unsigned int      n_files = 1;
  for (const auto &entry : std::filesystem::directory_iterator("straight"))
    {
      const std::string name = entry.path().filename().string();
      if (name.rfind("line_probe_", 0) == 0)
        {
          same =
            same && contents("straight/" + name) == contents("split/" + name);
          ++n_files;
        }
    }
  // The final checkpoint: mesh and solution files as written.
  std::string last;
  for (const auto &entry :
       std::filesystem::directory_iterator("straight/checkpoints"))
    last = std::max(last, entry.path().filename().string());
  last = "/checkpoints/" + last + "/";
  for (const std::string name : {"mesh", "mesh_fixed.data"})
    {
      same = same && contents("straight" + last + name) ==
                       contents("split" + last + name);
      ++n_files;
    }
  std::cout << "exit statuses " << status << ", "
            << std::count(rows.begin(), rows.end(), '\n') - 1
            << " statistics rows; statistics, line probes and final "
               "checkpoint identical ("
            << n_files << " files): " << (same ? "yes" : "no") << std::endl;
}
