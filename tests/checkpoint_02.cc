// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Checkpoints that a killed run leaves behind, inconsistent resumes and the
// unphysical-state checkpoint (2D Sod along x, degree 1, positivity
// limiter, p4est, Interval 5, Keep 2):
//  1. 15 steps keep checkpoints 10 and 15 only.
//  2. The newest (15) is damaged (a data file cut to half its size), a
//     later one (25) has a state.txt cut short, and a half-written
//     checkpoint_00000020.tmp lies there: Resume must skip 25 and 15, say
//     so, and continue from 10, giving the same statistics.csv and final
//     solution files as 20 steps straight; the damaged and stale ones are
//     replaced or removed.
//  3. Resume refuses (exit status 1, message naming the entry) a different
//     polynomial degree, dimension or coarse mesh, and a directory without
//     checkpoints.
//  4. Toro's 123 problem (two rarefactions, near vacuum) without limiter
//     turns unphysical after a few steps: exit status 2, a message with
//     step, time, position and values, and a checkpoint of the last good
//     state; resuming from it with the positivity limiter on reaches the
//     end time (exit status 0).
#include <deal.II/base/mpi.h>

#include <regolith/base/application.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  namespace fs = std::filesystem;

  const std::string base = R"(set Dimension = 2
subsection Geometry
  set Global refinements = 1
  subsection Box
    set Subdivisions = 4
  end
end
subsection Initial conditions
  set Type = Riemann problem
end
subsection Boundary conditions
  set Types = 0: outflow, 1: outflow
end
subsection Discretization
  set Polynomial degree = 1
end
subsection Shock capturing
  set Positivity limiter = true
end
subsection Time stepping
  set End time = 1
end
subsection Output
  set Screen output = quiet
  set Output interval = 0.02
end
subsection Checkpointing
  set Interval = 5
end
)";

  std::string
  with(const std::string &directory,
       const unsigned int max_steps,
       const std::string &extra = "")
  {
    return base + "subsection Output\n  set Output directory = " + directory +
           "\nend\nsubsection Time stepping\n  set Maximum number of steps = " +
           std::to_string(max_steps) + "\nend\n" + extra;
  }

  const std::string resume =
    "subsection Checkpointing\n  set Resume = true\nend\n";

  /// Runs regolith on @p text; returns the exit status and what it printed
  /// on stderr.
  std::pair<int, std::string>
  run(const std::string &text)
  {
    std::ofstream("case.prm") << text;
    std::ostringstream captured;
    auto              *old    = std::cerr.rdbuf(captured.rdbuf());
    const int          status = regolith::run_application({"case.prm"});
    std::cerr.rdbuf(old);
    return {status, captured.str()};
  }

  std::string
  contents(const fs::path &file)
  {
    std::ifstream      in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  std::string
  checkpoints(const std::string &directory)
  {
    std::vector<std::string> names;
    for (const auto &entry : fs::directory_iterator(directory + "/checkpoints"))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    std::string list;
    for (const auto &name : names)
      list += " " + name;
    return list;
  }

  /// The files of two checkpoints with the same step are identical.
  bool
  same_checkpoint(const fs::path &a, const fs::path &b)
  {
    bool same = fs::exists(a / "state.txt");
    for (const auto &entry : fs::directory_iterator(a))
      same =
        same && contents(entry.path()) == contents(b / entry.path().filename());
    return same;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // A clean start: checkpoints of an earlier run would be listed.
  for (const std::string directory : {"straight", "killed", "unstable"})
    fs::remove_all(directory);

  // 1.
  std::cout << "straight 20 steps: exit status "
            << run(with("straight", 20)).first << std::endl;
  std::cout << "15 steps: exit status " << run(with("killed", 15)).first
            << ", kept:" << checkpoints("killed") << std::endl;

  // 2. Damage as a killed run or a failing disk could.
  const fs::path dir  = "killed/checkpoints";
  const fs::path data = dir / "checkpoint_00000015/mesh_fixed.data";
  fs::resize_file(data, fs::file_size(data) / 2);
  fs::create_directory(dir / "checkpoint_00000020.tmp");
  std::ofstream(dir / "checkpoint_00000020.tmp/mesh") << "partial";
  fs::create_directory(dir / "checkpoint_00000025");
  {
    const std::string state = contents(dir / "checkpoint_00000010/state.txt");
    std::ofstream(dir / "checkpoint_00000025/state.txt")
      << state.substr(0, state.size() / 2);
  }
  const auto [status, notes] = run(with("killed", 20, resume));
  std::cout << "resume: exit status " << status << ", notes:\n"
            << notes << "kept:" << checkpoints("killed") << std::endl;
  std::cout << "statistics.csv as straight: "
            << (contents("straight/statistics.csv") ==
                    contents("killed/statistics.csv") ?
                  "yes" :
                  "no")
            << ", final checkpoint (mesh and solution) as straight: "
            << (same_checkpoint("straight/checkpoints/checkpoint_00000020",
                                dir / "checkpoint_00000020") ?
                  "yes" :
                  "no")
            << std::endl;

  // 3.
  const std::vector<std::pair<std::string, std::string>> bad = {
    {"degree 2",
     "subsection Discretization\n  set Polynomial degree = 2\nend\n"},
    {"dimension 3", "set Dimension = 3\n"},
    {"8 subdivisions",
     "subsection Geometry\n  subsection Box\n    set Subdivisions = 8\n  "
     "end\nend\n"},
    {"empty directory",
     "subsection Checkpointing\n  set Directory = nothing_here\nend\n"}};
  for (const auto &[title, change] : bad)
    {
      const auto [code, message] = run(with("killed", 30, resume + change));
      std::cout << "resume with " << title << ": exit status " << code << "\n"
                << message;
    }

  // 4.
  const std::string toro_123 =
    "subsection Initial conditions\n  subsection Riemann problem\n    set "
    "Left state = 1, -2, 0.4\n    set Right state = 1, 2, 0.4\n  end\nend\n"
    "subsection Time stepping\n  set End time = 0.15\n"
    "  set Step retries = 0\nend\n"
    "subsection Shock capturing\n  set Positivity limiter = false\nend\n";
  const auto [unstable, why_full] = run(with("unstable", 1000, toro_123));
  // The state is symmetric about x = 0.5: which of the two mirror points is
  // reported first depends on round-off (cell batch order, SIMD width), so
  // the values and the position are checked, not printed.
  std::string why        = why_full;
  const auto  state_from = why.find(": density = ");
  const auto  state_to   = why.find(". The last good state");
  const bool  has_state  = state_from != std::string::npos &&
                         state_to != std::string::npos &&
                         why.find("specific internal energy = -") < state_to &&
                         why.find(" at x = (0.") < state_to;
  if (has_state)
    why.replace(state_from,
                state_to - state_from,
                ": <density, negative energy, position>");
  std::cout << "Toro 123 without limiter: exit status " << unstable << "\n"
            << why << "kept:" << checkpoints("unstable") << std::endl;
  const auto [resumed, text] =
    run(with("unstable",
             1000,
             toro_123 + resume +
               "subsection Shock capturing\n  set Positivity limiter = "
               "true\nend\n"));
  std::cout << "resumed with the positivity limiter: exit status " << resumed
            << "\n"
            << text;
  std::ifstream stats("unstable/statistics.csv");
  std::string   line, last;
  while (std::getline(stats, line))
    last = line;
  std::cout << "last statistics row: step " << last.substr(0, last.find(','))
            << ", t = " << last.substr(last.find(',') + 1, 4) << std::endl;
}
