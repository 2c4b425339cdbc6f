// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/number_types.h>
#include <regolith/drivers/run_log.h>
#include <regolith/drivers/run_reports.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace regolith::drivers
{
  namespace
  {
    std::string
    format(const char *fmt, const double value)
    {
      char buffer[64];
      std::snprintf(buffer, sizeof(buffer), fmt, value);
      return buffer;
    }

    std::string
    g6(const double value)
    {
      return format("%.6g", value);
    }
  } // namespace


  double
  relative_change(const double a, const double b)
  {
    return a != 0. ? std::abs(b - a) / std::abs(a) : std::abs(b - a);
  }


  template <int dim>
  double
  momentum_change(const dg::SolutionIntegrals<dim> &initial,
                  const dg::SolutionIntegrals<dim> &final)
  {
    double change = 0.;
    for (unsigned int d = 0; d < dim; ++d)
      change += std::pow(final.momentum[d] - initial.momentum[d], 2);
    const double scale =
      std::sqrt(2. * std::abs(initial.mass * initial.energy));
    return std::sqrt(change) / (scale > 0. ? scale : 1.);
  }


  template <int dim>
  std::string
  format_statistics(const double time, const dg::SolutionIntegrals<dim> &s)
  {
    std::string line = "t=" + g6(time) + " mass=" + g6(s.mass);
    const char *axes = "xyz";
    for (unsigned int d = 0; d < dim; ++d)
      line +=
        std::string(" momentum_") + axes[d] + "=" +
        g6(std::abs(s.momentum[d]) < 1e-12 * std::abs(s.mass) ? 0. :
                                                                s.momentum[d]);
    line += " energy=" + g6(s.energy) + " min_density=" + g6(s.min_density) +
            " max_density=" + g6(s.max_density) +
            " min_pressure=" + g6(s.min_pressure) +
            " max_pressure=" + g6(s.max_pressure);
    return line;
  }


  template <int dim>
  std::string
  describe_inadmissible_state(const dg::AdmissibilityReport<dim> &report,
                              MPI_Comm                            comm,
                              const unsigned int                  step,
                              const double                        time,
                              const std::vector<std::string>     &names)
  {
    // The lowest rank that saw a bad state tells the others.
    const unsigned int me = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned int reporter =
      dealii::Utilities::MPI::min(report.admissible ?
                                    dealii::numbers::invalid_unsigned_int :
                                    me,
                                  comm);
    double data[5] = {report.density, report.internal_energy, 0., 0., 0.};
    for (unsigned int d = 0; d < dim; ++d)
      data[2 + d] = report.position[d];
    if (reporter != dealii::numbers::invalid_unsigned_int)
      MPI_Bcast(data, 5, MPI_DOUBLE, reporter, comm);
    // A system with more than (rho, rho u, rho E): all its components.
    std::string components;
    if (names.size() > dim + 2 &&
        reporter != dealii::numbers::invalid_unsigned_int)
      {
        std::vector<double> state(names.size(), 0.);
        if (me == reporter && report.state.size() == names.size())
          state = report.state;
        MPI_Bcast(state.data(), state.size(), MPI_DOUBLE, reporter, comm);
        components = " Components there:";
        for (unsigned int c = 0; c < names.size(); ++c)
          components += (c ? ", " : " ") + names[c] + " = " + g6(state[c]);
        components += ".";
      }
    char text[512];
    if (step == 0)
      {
        std::snprintf(text,
                      sizeof(text),
                      "density = %.6g kg/m^3, specific internal energy = "
                      "%.6g J/kg at x = (%.6g, %.6g, %.6g), a quadrature "
                      "point of the discrete state.",
                      data[0],
                      data[1],
                      data[2],
                      data[3],
                      data[4]);
        return text + components;
      }
    std::snprintf(text,
                  sizeof(text),
                  "Unphysical state after step %u at t = %.9g: density = "
                  "%.6g kg/m^3, specific internal energy = %.6g J/kg at "
                  "x = (%.6g, %.6g, %.6g). The last good state (before "
                  "this step) was written to the output directory.",
                  step,
                  time,
                  data[0],
                  data[1],
                  data[2],
                  data[3],
                  data[4]);
    return text + components;
  }


  std::vector<std::string>
  format_conservation(const RunResult &r, const int /*dim*/)
  {
    auto yes = [](const double change) {
      return change <= 1e-12 ? "yes" : "no";
    };
    // The change alone is no check where walls push or waves leave: the
    // balance (the change minus what the boundary fluxes moved, and for
    // the energy minus what the energy ceilings removed) is.
    const auto line =
      [&](const char *name, const double change, const double balance) {
        // (The FV driver keeps no boundary fluxes: its runs are periodic.)
        if (r.boundary_fluxes.empty())
          return "relative " + std::string(name) + " change " +
                 format("%.1e", change) + ", below 1e-12: " + yes(change);
        return std::string(name) + ": relative change " +
               format("%.1e", change) + ", balance with the boundary fluxes " +
               format("%.1e", balance) + ", below 1e-12: " + yes(balance);
      };
    return {line("mass", r.mass_change, r.mass_balance),
            line("momentum", r.momentum_change, r.momentum_balance),
            line("energy", r.energy_change, r.energy_balance)};
  }


  std::vector<std::string>
  format_errors(const postprocess::ErrorNorms &errors)
  {
    std::vector<std::string> lines;
    for (unsigned int v = 0; v < postprocess::ErrorNorms::n_variables; ++v)
      lines.push_back(std::string(postprocess::ErrorNorms::names[v]) +
                      " error: L1 " + g6(errors.values[v][0]) + " L2 " +
                      g6(errors.values[v][1]) + " Linf " +
                      g6(errors.values[v][2]));
    return lines;
  }


  void
  write_summary(const std::string &file_name, const RunResult &r)
  {
    std::ofstream out(file_name);
    out.precision(10);
    out << "{\n"
        << "  \"n_cells\": " << r.n_cells << ",\n"
        << "  \"n_dofs\": " << r.n_dofs << ",\n"
        << "  \"n_steps\": " << r.n_steps << ",\n"
        << "  \"n_rk_stages\": " << r.n_rk_stages << ",\n"
        << "  \"n_step_retries\": " << r.n_step_retries << ",\n"
        << "  \"n_repaired_means\": " << r.n_repaired_means << ",\n"
        << "  \"removed_energy\": " << r.removed_energy << ",\n"
        << "  \"deposited_energy\": " << r.deposited_energy << ",\n"
        << "  \"simd_lanes\": " << n_simd_lanes << ",\n"
        << "  \"final_time\": " << r.final_time << ",\n"
        << "  \"wall_time\": " << r.wall_time << ",\n"
        << "  \"time_stepping_time\": " << r.time_stepping_time << ",\n"
        << "  \"throughput\": " << r.throughput << ",\n"
        << "  \"mass_change\": " << r.mass_change << ",\n"
        << "  \"momentum_change\": " << r.momentum_change << ",\n"
        << "  \"energy_change\": " << r.energy_change << ",\n"
        << "  \"mass_balance\": " << r.mass_balance << ",\n"
        << "  \"momentum_balance\": " << r.momentum_balance << ",\n"
        << "  \"energy_balance\": " << r.energy_balance;
    if (r.errors)
      {
        out << ",\n  \"errors\": {";
        for (unsigned int v = 0; v < postprocess::ErrorNorms::n_variables; ++v)
          out << (v ? ", " : "") << "\"" << postprocess::ErrorNorms::names[v]
              << "\": {\"L1\": " << r.errors->values[v][0]
              << ", \"L2\": " << r.errors->values[v][1]
              << ", \"Linf\": " << r.errors->values[v][2] << "}";
        out << "}";
      }
    out << "\n}\n";
  }


  void
  write_convergence_table(const std::vector<RunResult> &results,
                          const std::string            &directory,
                          MPI_Comm                      comm,
                          const bool                    quiet,
                          const int                     dim)
  {
    if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    const char *norm_names[3] = {"L1", "L2", "Linf"};
    auto        eoc =
      [&](const unsigned int l, const unsigned int v, const unsigned int n) {
        const double ratio_h =
          std::pow(double(results[l].n_dofs) / results[l - 1].n_dofs, 1. / dim);
        return std::log(results[l - 1].errors->values[v][n] /
                        results[l].errors->values[v][n]) /
               std::log(ratio_h);
      };

    double round_off_scale = 0.;
    for (const auto &variable : results[0].errors->values)
      for (const double value : variable)
        round_off_scale = std::max(round_off_scale, value);

    std::ofstream csv(directory + "/convergence.csv");
    csv << "level,cells,dofs";
    for (unsigned int v = 0; v < postprocess::ErrorNorms::n_variables; ++v)
      for (unsigned int n = 0; n < 3; ++n)
        csv << ',' << postprocess::ErrorNorms::names[v] << '_' << norm_names[n]
            << ',' << postprocess::ErrorNorms::names[v] << '_' << norm_names[n]
            << "_eoc";
    csv << ",wall_time\n";
    csv.precision(10);

    std::printf("\nConvergence at t = %.6g (EOC: experimental order of "
                "convergence)\n",
                results.back().final_time);
    std::printf("%5s %9s %10s | %11s %5s %11s %5s %11s %5s | %11s %5s | %11s "
                "%5s%s\n",
                "level",
                "cells",
                "DoFs",
                "rho L1",
                "EOC",
                "rho L2",
                "EOC",
                "rho Linf",
                "EOC",
                "u L2",
                "EOC",
                "p L2",
                "EOC",
                quiet ? "" : " |  wall (s)");
    for (unsigned int l = 0; l < results.size(); ++l)
      {
        const auto &e = results[l].errors->values;
        csv << l << ',' << results[l].n_cells << ',' << results[l].n_dofs;
        for (unsigned int v = 0; v < postprocess::ErrorNorms::n_variables; ++v)
          for (unsigned int n = 0; n < 3; ++n)
            {
              csv << ',' << e[v][n] << ',';
              if (l > 0)
                csv << eoc(l, v, n);
            }
        csv << ',' << results[l].wall_time << '\n';

        // An EOC of errors at round-off level is noise: leave it out.
        auto rate = [&](const unsigned int v, const unsigned int n) {
          const bool resolved = e[v][n] > 1e-11 * round_off_scale;
          return l > 0 && resolved ? format("%5.2f", eoc(l, v, n)) :
                                     std::string("    -");
        };
        std::printf("%5u %9llu %10llu | %11.5e %s %11.5e %s %11.5e %s | "
                    "%11.5e %s | %11.5e %s",
                    l,
                    results[l].n_cells,
                    results[l].n_dofs,
                    e[0][0],
                    rate(0, 0).c_str(),
                    e[0][1],
                    rate(0, 1).c_str(),
                    e[0][2],
                    rate(0, 2).c_str(),
                    e[1][1],
                    rate(1, 1).c_str(),
                    e[2][1],
                    rate(2, 1).c_str());
        if (!quiet)
          std::printf(" | %9.2f", results[l].wall_time);
        std::printf("\n");
      }
    std::printf("Table written to %s/convergence.csv\n",
                quiet ? "<output directory>" : directory.c_str());
    std::fflush(stdout);
  }

  template double
  momentum_change(const dg::SolutionIntegrals<1> &,
                  const dg::SolutionIntegrals<1> &);
  template double
  momentum_change(const dg::SolutionIntegrals<2> &,
                  const dg::SolutionIntegrals<2> &);
  template double
  momentum_change(const dg::SolutionIntegrals<3> &,
                  const dg::SolutionIntegrals<3> &);
  template std::string
  format_statistics(double, const dg::SolutionIntegrals<1> &);
  template std::string
  format_statistics(double, const dg::SolutionIntegrals<2> &);
  template std::string
  format_statistics(double, const dg::SolutionIntegrals<3> &);
  template std::string
  describe_inadmissible_state(const dg::AdmissibilityReport<1> &,
                              MPI_Comm,
                              unsigned int,
                              double,
                              const std::vector<std::string> &);
  template std::string
  describe_inadmissible_state(const dg::AdmissibilityReport<2> &,
                              MPI_Comm,
                              unsigned int,
                              double,
                              const std::vector<std::string> &);
  template std::string
  describe_inadmissible_state(const dg::AdmissibilityReport<3> &,
                              MPI_Comm,
                              unsigned int,
                              double,
                              const std::vector<std::string> &);
} // namespace regolith::drivers
