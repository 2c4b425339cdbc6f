// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <regolith/base/exceptions.h>
#include <regolith/drivers/fv_driver.h>
#include <regolith/drivers/run_log.h>
#include <regolith/drivers/run_reports.h>
#include <regolith/fv/grid_output.h>
#include <regolith/postprocess/field_output.h>
#include <regolith/postprocess/statistics_file.h>

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace regolith::drivers
{
  void
  declare_finite_volume_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii;
    prm.enter_subsection("Finite volume");
    prm.declare_entry("Reconstruction limiter",
                      "van Leer",
                      Patterns::Selection(fv::slope_limiter_names()),
                      "Slope limiter of the piecewise-linear reconstruction "
                      "of density, velocity and pressure: none (central "
                      "slopes, not TVD), minmod, van Leer or MC (monotonized "
                      "central).");
    prm.declare_entry("Riemann solver",
                      "HLLC",
                      Patterns::Selection(fv::riemann_solver_names()),
                      "exact: Toro's exact solver (ideal and stiffened gas "
                      "only); HLLC: any EOS; acoustic: the linearized "
                      "(acoustic-impedance) solver, any EOS.");
    prm.declare_entry("Splitting",
                      "Strang",
                      Patterns::Selection("Strang|unsplit"),
                      "Strang: 1D sweeps x-y-z, then z-y-x on the next step "
                      "(the paper's eq. A2), Courant number up to 1; "
                      "unsplit: all directions at once, Courant number up to "
                      "about 0.5. The same in 1D.");
    prm.leave_subsection();
  }


  template <int dim>
  FVDriver<dim>::FVDriver(dealii::ParameterHandler                   &prm,
                          std::shared_ptr<const eos::EquationOfState> eos,
                          MPI_Comm                                    comm)
    : comm(comm)
    , eos(eos)
  {
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    check_input(n_ranks == 1,
                "Driver",
                "'finite volume' is serial: run it on one MPI rank (got " +
                  std::to_string(n_ranks) + ")");
    geometry.parse_parameters(prm);
    check_input(!geometry.axisymmetric,
                "Geometry/Coordinate system",
                "the finite-volume reference solver is Cartesian only; "
                "'axisymmetric' runs need Driver = dg");
    check_input(geometry.boundary_id_regions.empty(),
                "Geometry/Box/Boundary id regions",
                "the finite-volume driver supports only the box's own "
                "boundary ids 0 to 2 dim - 1; leave this empty");
    problem.parse_parameters(prm, eos, geometry);
    settings.parse_parameters(prm);
    prm.enter_subsection("Output");
    line_probe.parse_parameters(prm, "Output", geometry.lower, geometry.upper);
    prm.leave_subsection();

    prm.enter_subsection("Finite volume");
    scheme.limiter = fv::parse_slope_limiter(prm.get("Reconstruction limiter"));
    scheme.riemann = fv::parse_riemann_solver(prm.get("Riemann solver"));
    scheme.strang  = prm.get("Splitting") == "Strang";
    prm.leave_subsection();
    // Fails here, before any output, if the exact solver cannot serve the EOS.
    const fv::RiemannSolver check(scheme.riemann, eos);

    check_input(!settings.wants("errors") || problem.solution->is_exact(),
                "Output/Report",
                "'errors' needs an initial condition with an exact solution");
  }


  template <int dim>
  RunResult
  FVDriver<dim>::run(const std::string &directory,
                     const unsigned int extra_refinements,
                     const bool         write_files) const
  {
    using namespace dealii;
    Timer  wall_timer;
    RunLog log(comm, settings.quiet);

    const fv::CartesianGrid<dim> grid(geometry, extra_refinements);
    fv::FiniteVolumeSolver<dim>  solver(grid, eos, problem, scheme);
    solver.set_initial_state(*problem.solution);

    RunResult result;
    result.n_cells     = grid.n_active_cells();
    result.n_dofs      = result.n_cells * (dim + 2);
    result.n_rk_stages = 1;
    {
      std::string cells;
      for (unsigned int d = 0; d < dim; ++d)
        cells += (d ? " x " : "") + std::to_string(grid.n_cells[d]);
      log.message("regolith FV: " + std::to_string(dim) + "D, " + cells +
                  " cells, MUSCL-Hancock, " +
                  (scheme.strang ? "Strang splitting" : "unsplit") +
                  ", serial");
      log.message("  boundaries: " + problem.describe_boundaries());
    }

    std::unique_ptr<fv::GridOutput<dim>>              output;
    std::unique_ptr<postprocess::FieldOutput<dim>>    fields;
    std::unique_ptr<postprocess::StatisticsFile<dim>> statistics;
    if (write_files)
      {
        std::filesystem::create_directories(directory);
        if (settings.write_fields || line_probe.enabled())
          output = std::make_unique<fv::GridOutput<dim>>(grid);
        if (settings.write_fields)
          fields =
            std::make_unique<postprocess::FieldOutput<dim>>(directory, eos);
        statistics = std::make_unique<postprocess::StatisticsFile<dim>>(
          directory + "/statistics.csv",
          comm);
      }

    std::vector<std::string> statistics_lines;
    unsigned int             n_outputs = 0;
    auto                     write_outputs = [&](const double                      t,
                             const dg::SolutionIntegrals<dim> &s) {
      if (output)
        output->update(solver);
      if (fields)
        fields->write(output->mapping(),
                      output->dof_handler(),
                      output->vector(),
                      t);
      if (output && line_probe.enabled())
        {
          std::ostringstream name;
          name << directory << "/line_probe_" << std::setw(4)
               << std::setfill('0') << n_outputs << ".csv";
          line_probe.write(output->mapping(),
                           output->dof_handler(),
                           output->vector(),
                           *eos,
                           name.str());
        }
      statistics_lines.push_back(format_statistics(t, s));
      ++n_outputs;
    };

    const dg::SolutionIntegrals<dim> initial_integrals =
      solver.compute_integrals();
    write_outputs(0., initial_integrals);
    if (statistics)
      statistics->write(0, 0., 0., initial_integrals, result.n_cells);

    const double end_time        = settings.end_time;
    const double output_interval = settings.output_interval;
    double       time = 0., dt = 0.;
    unsigned int step  = 0;
    double next_output = output_interval > 0. ? output_interval : end_time;
    Timer  stepping_timer;
    stepping_timer.stop();
    while (time < end_time * (1. - 1e-12) && step < settings.max_steps)
      {
        dg::AdmissibilityReport<dim> admissible;
        dt = solver.compute_time_step(settings.courant, admissible);
        if (!admissible.admissible || dt <= 0.)
          {
            double x[3] = {0., 0., 0.};
            for (unsigned int d = 0; d < dim; ++d)
              x[d] = admissible.position[d];
            char text[512];
            std::snprintf(text,
                          sizeof(text),
                          "Unphysical state after step %u at t = %.9g: "
                          "density = %.6g kg/m^3, specific internal energy "
                          "= %.6g J/kg in the finite-volume cell at x = "
                          "(%.6g, %.6g, %.6g). Lower the Courant number.",
                          step,
                          time,
                          admissible.density,
                          admissible.internal_energy,
                          x[0],
                          x[1],
                          x[2]);
            throw UnphysicalStateError(text);
          }
        dt = std::min({dt, end_time - time, next_output - time});

        stepping_timer.start();
        solver.advance(time, dt);
        stepping_timer.stop();
        time += dt;
        ++step;

        const bool output_now = time >= next_output * (1. - 1e-12);
        if (statistics &&
            (step % settings.statistics_interval == 0 || output_now))
          statistics->write(step,
                            time,
                            dt,
                            solver.compute_integrals(),
                            result.n_cells);
        if (output_now)
          {
            write_outputs(time, solver.compute_integrals());
            next_output = output_interval > 0. ?
                            std::min(end_time, next_output + output_interval) :
                            end_time;
          }
        log.progress(step,
                     time,
                     dt,
                     end_time,
                     wall_timer.wall_time(),
                     result.n_dofs * double(step) /
                       std::max(stepping_timer.wall_time(), 1e-30));
      }
    if (time < end_time * (1. - 1e-12))
      {
        write_outputs(time, solver.compute_integrals());
        log.message("Stopped at the maximum number of steps (" +
                    std::to_string(settings.max_steps) + ").");
      }

    const dg::SolutionIntegrals<dim> final_integrals =
      solver.compute_integrals();
    result.n_steps            = step;
    result.final_time         = time;
    result.time_stepping_time = stepping_timer.wall_time();
    result.throughput =
      result.n_dofs * double(step) / std::max(result.time_stepping_time, 1e-30);
    result.mass_change =
      relative_change(initial_integrals.mass, final_integrals.mass);
    result.energy_change =
      relative_change(initial_integrals.energy, final_integrals.energy);
    result.momentum_change =
      momentum_change(initial_integrals, final_integrals);
    if (problem.solution->is_exact())
      result.errors = solver.compute_errors(*problem.solution, time);
    result.wall_time = wall_timer.wall_time();

    if (write_files)
      write_summary(directory + "/summary.json", result);
    log.finish(result.n_steps, result.wall_time, result.throughput);
    if (!settings.quiet)
      {
        log.message(
          "First-order fallbacks (cell sweeps): " +
          std::to_string(solver.n_first_order_cells) +
          (scheme.riemann == fv::RiemannSolverType::acoustic ?
             ", acoustic-to-HLLC face fallbacks: " +
               std::to_string(solver.get_riemann_solver().n_fallbacks) :
             std::string()));
        log.message("Results in " + directory + "/");
      }
    if (settings.wants("statistics"))
      for (const auto &line : statistics_lines)
        log.report(line);
    return result;
  }


  template <int dim>
  void
  FVDriver<dim>::execute(const std::string &directory,
                         const unsigned int command_line_levels) const
  {
    run_single_or_study(
      [this](const std::string &dir, const unsigned int level) {
        return run(dir, level, true);
      },
      problem.solution->is_exact(),
      directory,
      command_line_levels > 0 ? command_line_levels : settings.study_levels,
      settings,
      comm,
      dim);
  }

  template class FVDriver<1>;
  template class FVDriver<2>;
  template class FVDriver<3>;
} // namespace regolith::drivers
