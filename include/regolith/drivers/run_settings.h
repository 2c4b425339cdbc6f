// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <regolith/drivers/run_result.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

namespace regolith::drivers
{
  /**
   * The run controls every flow driver shares, read from the entries that
   * DGDriver::declare_parameters() declares: Time stepping (Courant number,
   * End time, Maximum number of steps), Output (Output interval, Write
   * fields, Statistics interval, Screen output, Report) and Refinement
   * study. Written for the finite-volume driver; the DG driver could use it
   * too.
   */
  struct RunSettings
  {
    /// Reads the entries; the caller stands at the top level.
    void
    parse_parameters(dealii::ParameterHandler &prm);

    bool
    wants(const std::string &report) const
    {
      return std::find(reports.begin(), reports.end(), report) != reports.end();
    }

    double                   courant = 0., end_time = 0.;
    unsigned int             max_steps           = 0;
    unsigned int             max_step_retries    = 0;
    double                   output_interval     = 0.;
    bool                     write_fields        = true;
    unsigned int             statistics_interval = 10;
    bool                     quiet               = false;
    std::vector<std::string> reports;
    unsigned int             study_levels = 0;
    /// 0: density, 1: velocity, 2: pressure.
    unsigned int checked_variable = 0;
    /// 0: L1, 1: L2, 2: Linf.
    unsigned int checked_norm  = 1;
    double       minimum_order = 0., maximum_order = 0., error_bound = 0.;
  };


  /**
   * The checks of subsection Refinement study on the finest two levels of
   * @p results (the error of the checked variable in the checked norm):
   * prints one "check: ..." line per requested check and
   * throws CheckFailed if one fails.
   */
  void
  check_refinement_study(const std::vector<RunResult> &results,
                         const RunSettings            &settings,
                         MPI_Comm                      comm,
                         int                           dim);


  /// Prints the conservation and error reports that Output/Report asks for.
  void
  print_run_report(const RunResult   &result,
                   const RunSettings &settings,
                   MPI_Comm           comm,
                   int                dim);


  /**
   * What every flow driver's execute() does: one run of @p run, or, with
   * @p levels >= 2 (from the command line or Refinement study), a study at
   * successive refinements in level_N/ with the convergence table and the
   * requested checks. @p run(directory, extra_refinements) runs one case.
   */
  void
  run_single_or_study(
    const std::function<RunResult(const std::string &, unsigned int)> &run,
    bool               has_exact_solution,
    const std::string &directory,
    unsigned int       levels,
    const RunSettings &settings,
    MPI_Comm           comm,
    int                dim);
} // namespace regolith::drivers
