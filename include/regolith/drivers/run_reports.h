// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/mpi.h>

#include <regolith/dg/dg_operator.h>
#include <regolith/drivers/dg_driver.h>

#include <string>
#include <vector>

namespace regolith::drivers
{
  /// |b - a| / |a| (|b - a| if a = 0).
  double
  relative_change(double a, double b);

  /// |P_end - P_0| / sqrt(2 M_0 E_0): sqrt(2 M E) bounds |P| for any state.
  template <int dim>
  double
  momentum_change(const dg::SolutionIntegrals<dim> &initial,
                  const dg::SolutionIntegrals<dim> &final);

  /// "t=..., mass=..., ..." with 6 significant digits.
  template <int dim>
  std::string
  format_statistics(double time, const dg::SolutionIntegrals<dim> &s);

  /// Collective: says where and when the first inadmissible state is.
  template <int dim>
  std::string
  describe_inadmissible_state(const dg::AdmissibilityReport<dim> &report,
                              MPI_Comm                            comm,
                              unsigned int                        step,
                              double                              time,
                              const std::vector<std::string>     &names = {});

  std::vector<std::string>
  format_conservation(const RunResult &result, int dim);

  std::vector<std::string>
  format_errors(const postprocess::ErrorNorms &errors);

  /// summary.json: sizes, steps, timings, throughput, conservation, errors.
  void
  write_summary(const std::string &file_name, const RunResult &result);

  /**
   * Prints and writes (convergence.csv) L1, L2, Linf errors with the
   * experimental order of convergence between levels, EOC =
   * log(e_{l-1}/e_l) / log(h_{l-1}/h_l) with h ~ DoFs^{-1/dim}.
   * Wall times go to the CSV and, unless quiet, to the screen.
   */
  void
  write_convergence_table(const std::vector<RunResult> &results,
                          const std::string            &directory,
                          MPI_Comm                      comm,
                          bool                          quiet,
                          int                           dim);
} // namespace regolith::drivers
