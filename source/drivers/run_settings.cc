// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/utilities.h>

#include <regolith/base/exceptions.h>
#include <regolith/drivers/run_log.h>
#include <regolith/drivers/run_reports.h>
#include <regolith/drivers/run_settings.h>

#include <cmath>
#include <cstdio>

namespace regolith::drivers
{
  void
  RunSettings::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Time stepping");
    courant          = prm.get_double("Courant number");
    end_time         = prm.get_double("End time");
    max_steps        = prm.get_integer("Maximum number of steps");
    max_step_retries = prm.get_integer("Step retries");
    check_input(courant > 0., "Time stepping/Courant number", "must be > 0");
    check_input(end_time > 0., "Time stepping/End time", "must be > 0");
    prm.leave_subsection();

    prm.enter_subsection("Output");
    output_interval     = prm.get_double("Output interval");
    write_fields        = prm.get_bool("Write fields");
    statistics_interval = prm.get_integer("Statistics interval");
    quiet               = prm.get("Screen output") == "quiet";
    reports = dealii::Utilities::split_string_list(prm.get("Report"), ',');
    prm.leave_subsection();

    prm.enter_subsection("Refinement study");
    study_levels        = prm.get_integer("Number of levels");
    const auto variable = prm.get("Checked variable");
    checked_variable =
      variable == "density" ? 0 : (variable == "velocity" ? 1 : 2);
    const auto norm = prm.get("Checked norm");
    checked_norm    = norm == "L1" ? 0 : (norm == "L2" ? 1 : 2);
    minimum_order   = prm.get_double("Minimum order");
    maximum_order   = prm.get_double("Maximum order");
    error_bound     = prm.get_double("Error bound");
    prm.leave_subsection();
  }


  void
  check_refinement_study(const std::vector<RunResult> &results,
                         const RunSettings            &settings,
                         MPI_Comm                      comm,
                         const int                     dim)
  {
    const unsigned int n      = settings.checked_norm;
    const char        *norm   = n == 0 ? "L1" : (n == 1 ? "L2" : "Linf");
    const RunResult   &fine   = results.back();
    const RunResult   &coarse = results[results.size() - 2];
    const unsigned int v      = settings.checked_variable;
    const char        *name   = postprocess::ErrorNorms::names[v];
    const double       e_fine = fine.errors->values[v][n];
    const double       e_prev = coarse.errors->values[v][n];
    const double       eoc =
      std::log(e_prev / e_fine) /
      std::log(std::pow(double(fine.n_dofs) / coarse.n_dofs, 1. / dim));

    bool   passed = true;
    RunLog log(comm, false);
    char   line[256];
    if (settings.minimum_order > 0. || settings.maximum_order > 0.)
      {
        const bool ok =
          eoc >= settings.minimum_order &&
          (settings.maximum_order <= 0. || eoc <= settings.maximum_order);
        std::snprintf(
          line,
          sizeof(line),
          "check: %s %s EOC on the finest level %.2f in "
          "[%.2f, %s]: %s",
          name,
          norm,
          eoc,
          settings.minimum_order,
          settings.maximum_order > 0. ?
            std::to_string(settings.maximum_order).substr(0, 4).c_str() :
            "inf",
          ok ? "yes" : "no");
        log.report(line);
        passed = passed && ok;
      }
    if (settings.error_bound > 0.)
      {
        const bool ok = e_fine <= settings.error_bound;
        std::snprintf(line,
                      sizeof(line),
                      "check: %s %s error on the finest level %.5e <= "
                      "%.5e: %s",
                      name,
                      norm,
                      e_fine,
                      settings.error_bound,
                      ok ? "yes" : "no");
        log.report(line);
        passed = passed && ok;
      }
    if (!passed)
      throw CheckFailed("refinement study: a check failed (see above)");
  }


  void
  print_run_report(const RunResult   &result,
                   const RunSettings &settings,
                   MPI_Comm           comm,
                   const int          dim)
  {
    RunLog log(comm, settings.quiet);
    if (settings.wants("conservation"))
      for (const auto &line : format_conservation(result, dim))
        log.report(line);
    if (settings.wants("errors") && result.errors)
      for (const auto &line : format_errors(*result.errors))
        log.report(line);
  }


  void
  run_single_or_study(
    const std::function<RunResult(const std::string &, unsigned int)> &run,
    const bool         has_exact_solution,
    const std::string &directory,
    const unsigned int levels,
    const RunSettings &settings,
    MPI_Comm           comm,
    const int          dim)
  {
    if (levels < 2)
      {
        print_run_report(run(directory, 0), settings, comm, dim);
        return;
      }
    check_input(has_exact_solution,
                "Refinement study/Number of levels",
                "a refinement study needs an initial condition with an exact "
                "solution (isentropic vortex, a Riemann problem in an ideal "
                "or stiffened gas, or expressions with Is exact solution = "
                "true)");
    std::vector<RunResult> results;
    for (unsigned int level = 0; level < levels; ++level)
      {
        results.push_back(
          run(directory + "/level_" + std::to_string(level), level));
        print_run_report(results.back(), settings, comm, dim);
      }
    write_convergence_table(results, directory, comm, settings.quiet, dim);
    check_refinement_study(results, settings, comm, dim);
  }
} // namespace regolith::drivers
