// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// A multi-material run stopped and resumed from its checkpoint is the run
// without the stop, bitwise: the water-air shock tube of
// multimaterial_shock_tube_01 on 200 cells with interface refinement off,
// 300 steps straight, and 137 steps, a stop, and the rest after
// Checkpointing/Resume (on the rank count of this run: 1, and 2 in the
// .mpirun=2 variant). Checks: statistics.csv (mass, momentum, energy,
// extrema and every material's mass and volume, 12 digits) and the last
// line probe are the same files.
#include <deal.II/base/mpi.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "multimaterial_common.h"

namespace
{
  const std::string case_text = R"(set Dimension = 1
subsection Geometry
  set Global refinements = 0
  subsection Box
    set Subdivisions = 200
  end
end
subsection Boundary conditions
  set Types = 0: outflow, 1: outflow
end
subsection Discretization
  set Polynomial degree = 2
end
subsection Shock capturing
  set Indicator blending = true
  set Positivity limiter = true
end
subsection Time stepping
  set End time                = 1
  set Maximum number of steps = 300
end
subsection Checkpointing
  set Interval = 137
end
subsection Multi-material
  set Number of materials = 2
  subsection Material 1
    set Name   = water
    subsection Equation of state
      set Model = stiffened gas
      subsection Stiffened gas
        set Gamma              = 4.4
        set Reference pressure = 6e8
      end
    end
    subsection Initial state
      set Density  = 1000
      set Pressure = 1e9
    end
  end
  subsection Material 2
    set Name   = air
    set Region = x - 0.7
    subsection Equation of state
      set Model = ideal gas
    end
    subsection Initial state
      set Density  = 50
      set Pressure = 1e5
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
           "  set Output interval = 1\n  set Statistics interval = 1\n"
           "  subsection Line probe\n    set Number of points = 401\n"
           "  end\nend\n"
        << extra;
    MPI_Barrier(MPI_COMM_WORLD);
    return regolith::run_application({"case.prm"});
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
  int status = run("straight", "");
  status += run("split",
                "subsection Time stepping\n  set Maximum number of steps = "
                "137\nend\n");
  status +=
    run("split", "subsection Checkpointing\n  set Resume = true\nend\n");
  if (!root)
    return 0;
  const bool same_statistics =
    contents("straight/statistics.csv") == contents("split/statistics.csv");
  const auto last = [](const std::string &directory) {
    std::string file;
    for (const auto &entry : std::filesystem::directory_iterator(directory))
      if (entry.path().filename().string().rfind("line_probe_", 0) == 0)
        file = std::max(file, entry.path().string());
    return file;
  };
  const bool same_probe = contents(last("straight")) == contents(last("split"));
  std::cout << "exit statuses " << status << std::endl
            << "statistics.csv the same: " << (same_statistics ? "yes" : "no")
            << std::endl
            << "last line probe the same: " << (same_probe ? "yes" : "no")
            << std::endl;
}
