// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria_base.h>
#include <deal.II/dofs/dof_handler.h>

#include <regolith/dg/dg_operator.h>
#include <regolith/mesh/box_geometry.h>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace regolith::io
{
  /// Subsection "Checkpointing": when to write checkpoints, where, and
  /// whether this run resumes from one.
  struct CheckpointSettings
  {
    /// Declares subsection Checkpointing (the caller stands at the top).
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    bool
    enabled() const
    {
      return step_interval > 0 || wall_clock_minutes > 0.;
    }

    /// Steps between checkpoints; 0: none by steps.
    unsigned int step_interval = 0;
    /// Wall-clock minutes between checkpoints; 0: none by time.
    double wall_clock_minutes = 0.;
    /// Relative to the output directory unless absolute.
    std::string  directory = "checkpoints";
    bool         resume    = false;
    unsigned int keep      = 2;
  };


  /**
   * What the time loop needs, besides mesh and solution, to continue exactly
   * as if it had not stopped: time, step and output counters, the initial
   * integrals (conservation report), the statistics report lines, the list
   * of field outputs and the length of statistics.csv at that step.
   */
  template <int dim>
  struct RunState
  {
    double                     time = 0., next_output = 0.;
    unsigned int               step = 0, n_outputs = 0;
    dg::SolutionIntegrals<dim> initial_integrals;
    std::vector<std::string>   report_lines;
    std::vector<std::string>   field_outputs;
    std::uintmax_t             statistics_size = 0;
    /// Energy taken at the energy ceilings so far (J, per metre in 2D).
    double removed_energy = 0.;
    /// Energy deposited at t = 0 by the Energy deposition source, J.
    double deposited_energy = 0.;
    /// Time integral of the outward boundary flux so far, per component.
    std::vector<double> boundary_fluxes;
  };


  /**
   * Writes and reads checkpoints: CHECKPOINT_DIR/checkpoint_SSSSSSSS/ (S the
   * step) with the mesh and the solution (2D/3D: p4est's save() with the
   * solution attached through SolutionTransfer, readable on any number of
   * ranks; 1D, whose shared triangulation cannot save: cells.bin, every
   * active cell's CellId and DoF values in the mesh's own order, which does
   * not depend on the ranks) and state.txt (RunState, the discretization
   * and the coarse mesh it belongs to, and the size of every file).
   *
   * A checkpoint is written into checkpoint_S.tmp, every file is flushed to
   * disk (fsync), and only then is the directory renamed to checkpoint_S
   * (atomic), so a run killed at any moment leaves either a complete
   * checkpoint or a .tmp directory that is ignored. Resuming takes the
   * newest checkpoint_S whose state.txt is complete and whose files have
   * the recorded sizes, and skips (with a note on stderr) any that does not.
   * The newest Keep checkpoints are kept.
   */
  template <int dim>
  class Checkpointer
  {
  public:
    /**
     * With Resume, finds and reads the newest complete checkpoint and checks
     * it against this run (dimension, degree, coarse mesh, periodicity):
     * throws InputError if there is none or it does not match. Collective;
     * writes nothing. @p may_write false (a run without files) disables
     * writing.
     */
    Checkpointer(const CheckpointSettings     &settings,
                 const std::string            &output_directory,
                 const mesh::BoxGeometry<dim> &geometry,
                 const std::array<bool, dim>  &periodic,
                 unsigned int                  degree,
                 MPI_Comm                      comm,
                 bool                          may_write,
                 unsigned int                  n_components = dim + 2);

    bool
    resuming() const
    {
      return resumed.has_value();
    }

    /// The run state of the checkpoint resumed from.
    const RunState<dim> &
    resumed_state() const
    {
      return *resumed;
    }

    /// Path of the checkpoint resumed from.
    const std::string &
    resumed_from() const
    {
      return resumed_path;
    }

    /**
     * The coarse mesh with the checkpoint's refinement (the actual,
     * possibly adapted mesh); call when resuming. @p adaptive sets the mesh
     * smoothing as BoxGeometry::create_triangulation() does. In 1D, an
     * adapted mesh is flat (adaptivity/line_mesh_adaptation.h): it is
     * rebuilt from the saved cell lengths.
     */
    std::unique_ptr<dealii::parallel::TriangulationBase<dim>>
    create_triangulation(bool adaptive) const;

    /// The checkpoint's solution on @p dof_handler (distributed on the mesh
    /// from create_triangulation()); @p solution sized by the operator.
    void
    read_solution(const dealii::DoFHandler<dim> &dof_handler,
                  dg::VectorType                &solution) const;

    /// After a step: writes if the step or wall-clock interval has passed;
    /// returns the checkpoint's path, or "" if none was written.
    std::string
    write_if_due(const dealii::DoFHandler<dim> &dof_handler,
                 const dg::VectorType          &solution,
                 const RunState<dim>           &state);

    /**
     * Writes a checkpoint of @p state unless this run wrote one of this step
     * already, then deletes the checkpoints of later steps (left by a run
     * this one continues from an earlier point) and all but the newest
     * Keep. Returns its path (empty if writing is disabled). Collective.
     */
    std::string
    write(const dealii::DoFHandler<dim> &dof_handler,
          const dg::VectorType          &solution,
          const RunState<dim>           &state);

    /**
     * The last good state before an unphysical one: writes it (also when
     * checkpointing is off) and deletes the newer checkpoints, which hold
     * the bad state. Returns its path (empty if writing is disabled).
     */
    std::string
    write_last_good(const dealii::DoFHandler<dim> &dof_handler,
                    const dg::VectorType          &solution,
                    const RunState<dim>           &state);

  private:
    /// The checkpoint's text header: what it belongs to, RunState, files.
    std::string
    describe(const RunState<dim>           &state,
             const dealii::DoFHandler<dim> &dof_handler) const;

    void
    parse_and_check(const std::string &text);

    void
    write_cells(const dealii::DoFHandler<dim> &dof_handler,
                const dg::VectorType          &solution,
                const std::string             &file_name) const;

    /// Deletes the checkpoints after @p above_step and all but the newest
    /// @p keep_newest of the others (rank 0).
    void
    remove_checkpoints(unsigned int keep_newest, unsigned int above_step) const;

    CheckpointSettings     settings;
    std::string            directory;
    mesh::BoxGeometry<dim> geometry;
    std::array<bool, dim>  periodic;
    unsigned int           degree;
    unsigned int           n_components;
    MPI_Comm               comm;
    bool                   may_write;

    std::optional<RunState<dim>> resumed;
    std::string                  resumed_path;
    std::uint64_t                resumed_cells = 0, resumed_dofs = 0;

    /// 1D: DoF values of each saved cell, by CellId.
    mutable std::map<std::string, std::vector<double>> saved_cells;

    dealii::Timer wall_clock;
    unsigned int  last_written_step = dealii::numbers::invalid_unsigned_int;
  };
} // namespace regolith::io
