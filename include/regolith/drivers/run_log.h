// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/mpi.h>

#include <string>

namespace regolith::drivers
{
  /**
   * Terminal output of a run, on rank 0 only: a set-up banner, progress
   * lines (step, time, dt, % of end time, ETA, DoF·stages/s) about every
   * two seconds (with the number of cells if given, for adaptive meshes), and
   * report lines. In quiet mode only report lines appear.
   */
  class RunLog
  {
  public:
    RunLog(MPI_Comm comm, bool quiet);

    void
    banner(int                dim,
           unsigned int       degree,
           unsigned long long n_cells,
           unsigned long long n_dofs,
           unsigned int       n_ranks,
           unsigned int       n_lanes,
           const std::string &boundaries) const;

    void
    progress(unsigned int       step,
             double             time,
             double             dt,
             double             end_time,
             double             wall_time,
             double             throughput,
             unsigned long long n_cells = 0,
             const std::string &where   = "");

    void
    finish(unsigned int n_steps, double wall_time, double throughput) const;

    /// A line for users, suppressed in quiet mode.
    void
    message(const std::string &text) const;

    /// A line that is always printed (the tests compare these).
    void
    report(const std::string &text) const;

  private:
    bool   root, quiet;
    double last_progress = -1e30;
    /// Simulated time at the start of this run (a resumed run starts late):
    /// the ETA extrapolates the wall time since then.
    double segment_start = -1.;
  };
} // namespace regolith::drivers
