// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// An adaptive run killed with SIGKILL and resumed continues bit for bit
// (issue 11). The 2D Sedov blast on an adaptive mesh of checkpoint_03 (317
// steps, an adaptation every 5 steps), with a checkpoint every 4 steps,
// runs, on 1 and on 2 ranks, once uninterrupted; then it is started, killed
// (the whole process group) as soon as the checkpoint of step 100 and then
// that of step 200 exist, so that the kill lands while later steps run or a
// checkpoint is being written, resumed each time from the newest complete
// checkpoint, and let finish. Its statistics and line probes must equal the
// uninterrupted run's.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
  namespace fs = std::filesystem;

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
  set Interval = 4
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
  executable()
  {
    for (fs::path p = fs::current_path(); !p.empty() && p != p.root_path();
         p          = p.parent_path())
      if (fs::is_regular_file(p / "regolith"))
        return (p / "regolith").string();
    return "regolith";
  }

  std::string
  contents(const std::string &file_name)
  {
    std::ifstream      in(file_name, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return in ? text.str() : "<missing " + file_name + ">";
  }

  /// Starts regolith on @p ranks ranks in its own process group.
  pid_t
  start(const unsigned int ranks, const std::string &directory, bool resume)
  {
    const std::string exe = executable();
    const pid_t       pid = fork();
    if (pid == 0)
      {
        setpgid(0, 0);
        const int null = ::open("/dev/null", O_WRONLY);
        dup2(null, 1);
        if (!std::getenv("CHECKPOINT_04_VERBOSE"))
          dup2(null, 2);
        std::vector<std::string> args;
        if (ranks > 1)
          args = {"mpirun", "-np", std::to_string(ranks)};
        args.insert(args.end(),
                    {exe,
                     "case.prm",
                     "--set",
                     "Output/Output directory=" + directory,
                     "--set",
                     std::string("Checkpointing/Resume=") +
                       (resume ? "true" : "false")});
        std::vector<char *> argv;
        for (auto &a : args)
          argv.push_back(a.data());
        argv.push_back(nullptr);
        execvp(argv[0], argv.data());
        _exit(127);
      }
    setpgid(pid, pid);
    return pid;
  }

  int
  wait_for(const pid_t pid)
  {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  /// All processes below @p root (from /proc), deepest last.
  std::vector<pid_t>
  descendants(const pid_t root)
  {
    std::vector<pid_t> found = {root};
    for (bool more = true; more;)
      {
        more = false;
        std::error_code error;
        for (fs::directory_iterator entry_it("/proc", error), end;
             !error && entry_it != end;
             entry_it.increment(error))
          {
            const auto       &entry = *entry_it;
            const std::string name  = entry.path().filename().string();
            if (name.find_first_not_of("0123456789") != std::string::npos)
              continue;
            std::ifstream stat(entry.path() / "stat");
            std::string   line;
            std::getline(stat, line);
            const auto close = line.rfind(')');
            if (close == std::string::npos)
              continue;
            std::istringstream rest(line.substr(close + 2));
            char               state;
            pid_t              parent = 0;
            rest >> state >> parent;
            const pid_t child = std::stoi(name);
            if (std::find(found.begin(), found.end(), parent) != found.end() &&
                std::find(found.begin(), found.end(), child) == found.end())
              {
                found.push_back(child);
                more = true;
              }
          }
      }
    found.erase(found.begin());
    return found;
  }

  /// Runs until the checkpoint of @p step exists, then kills the job.
  bool
  run_and_kill(const unsigned int ranks,
               const std::string &directory,
               const bool         resume,
               const unsigned int step)
  {
    char name[64];
    std::snprintf(name, sizeof(name), "/checkpoints/checkpoint_%08u", step);
    const pid_t pid = start(ranks, directory, resume);
    const auto  t0  = std::chrono::steady_clock::now();
    while (!fs::exists(directory + name))
      {
        int status = 0;
        if (waitpid(pid, &status, WNOHANG) == pid)
          return false; // finished before the kill
        if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(120))
          break;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    // Like a batch system ending a job: SIGKILL to every process of it at
    // once (mpirun starts its ranks outside its process group).
    for (const pid_t p : descendants(pid))
      kill(p, SIGKILL);
    kill(-pid, SIGKILL);
    wait_for(pid);
    // MPI ranks may outlive a killed mpirun for a moment, holding the
    // output directory's lock: wait until it is free.
    const std::string lock = directory + "/.regolith.lock";
    for (unsigned int i = 0; i < 60000 && fs::exists(lock); ++i)
      {
        const int fd = ::open(lock.c_str(), O_RDWR);
        if (fd < 0)
          break;
        const bool free = flock(fd, LOCK_EX | LOCK_NB) == 0;
        ::close(fd);
        if (free)
          break;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    return true;
  }
} // namespace


int
main()
{
  std::ofstream("case.prm") << case_text;
  for (const unsigned int ranks : {1u, 2u})
    {
      const std::string straight  = "straight_" + std::to_string(ranks);
      const std::string directory = "killed_" + std::to_string(ranks);
      fs::remove_all(straight);
      wait_for(start(ranks, straight, false));
      fs::remove_all(directory);
      bool killed      = run_and_kill(ranks, directory, false, 100);
      killed           = run_and_kill(ranks, directory, true, 200) && killed;
      const int status = wait_for(start(ranks, directory, true));

      bool same = contents(straight + "/statistics.csv") ==
                  contents(directory + "/statistics.csv");
      unsigned int n_files = 1;
      for (const auto &entry : fs::directory_iterator(straight))
        {
          const std::string name = entry.path().filename().string();
          if (name.rfind("line_probe_", 0) == 0)
            {
              same = same && contents(straight + "/" + name) ==
                               contents(directory + "/" + name);
              ++n_files;
            }
        }
      std::cout << ranks << " rank" << (ranks > 1 ? "s" : "")
                << ": killed twice: " << (killed ? "yes" : "no")
                << ", final exit status " << status
                << ", statistics and line probes identical to the "
                   "uninterrupted run ("
                << n_files << " files): " << (same ? "yes" : "no") << std::endl;
    }
}
