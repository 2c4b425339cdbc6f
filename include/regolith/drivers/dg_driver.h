// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <regolith/adaptivity/mesh_adaptation.h>
#include <regolith/dg/time_integrator.h>
#include <regolith/drivers/run_result.h>
#include <regolith/drivers/run_settings.h>
#include <regolith/io/checkpoint.h>
#include <regolith/mesh/box_geometry.h>
#include <regolith/postprocess/error_norms.h>
#include <regolith/postprocess/field_output.h>
#include <regolith/postprocess/impact_diagnostics.h>
#include <regolith/postprocess/line_probe.h>
#include <regolith/postprocess/standoff_diagnostics.h>
#include <regolith/problem/flow_problem.h>
#include <regolith/problem/material_regions.h>
#include <regolith/sources/energy_deposition.h>
#include <regolith/sources/self_gravity.h>

#include <string>

namespace regolith::drivers
{
  /**
   * The DG solver run from a parameter file: reads and validates every
   * parameter in its constructor (so bad input fails before anything is
   * written), then run() builds the mesh, integrates in time and writes the
   * outputs.
   */
  template <int dim>
  class DGDriver
  {
  public:
    /// Declares Discretization, Time stepping, Output, Geometry,
    /// Initial conditions, Boundary conditions, Refinement study, Mesh
    /// refinement and Checkpointing.
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    DGDriver(dealii::ParameterHandler                   &prm,
             std::shared_ptr<const eos::EquationOfState> eos,
             MPI_Comm                                    comm);

    /**
     * Runs with @p extra_refinements added to Geometry/Global refinements;
     * writes into @p directory (created here) if @p write_files.
     */
    RunResult
    run(const std::string &directory,
        unsigned int       extra_refinements,
        bool               write_files) const;

    /// The driver's entry point: a single run or a refinement study.
    void
    execute(const std::string &directory, unsigned int study_levels) const;

  private:
    /// dim + 2, or the components of the multi-material system.
    unsigned int
    n_components() const
    {
      return regions.n_materials() > 0 ? regions.n_components() : dim + 2;
    }

    /// statistics.csv's columns after the balances: the impact
    /// diagnostics', deposited_energy with an Energy deposition, the
    /// gravity columns, then the standoff diagnostics'.
    std::vector<std::string>
    extra_column_names() const
    {
      std::vector<std::string> names = impact_diagnostics.column_names();
      if (deposition.enabled())
        names.push_back("deposited_energy");
      for (const auto &name : gravity_settings.column_names())
        names.push_back(name);
      for (const auto &name : standoff_diagnostics.column_names())
        names.push_back(name);
      return names;
    }

    /// The initial state of a multi-material run, relaxed and limited.
    void
    set_multimaterial_state(const dealii::Mapping<dim>    &mapping,
                            const dealii::DoFHandler<dim> &dof_handler,
                            const dg::DGOperatorBase<dim> &op,
                            dg::VectorType                &solution) const
    {
      regions.interpolate(mapping, dof_handler, solution);
      op.relax(solution);
      op.limit(solution);
    }

    MPI_Comm                                    comm;
    std::shared_ptr<const eos::EquationOfState> eos;
    mesh::BoxGeometry<dim>                      geometry;
    problem::FlowProblem<dim>                   problem;
    /// The materials of a multi-material run (none: one material, eos).
    problem::MaterialRegions<dim>       regions;
    postprocess::LineProbe<dim>         line_probe;
    postprocess::ImpactDiagnostics<dim> impact_diagnostics;
    /// A burst's energy put in at t = 0 (subsection Energy deposition).
    sources::EnergyDeposition<dim> deposition;
    /// The settings of the self-gravity solve (subsection Gravity); run()
    /// solves on a copy.
    sources::SelfGravity<dim> gravity_settings;
    /// Crushed and heated depths, ablation (subsection Standoff
    /// diagnostics).
    postprocess::StandoffDiagnostics<dim> standoff_diagnostics;

    unsigned int           degree;
    physics::NumericalFlux flux;
    bool                   cell_centric_stages = false;
    dg::LimiterSettings    limiter;
    dg::TimeSteppingScheme scheme;
    RunSettings            run_settings;

    postprocess::FieldFormat field_format;
    io::CheckpointSettings   checkpointing;
    /// Adaptive mesh refinement (subsection Mesh refinement).
    adaptivity::MeshAdaptation<dim> adaptation;
  };
} // namespace regolith::drivers
