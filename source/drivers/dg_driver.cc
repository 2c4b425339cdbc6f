// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>

#include <regolith/adaptivity/mesh_adaptation.h>
#include <regolith/base/exceptions.h>
#include <regolith/dg/dof_numbering.h>
#include <regolith/drivers/dg_driver.h>
#include <regolith/drivers/run_log.h>
#include <regolith/drivers/run_reports.h>
#include <regolith/drivers/run_settings.h>
#include <regolith/postprocess/field_output.h>
#include <regolith/postprocess/statistics_file.h>
#include <regolith/problem/initial_state_check.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace regolith::drivers
{
  namespace
  {
    /// "  dt from (x, y): c = ..., |u| = ..." for the progress line.
    template <int dim>
    std::string
    fastest_point_text(const dg::AdmissibilityReport<dim> &report)
    {
      std::ostringstream text;
      text << "  dt from (" << std::setprecision(4);
      for (unsigned int d = 0; d < dim; ++d)
        text << (d ? ", " : "") << report.fastest_position[d];
      text << "): c " << std::setprecision(3) << report.fastest_sound_speed
           << ", |u| " << report.fastest_flow_speed;
      return text.str();
    }
  } // namespace


  template <int dim>
  void
  DGDriver<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii;
    mesh::BoxGeometry<dim>::declare_parameters(prm);
    problem::FlowProblem<dim>::declare_parameters(prm);

    prm.enter_subsection("Discretization");
    prm.declare_entry("Polynomial degree",
                      "2",
                      Patterns::Integer(0, REGOLITH_MAX_DEGREE),
                      "Degree k of the FE_DGQ space, 0 to " +
                        std::to_string(REGOLITH_MAX_DEGREE) +
                        " (0 is the first-order finite-volume limit).");
    prm.declare_entry("Numerical flux",
                      "HLLC",
                      Patterns::Selection(physics::numerical_flux_names()),
                      "Flux on cell faces; both use the EOS's sound speed.");
    prm.declare_entry(
      "Cell-centric stages",
      "false",
      Patterns::Bool(),
      "true: with the low-storage schemes on 2D/3D meshes without hanging "
      "faces, "
      "compute each Runge-Kutta stage in one pass over the cells (each "
      "interior face integrated from both sides; inverse mass matrix and "
      "vector updates per cell): half the memory traffic, more arithmetic "
      "(slower on the benchmarks of doc/performance.md). false, or a mesh "
      "with hanging faces: the face-centric loop, then the inverse mass "
      "and the updates. The results agree to round-off.");
    prm.leave_subsection();

    dg::LimiterSettings::declare_parameters(prm);

    prm.enter_subsection("Time stepping");
    prm.declare_entry("Scheme",
                      "low storage RK54",
                      Patterns::Selection(dg::time_stepping_scheme_names()),
                      "Explicit Runge-Kutta scheme.");
    prm.declare_entry("Courant number",
                      "0.4",
                      Patterns::Double(0.),
                      "C in dt = C / ((2k + 1) max sum_d (|u_d| + c)/h_d), "
                      "> 0; about 1 is the stability limit of SSP RK3.");
    prm.declare_entry("End time",
                      "1",
                      Patterns::Double(0.),
                      "Final time in s, > 0.");
    prm.declare_entry("Maximum number of steps",
                      "1000000000",
                      Patterns::Integer(1),
                      "The run stops after this many steps (>= 1).");
    prm.declare_entry(
      "Step retries",
      "4",
      Patterns::Integer(0, 20),
      "When a step ends in an inadmissible state, it is repeated from its "
      "start with half the step size, at most this many times (0 to 20), "
      "before the run stops as unphysical. The step size is set from the "
      "wave speeds at the step's start; the positivity condition of Zhang & "
      "Shu holds for each stage with that stage's speeds, which a fast "
      "transient can raise within one step.");
    prm.leave_subsection();

    prm.enter_subsection("Output");
    prm.declare_entry("Output directory",
                      "output",
                      Patterns::DirectoryName(),
                      "Directory for all results; created if missing.");
    prm.declare_entry("Output interval",
                      "0",
                      Patterns::Double(0.),
                      "Time between field outputs and line probes in s; 0 "
                      "writes only the initial and the final state.");
    prm.declare_entry("Write fields",
                      "true",
                      Patterns::Bool(),
                      "Write the fields (in the Field format) at the output "
                      "times.");
    postprocess::FieldOutput<dim>::declare_parameters(prm);
    prm.declare_entry("Statistics interval",
                      "10",
                      Patterns::Integer(1),
                      "Steps between rows of statistics.csv (>= 1).");
    prm.declare_entry("Screen output",
                      "normal",
                      Patterns::Selection("normal|quiet"),
                      "normal: set-up summary and progress lines; quiet: only "
                      "the reports below (used by the tests).");
    prm.declare_entry("Report",
                      "",
                      Patterns::MultipleSelection(
                        "statistics|conservation|errors"),
                      "Printed at the end, 6 significant digits: statistics "
                      "(integrals and extrema at each field-output time), "
                      "conservation (relative change of mass, momentum, "
                      "energy), errors (norms against the exact solution).");
    postprocess::LineProbe<dim>::declare_parameters(prm);
    prm.leave_subsection();

    prm.enter_subsection("Refinement study");
    prm.declare_entry("Number of levels",
                      "0",
                      Patterns::Integer(0, 12),
                      "If >= 2, run at this many successive global "
                      "refinements and write a convergence table "
                      "(convergence.csv); needs an exact solution. Also set by "
                      "--refinement-study L.");
    prm.declare_entry("Checked variable",
                      "density",
                      Patterns::Selection("density|velocity|pressure"),
                      "Variable whose error the checks below use.");
    prm.declare_entry("Checked norm",
                      "L2",
                      Patterns::Selection("L1|L2|Linf"),
                      "Norm of the error that the checks below use.");
    prm.declare_entry("Minimum order",
                      "0",
                      Patterns::Double(0.),
                      "If > 0, the study fails (exit status 4) unless the "
                      "EOC between the two finest levels is at least this.");
    prm.declare_entry("Maximum order",
                      "0",
                      Patterns::Double(0.),
                      "If > 0, the study fails unless that EOC is at most "
                      "this (a discontinuous solution converges at ~1).");
    prm.declare_entry("Error bound",
                      "0",
                      Patterns::Double(0.),
                      "If > 0, the study fails unless the error on the "
                      "finest level is at most this.");
    prm.leave_subsection();

    io::CheckpointSettings::declare_parameters(prm);
    adaptivity::MeshAdaptation<dim>::declare_parameters(prm);
    problem::MaterialRegions<dim>::declare_parameters(prm);
    postprocess::ImpactDiagnostics<dim>::declare_parameters(prm);
    sources::EnergyDeposition<dim>::declare_parameters(prm);
    sources::SelfGravity<dim>::declare_parameters(prm);
    postprocess::StandoffDiagnostics<dim>::declare_parameters(prm);
  }


  template <int dim>
  DGDriver<dim>::DGDriver(dealii::ParameterHandler                   &prm,
                          std::shared_ptr<const eos::EquationOfState> eos,
                          MPI_Comm                                    comm)
    : comm(comm)
    , eos(eos)
  {
    geometry.parse_parameters(prm);
    problem.parse_parameters(prm, eos, geometry);

    prm.enter_subsection("Discretization");
    degree = prm.get_integer("Polynomial degree");
    flux   = physics::parse_numerical_flux(prm.get("Numerical flux"));
    cell_centric_stages = prm.get_bool("Cell-centric stages");
    prm.leave_subsection();

    limiter.parse_parameters(prm);

    prm.enter_subsection("Time stepping");
    scheme = dg::parse_time_stepping_scheme(prm.get("Scheme"));
    prm.leave_subsection();

    run_settings.parse_parameters(prm);
    prm.enter_subsection("Output");
    line_probe.parse_parameters(prm, "Output", geometry.lower, geometry.upper);
    field_format = postprocess::FieldOutput<dim>::parse_format(prm);
    prm.leave_subsection();
    checkpointing.parse_parameters(prm);
    adaptation.parse_parameters(prm, limiter, geometry, degree);

    // r-z: the axis carries no flux (r = 0), but its ghost must be the
    // mirror state for the limiter and the output to see symmetry.
    if (geometry.axisymmetric && geometry.lower[0] == 0.)
      check_input(problem.boundaries.type(0) ==
                    dg::BoundaryType::reflective_wall,
                  "Boundary conditions/Types",
                  "boundary 0 lies on the axis r = 0 (Geometry/Coordinate "
                  "system = axisymmetric): it must be 'reflective wall' (the "
                  "symmetry condition)");
    check_input(!run_settings.wants("errors") || problem.solution->is_exact(),
                "Output/Report",
                "'errors' needs an initial condition with an exact solution");

    // Several materials: their regions and states replace the Initial
    // conditions; boundaries stay (doc/multimaterial.md).
    regions.parse_parameters(prm, geometry.lower);
    regions.axisymmetric = geometry.axisymmetric;
    impact_diagnostics.parse_parameters(prm,
                                        regions.material_list(),
                                        eos,
                                        geometry.axisymmetric);
    deposition.parse_parameters(prm, regions, geometry.axisymmetric);
    gravity_settings.parse_parameters(prm, geometry.axisymmetric);
    standoff_diagnostics.parse_parameters(prm,
                                          regions,
                                          deposition,
                                          eos,
                                          geometry.axisymmetric);
    if (regions.n_materials() > 0)
      {
        // Solids have their own compiled list (dg::create_dg_operator).
        check_input(dim <= REGOLITH_MAX_MULTIMATERIAL_DIM ||
                      regions.material_list().has_strength(),
                    "Dimension",
                    "multi-material runs of fluids are compiled for 1 to " +
                      std::to_string(REGOLITH_MAX_MULTIMATERIAL_DIM) +
                      " dimensions (REGOLITH_MAX_MULTIMATERIAL_DIM)");
        check_input(degree >= 1 && degree <= REGOLITH_MAX_MULTIMATERIAL_DEGREE,
                    "Discretization/Polynomial degree",
                    "multi-material runs are compiled for degrees 1 to " +
                      std::to_string(REGOLITH_MAX_MULTIMATERIAL_DEGREE));
        check_input(!run_settings.wants("errors"),
                    "Output/Report",
                    "'errors' needs an exact solution; a multi-material run "
                    "has none");
        for (const auto &[id, state] : problem.boundaries.inflow_states)
          check_input(false,
                      "Boundary conditions/Types",
                      "inflow boundaries (id " + std::to_string(id) +
                        ") are not available with several materials; use "
                        "outflow (far field = the initial state)");
        const auto far_field = regions.conserved_state();
        for (auto &[id, state] : problem.boundaries.far_field_states)
          state = far_field;
        adaptation.set_number_of_materials(regions.n_materials());
        if (adaptation.enabled())
          for (const auto &name : adaptation.criterion_names())
            check_input(name != "pressure gradient",
                        "Mesh refinement/Criteria",
                        "'pressure gradient' is not available with several "
                        "materials; use density gradient, interface or shock "
                        "indicator");
      }
    else if (adaptation.enabled())
      for (const auto &name : adaptation.criterion_names())
        check_input(name != "interface",
                    "Mesh refinement/Criteria",
                    "'interface' needs several materials "
                    "(Multi-material/Number of materials = 2 or 3)");
  }


  template <int dim>
  RunResult
  DGDriver<dim>::run(const std::string &directory,
                     const unsigned int extra_refinements,
                     const bool         write_files) const
  {
    using namespace dealii;
    Timer      wall_timer;
    RunLog     log(comm, run_settings.quiet);
    const bool root = Utilities::MPI::this_mpi_process(comm) == 0;

    // Mesh, DG space and operator.
    mesh::BoxGeometry<dim> box = geometry;
    box.global_refinements += extra_refinements;
    // Checkpoints: a resumed run takes its (possibly adapted) mesh, solution
    // and run state from the newest complete checkpoint, checked here
    // against this run before anything is written.
    io::Checkpointer<dim> checkpoints(checkpointing,
                                      directory,
                                      box,
                                      problem.periodic,
                                      degree,
                                      comm,
                                      write_files,
                                      n_components());
    MappingQ1<dim>        mapping;
    FESystem<dim>         fe(FE_DGQ<dim>(degree), n_components());
    std::unique_ptr<parallel::TriangulationBase<dim>> tria;
    DoFHandler<dim>                                   dof_handler;

    // The mesh and solution of a checkpoint: its refinement of the coarse
    // mesh, the DoFs, and the solution, given the partition the run had
    // (adaptivity::repartition_with_transfer()).
    const auto load_checkpoint = [&](const io::Checkpointer<dim> &from,
                                     dg::VectorType              &loaded) {
      auto loaded_tria = from.create_triangulation(adaptation.enabled());
      dof_handler.reinit(*loaded_tria);
      dg::distribute_dofs(dof_handler, fe);
      loaded.reinit(dof_handler.locally_owned_dofs(),
                    DoFTools::extract_locally_relevant_dofs(dof_handler),
                    comm);
      from.read_solution(dof_handler, loaded);
      adaptivity::repartition_with_transfer(*loaded_tria, dof_handler, loaded);
      return loaded_tria;
    };
    dg::VectorType resumed_solution;
    if (checkpoints.resuming())
      tria = load_checkpoint(checkpoints, resumed_solution);
    else
      {
        tria = box.create_triangulation(comm,
                                        problem.periodic,
                                        adaptation.enabled());
        dof_handler.reinit(*tria);
        dg::distribute_dofs(dof_handler, fe);
      }

    dg::OperatorSettings<dim> settings;
    settings.eos          = eos;
    settings.materials    = regions.material_list();
    settings.flux         = flux;
    settings.boundaries   = problem.boundaries;
    settings.limiter      = limiter;
    settings.axisymmetric = geometry.axisymmetric;
    // One-lane builds (REGOLITH_SIMD=off on Debian's deal.II) gave wrong
    // cell-centric stages in tests/dg_cell_centric_01 (cause not traced; the
    // per-cell face access of deal.II 9.4 with one lane is suspected), so
    // they keep the face-centric loop.
    settings.cell_centric_stages = cell_centric_stages && n_simd_lanes > 1;
    const auto op = dg::create_dg_operator<dim>(degree, settings);
    op->reinit(mapping, dof_handler);

    dg::TimeIntegrator<dim> integrator(scheme);
    dg::VectorType          solution, last_good;
    op->initialize_vector(solution);
    integrator.reinit(solution);

    RunResult result;
    result.n_cells     = tria->n_global_active_cells();
    result.n_dofs      = dof_handler.n_dofs();
    result.n_rk_stages = integrator.n_stages();
    // The boundary ids of the columns: the initial mesh's (the operator's
    // list may change with the mesh, e.g. in 1D; fluxes are added by id).
    // (From the boundary faces: in 1D a refined mesh's get_boundary_ids()
    // lists more, so a resumed run would have other columns.)
    const std::vector<dealii::types::boundary_id> flux_ids = [&]() {
      std::vector<dealii::types::boundary_id> ids;
      for (const auto &cell : tria->active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int f : cell->face_indices())
            if (cell->at_boundary(f) &&
                std::find(ids.begin(),
                          ids.end(),
                          cell->face(f)->boundary_id()) == ids.end())
              ids.push_back(cell->face(f)->boundary_id());
      ids = dealii::Utilities::MPI::compute_set_union(ids, comm);
      std::sort(ids.begin(), ids.end());
      return ids;
    }();
    result.boundary_fluxes.assign(op->n_solution_components() *
                                    (1 + flux_ids.size()),
                                  0.);
    impact_diagnostics.check_boundaries(flux_ids);

    log.banner(dim,
               degree,
               result.n_cells,
               result.n_dofs,
               Utilities::MPI::n_mpi_processes(comm),
               n_simd_lanes,
               problem.describe_boundaries());
    if (limiter.positivity && scheme != dg::TimeSteppingScheme::ssp_rk3)
      log.message("Positivity limiter with a low-storage scheme: the cell "
                  "means are kept admissible only by SSP RK3 (Time "
                  "stepping/Scheme); here they may leave the admissible set "
                  "between stages.");
    if (cell_centric_stages && n_simd_lanes == 1)
      log.message("Cell-centric stages: not used in a one-lane build "
                  "(REGOLITH_SIMD=off); the face-centric loop runs instead.");

    problem::ConservedStateFunction<dim> initial(problem.solution, eos, 0.);
    // Self-gravity on a copy of its settings (solve() keeps its mesh data).
    sources::SelfGravity<dim> gravity       = gravity_settings;
    bool                      gravity_stale = true;
    // The burst's energy on the (re)built initial state.
    sources::DepositionReport deposit_report;
    const auto                deposit = [&]() {
      if (!deposition.enabled())
        return;
      deposit_report = deposition.deposit(mapping, dof_handler, solution);
      op->limit(solution);
      result.deposited_energy = deposit_report.deposited;
    };
    if (checkpoints.resuming())
      {
        solution.copy_locally_owned_data_from(resumed_solution);
        resumed_solution.reinit(0);
      }
    else if (regions.n_materials() > 0)
      {
        set_multimaterial_state(mapping, dof_handler, *op, solution);
        deposit();
      }
    else
      {
        // The user's data first (bad input, exit 1), then its projection.
        problem::check_initial_state(
          *problem.solution,
          *eos,
          mapping,
          *tria,
          degree,
          [this](const std::string &q) {
            return problem.initial_condition_entry(q);
          },
          comm);
        op->project(initial, solution);
        op->limit(solution);
      }

    // Mesh adaptation (adaptivity/mesh_adaptation.h): after it, the
    // integrator's vectors follow the new layout.
    double     dof_steps = 0.; // sum of n_dofs over the steps (throughput)
    const auto adapt     = [&]() {
      if (!adaptation.adapt(*tria,
                            dof_handler,
                            mapping,
                            *op,
                            *eos,
                            solution,
                            extra_refinements))
        return false;
      gravity_stale = true;
      integrator.reinit(solution);
      return true;
    };
    for (unsigned int c = 0;
         c < adaptation.n_initial_cycles() && !checkpoints.resuming();
         ++c)
      if (adapt())
        {
          if (regions.n_materials() > 0)
            {
              set_multimaterial_state(mapping, dof_handler, *op, solution);
              deposit();
            }
          else
            {
              op->project(initial, solution);
              op->limit(solution);
            }
          log.message("Initial adaptation " + std::to_string(c + 1) + ": " +
                      std::to_string(tria->n_global_active_cells()) +
                      " cells, " + std::to_string(dof_handler.n_dofs()) +
                      " DoFs");
        }

    if (deposition.enabled() && !checkpoints.resuming())
      log.report(deposition.describe(deposit_report));

    // The state the first step starts from must be admissible before
    // anything is written; later states are checked after every step.
    dg::AdmissibilityReport<dim> admissible;
    double                       dt =
      op->compute_time_step(solution, run_settings.courant, admissible);
    const auto all_admissible = [&]() {
      return Utilities::MPI::min(admissible.admissible ? 1 : 0, comm) == 1 &&
             dt > 0.;
    };
    if (!all_admissible())
      {
        const std::string where =
          describe_inadmissible_state(admissible,
                                      comm,
                                      0,
                                      0.,
                                      op->component_names());
        if (checkpoints.resuming())
          throw UnphysicalStateError("The resumed state is inadmissible: " +
                                     where);
        throw InputError(
          "Parameter <Discretization/Polynomial degree>: the initial data is "
          "admissible, but its projection onto degree " +
          std::to_string(degree) + " is not: " + where +
          " Set Shock capturing/Positivity limiter = true, refine the mesh, "
          "lower the degree or smooth the data.");
      }

    std::unique_ptr<postprocess::FieldOutput<dim>>    fields;
    std::unique_ptr<postprocess::StatisticsFile<dim>> statistics;
    if (write_files)
      {
        if (root)
          std::filesystem::create_directories(directory);
        MPI_Barrier(comm);
        if (run_settings.write_fields)
          fields = std::make_unique<postprocess::FieldOutput<dim>>(
            directory,
            eos,
            field_format,
            regions.n_materials() > 0 ?
              std::make_shared<physics::MaterialList>(regions.material_list()) :
              nullptr);
        statistics = std::make_unique<postprocess::StatisticsFile<dim>>(
          directory + "/statistics.csv",
          comm,
          checkpoints.resuming() ? checkpoints.resumed_state().statistics_size :
                                   0,
          regions.material_list().names,
          regions.material_list().has_strength(),
          true,
          extra_column_names(),
          std::vector<unsigned int>(flux_ids.begin(), flux_ids.end()));
      }

    std::vector<std::string> statistics_lines;
    unsigned int             n_outputs = 0;
    auto                     write_outputs = [&](const dg::VectorType             &w,
                             const double                      t,
                             const dg::SolutionIntegrals<dim> &s) {
      if (fields)
        fields->write(mapping, dof_handler, w, t, &op->blending_factors());
      if (write_files && line_probe.enabled())
        {
          std::ostringstream name;
          name << directory << "/line_probe_" << std::setw(4)
               << std::setfill('0') << n_outputs << ".csv";
          line_probe.write(mapping,
                           dof_handler,
                           w,
                           *eos,
                           name.str(),
                           regions.n_materials() > 0 ?
                                                 &regions.material_list() :
                                                 nullptr);
        }
      statistics_lines.push_back(format_statistics(t, s));
      ++n_outputs;
    };

    dg::SolutionIntegrals<dim> initial_integrals =
      op->compute_integrals(solution);
    // Impact diagnostics' columns (none unless Impact diagnostics/Target);
    // beta is measured against the initial momentum along -z.
    // Then the deposited energy (constant: the energy balance's source),
    // the gravity columns and the standoff diagnostics'.
    const auto impact_columns = [&](const dg::VectorType &w) {
      std::vector<double> values =
        impact_diagnostics.compute(mapping,
                                   dof_handler,
                                   w,
                                   -initial_integrals.momentum[dim - 1],
                                   result.boundary_fluxes,
                                   flux_ids);
      if (deposition.enabled())
        values.push_back(result.deposited_energy);
      if (gravity.enabled())
        {
          // Solved again after a mesh change and every Recompute interval.
          if (gravity_stale)
            {
              gravity.solve(mapping, dof_handler, w, 0);
              log.message(gravity.describe());
              gravity_stale = false;
            }
          for (const double v : gravity.columns(mapping, dof_handler, w))
            values.push_back(v);
        }
      for (const double v :
           standoff_diagnostics.compute(mapping, dof_handler, w))
        values.push_back(v);
      return values;
    };
    if (!checkpoints.resuming())
      {
        write_outputs(solution, 0., initial_integrals);
        if (statistics)
          statistics->write(0,
                            0.,
                            0.,
                            initial_integrals,
                            tria->n_global_active_cells(),
                            0.,
                            result.boundary_fluxes,
                            impact_columns(solution));
      }

    // Time loop.
    double       time = 0.;
    unsigned int step = 0;
    // (An interval beyond the end time still gives the final state.)
    double next_output =
      run_settings.output_interval > 0. ?
        std::min(run_settings.output_interval, run_settings.end_time) :
        run_settings.end_time;
    // What a checkpoint needs besides mesh and solution, and its inverse.
    auto run_state = [&]() {
      io::RunState<dim> s;
      s.time              = time;
      s.next_output       = next_output;
      s.step              = step;
      s.n_outputs         = n_outputs;
      s.initial_integrals = initial_integrals;
      s.report_lines      = statistics_lines;
      if (fields)
        s.field_outputs = fields->save_state();
      if (statistics)
        s.statistics_size = statistics->size();
      s.removed_energy   = result.removed_energy;
      s.deposited_energy = result.deposited_energy;
      s.boundary_fluxes  = result.boundary_fluxes;
      return s;
    };
    if (checkpoints.resuming())
      {
        const io::RunState<dim> &s = checkpoints.resumed_state();
        time                       = s.time;
        step                       = s.step;
        n_outputs                  = s.n_outputs;
        initial_integrals          = s.initial_integrals;
        statistics_lines           = s.report_lines;
        result.removed_energy      = s.removed_energy;
        result.deposited_energy    = s.deposited_energy;
        if (s.boundary_fluxes.size() == result.boundary_fluxes.size())
          result.boundary_fluxes = s.boundary_fluxes;
        else if (s.boundary_fluxes.size() == op->n_solution_components())
          {
            std::copy(s.boundary_fluxes.begin(),
                      s.boundary_fluxes.end(),
                      result.boundary_fluxes.begin());
            log.message("The checkpoint has no boundary fluxes per boundary "
                        "id (written before 2026-12-22): boundary<id>_flux_* "
                        "in statistics.csv count from this step on.");
          }
        else
          log.message("The checkpoint has no boundary fluxes (written "
                      "before 2026-12-21): boundary_flux_* in "
                      "statistics.csv counts from this step on.");
        if (fields)
          fields->restore_state(s.field_outputs);
        // The end time or output interval may have changed since.
        next_output =
          run_settings.output_interval > 0. ?
            std::min(run_settings.end_time,
                     s.next_output > time * (1. + 1e-12) ?
                       s.next_output :
                       s.next_output + run_settings.output_interval) :
            run_settings.end_time;
        log.message("Resumed from " + checkpoints.resumed_from() + " at step " +
                    std::to_string(step) + ", t = " + std::to_string(time));
      }
    io::RunState<dim> last_good_state;

    // Stops the run after writing the last good state (fields and a
    // checkpoint to resume from, e.g. with a smaller Courant number).
    const auto stop_unphysical = [&]() {
      std::string message = describe_inadmissible_state(admissible,
                                                        comm,
                                                        step,
                                                        time,
                                                        op->component_names());
      if (fields)
        fields->write(mapping,
                      dof_handler,
                      last_good,
                      last_good_state.time,
                      &op->blending_factors());
      const std::string saved =
        checkpoints.write_last_good(dof_handler, last_good, last_good_state);
      char good[64];
      std::snprintf(good, sizeof(good), "%.9g", last_good_state.time);
      if (!saved.empty())
        message += " Checkpoint of the last good state (step " +
                   std::to_string(last_good_state.step) + ", t = " + good +
                   "): " + saved +
                   " (continue with Checkpointing/Resume = true).";
      throw UnphysicalStateError(message);
    };

    Timer stepping_timer;
    stepping_timer.stop();
    while (time < run_settings.end_time * (1. - 1e-12) &&
           step < run_settings.max_steps)
      {
        const double step_dt =
          std::min({dt, run_settings.end_time - time, next_output - time});
        last_good       = solution;
        last_good_state = run_state();

        // Every new state, the last one included, is checked before it is
        // reported; the check also gives the next step. An inadmissible
        // one is retried from the step's start with half the step size.
        double taken_dt = step_dt;
        for (unsigned int retry = 0;; ++retry)
          {
            stepping_timer.start();
            const double removed =
              integrator.perform_time_step(*op, time, taken_dt, solution);
            const std::vector<double> fluxes = op->take_boundary_fluxes();
            stepping_timer.stop();
            dof_steps += dof_handler.n_dofs();
            dt =
              op->compute_time_step(solution, run_settings.courant, admissible);
            if (all_admissible())
              {
                result.removed_energy += removed;
                // The whole boundary's, then by id into the columns' order.
                const unsigned int n_c = op->n_solution_components();
                const auto        &ids = op->boundary_ids();
                for (unsigned int c = 0; c < n_c; ++c)
                  result.boundary_fluxes[c] += fluxes[c];
                for (unsigned int i = 0; i < ids.size(); ++i)
                  {
                    const auto at =
                      std::find(flux_ids.begin(), flux_ids.end(), ids[i]);
                    if (at != flux_ids.end())
                      for (unsigned int c = 0; c < n_c; ++c)
                        result
                          .boundary_fluxes[n_c * (1 + (at - flux_ids.begin())) +
                                           c] += fluxes[n_c * (1 + i) + c];
                  }
                break;
              }
            if (retry == run_settings.max_step_retries)
              {
                ++step;
                time += taken_dt;
                stop_unphysical();
              }
            solution = last_good;
            taken_dt *= 0.5;
            ++result.n_step_retries;
            log.message("Step " + std::to_string(step + 1) +
                        ": inadmissible state, repeated with half the step");
          }
        const double step_dt_taken = taken_dt;
        time += step_dt_taken;
        ++step;
        if (gravity.interval() > 0 && step % gravity.interval() == 0)
          gravity_stale = true;

        const bool output_now = time >= next_output * (1. - 1e-12);
        if (statistics &&
            (step % run_settings.statistics_interval == 0 || output_now))
          statistics->write(step,
                            time,
                            step_dt_taken,
                            op->compute_integrals(solution),
                            tria->n_global_active_cells(),
                            result.removed_energy,
                            result.boundary_fluxes,
                            impact_columns(solution));
        if (output_now)
          {
            write_outputs(solution, time, op->compute_integrals(solution));
            next_output =
              run_settings.output_interval > 0. ?
                std::min(run_settings.end_time,
                         next_output + run_settings.output_interval) :
                run_settings.end_time;
          }
        // Adapt before checkpointing, so that a resumed run continues
        // from exactly the mesh the straight run steps on.
        if (adaptation.due(step) && time < run_settings.end_time * (1. - 1e-12))
          if (adapt())
            {
              // A transferred and limited state keeps its cell means; were
              // it inadmissible, last_good (on the old mesh) could not be
              // written on the new one.
              dt = op->compute_time_step(solution,
                                         run_settings.courant,
                                         admissible);
              if (!all_admissible())
                throw UnphysicalStateError(
                  "After the mesh adaptation of step " + std::to_string(step) +
                  ": " +
                  describe_inadmissible_state(admissible,
                                              comm,
                                              step,
                                              time,
                                              op->component_names()));
            }
        // After a checkpoint, an adaptive 2D/3D run goes on from the mesh
        // it wrote, rebuilt as a resumed run rebuilds it: deal.II numbers a
        // refined mesh's cells by its history (and MatrixFree batches them
        // by those numbers), so this keeps a resumed run bitwise equal to
        // an uninterrupted one with the same checkpoint steps.
        const std::string written =
          checkpoints.write_if_due(dof_handler, solution, run_state());
        if (!written.empty() && dim > 1 && adaptation.enabled())
          {
            io::CheckpointSettings again = checkpointing;
            again.resume                 = true;
            const io::Checkpointer<dim> checkpoint(again,
                                                   directory,
                                                   box,
                                                   problem.periodic,
                                                   degree,
                                                   comm,
                                                   false,
                                                   n_components());
            dg::VectorType              loaded;
            auto loaded_tria = load_checkpoint(checkpoint, loaded);
            op->reinit(mapping, dof_handler);
            op->initialize_vector(solution);
            solution.copy_locally_owned_data_from(loaded);
            integrator.reinit(solution);
            tria = std::move(loaded_tria);
          }
        log.progress(step,
                     time,
                     step_dt_taken,
                     run_settings.end_time,
                     wall_timer.wall_time(),
                     dof_steps * result.n_rk_stages /
                       std::max(stepping_timer.wall_time(), 1e-30),
                     adaptation.enabled() ? tria->n_global_active_cells() : 0,
                     fastest_point_text(admissible));
      }
    // A final checkpoint lets a later run go on (e.g. to a later end time);
    // it is taken before the step-limit output below, which a continuation
    // would not have.
    if (checkpointing.enabled())
      checkpoints.write(dof_handler, solution, run_state());
    if (time < run_settings.end_time * (1. - 1e-12))
      {
        write_outputs(solution, time, op->compute_integrals(solution));
        log.message("Stopped at the maximum number of steps (" +
                    std::to_string(run_settings.max_steps) + ").");
      }

    const dg::SolutionIntegrals<dim> final_integrals =
      op->compute_integrals(solution);
    result.n_steps            = step;
    result.n_repaired_means   = op->take_repaired_means();
    result.final_time         = time;
    result.time_stepping_time = stepping_timer.wall_time();
    result.n_cells            = tria->n_global_active_cells();
    result.n_dofs             = dof_handler.n_dofs();
    result.throughput         = dof_steps * result.n_rk_stages /
                        std::max(result.time_stepping_time, 1e-30);
    result.mass_change =
      relative_change(initial_integrals.mass, final_integrals.mass);
    result.energy_change =
      relative_change(initial_integrals.energy, final_integrals.energy);
    result.momentum_change =
      momentum_change(initial_integrals, final_integrals);
    {
      // What stayed plus what left: the discrete balances.
      const auto                &out  = result.boundary_fluxes;
      dg::SolutionIntegrals<dim> kept = final_integrals;
      kept.mass += out[0];
      for (unsigned int d = 0; d < dim; ++d)
        kept.momentum[d] += out[1 + d];
      kept.energy += out[dim + 1] + result.removed_energy;
      // r-z: the radial momentum has the hoop force as a source (and is
      // 0 for the body anyway); only the axial one balances.
      if (geometry.axisymmetric)
        kept.momentum[0] = initial_integrals.momentum[0];
      result.mass_balance = relative_change(initial_integrals.mass, kept.mass);
      result.momentum_balance = momentum_change(initial_integrals, kept);
      result.energy_balance =
        relative_change(initial_integrals.energy, kept.energy);
    }
    result.min_density  = final_integrals.min_density;
    result.max_density  = final_integrals.max_density;
    result.min_pressure = final_integrals.min_pressure;
    result.max_pressure = final_integrals.max_pressure;
    if (problem.solution->is_exact())
      result.errors = postprocess::compute_error_norms(mapping,
                                                       dof_handler,
                                                       solution,
                                                       *problem.solution,
                                                       *eos,
                                                       time);
    result.wall_time = wall_timer.wall_time();

    if (write_files && root)
      write_summary(directory + "/summary.json", result);
    log.finish(result.n_steps, result.wall_time, result.throughput);
    if (result.n_step_retries > 0)
      log.message(std::to_string(result.n_step_retries) +
                  " step(s) were repeated with half the step size after an "
                  "inadmissible state (Time stepping/Step retries); a "
                  "smaller Courant number avoids that work.");
    if (result.removed_energy != 0.)
      {
        char text[256];
        std::snprintf(text,
                      sizeof(text),
                      "%.6g J of total energy (%.3g of the initial total) "
                      "left the mixture at energy ceilings",
                      result.removed_energy,
                      result.removed_energy /
                        std::max(std::abs(initial_integrals.energy), 1e-300));
        log.message(std::string(text) +
                    " (Multi-material/Material N/Maximum specific internal "
                    "energy).");
      }
    if (result.n_repaired_means > 0)
      log.message(std::to_string(result.n_repaired_means) +
                  " cell mean(s) held a material outside its EOS's "
                  "admissible set (a trace, a spray without volume, an "
                  "over-compressed solid) and were repaired "
                  "(doc/multimaterial.md, \"Repairing a cell mean\").");
    if (!run_settings.quiet)
      log.message("Results in " + directory + "/");
    if (run_settings.wants("statistics"))
      for (const auto &line : statistics_lines)
        log.report(line);
    if (run_settings.wants("statistics") && adaptation.enabled())
      log.report("final mesh: " + std::to_string(result.n_cells) + " cells");
    return result;
  }


  template <int dim>
  void
  DGDriver<dim>::execute(const std::string &directory,
                         const unsigned int command_line_levels) const
  {
    run_single_or_study(
      [this](const std::string &dir, const unsigned int level) {
        return run(dir, level, true);
      },
      problem.solution->is_exact(),
      directory,
      command_line_levels > 0 ? command_line_levels : run_settings.study_levels,
      run_settings,
      comm,
      dim);
  }

  template class DGDriver<1>;
  template class DGDriver<2>;
  template class DGDriver<3>;
} // namespace regolith::drivers
