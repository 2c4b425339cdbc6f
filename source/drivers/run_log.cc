// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/drivers/run_log.h>

#include <cstdio>
#include <iostream>

namespace regolith::drivers
{
  RunLog::RunLog(MPI_Comm comm, const bool quiet)
    : root(dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    , quiet(quiet)
  {}


  void
  RunLog::banner(const int                dim,
                 const unsigned int       degree,
                 const unsigned long long n_cells,
                 const unsigned long long n_dofs,
                 const unsigned int       n_ranks,
                 const unsigned int       n_lanes,
                 const std::string       &boundaries) const
  {
    if (!root || quiet)
      return;
    std::printf("regolith DG: %dD, degree %u, %llu cells, %llu DoFs, %u MPI "
                "rank(s), SIMD width %u double(s)\n",
                dim,
                degree,
                n_cells,
                n_dofs,
                n_ranks,
                n_lanes);
    std::printf("  boundaries: %s\n", boundaries.c_str());
    std::fflush(stdout);
  }


  void
  RunLog::progress(const unsigned int       step,
                   const double             time,
                   const double             dt,
                   const double             end_time,
                   const double             wall_time,
                   const double             throughput,
                   const unsigned long long n_cells,
                   const std::string       &where)
  {
    if (!root || quiet)
      return;
    // The first report is of the run's (or resumed run's) first step.
    if (segment_start < 0.)
      segment_start = time - dt;
    const bool last = time >= end_time * (1. - 1e-12);
    if (wall_time - last_progress < 2. && step > 1 && !last)
      return;
    last_progress        = wall_time;
    const double percent = 100. * time / end_time;
    const double run     = time - segment_start;
    const double eta     = run > 0. ? wall_time * (end_time - time) / run : 0.;
    std::printf("step %7u  t = %.6e (%5.1f%%)  dt = %.3e  wall %7.1f s  ETA "
                "%7.1f s  %.3e DoF*stages/s",
                step,
                time,
                percent,
                dt,
                wall_time,
                eta,
                throughput);
    if (n_cells > 0)
      std::printf("  %llu cells", n_cells);
    std::printf("%s\n", where.c_str());
    std::fflush(stdout);
  }


  void
  RunLog::finish(const unsigned int n_steps,
                 const double       wall_time,
                 const double       throughput) const
  {
    if (!root || quiet)
      return;
    std::printf("Done: %u steps in %.2f s, %.3e DoF*stages/s in the RK "
                "stages\n",
                n_steps,
                wall_time,
                throughput);
    std::fflush(stdout);
  }


  void
  RunLog::message(const std::string &text) const
  {
    if (root && !quiet)
      std::cout << text << std::endl;
  }


  void
  RunLog::report(const std::string &text) const
  {
    if (root)
      std::cout << text << std::endl;
  }
} // namespace regolith::drivers
