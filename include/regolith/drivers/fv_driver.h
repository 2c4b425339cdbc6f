// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <regolith/drivers/dg_driver.h>
#include <regolith/drivers/run_settings.h>
#include <regolith/fv/fv_solver.h>

#include <string>

namespace regolith::drivers
{
  /**
   * Declares subsection "Finite volume" (Reconstruction limiter, Riemann
   * solver, Splitting). Everything else the finite-volume driver reads
   * (Geometry, Initial and Boundary conditions, Time stepping, Output,
   * Refinement study) is declared by DGDriver::declare_parameters().
   */
  void
  declare_finite_volume_parameters(dealii::ParameterHandler &prm);


  /**
   * `set Driver = finite volume`: the second-order MUSCL–Hancock reference
   * solver (fv::FiniteVolumeSolver) on its own uniform Cartesian grid of the
   * box, N_d = Subdivisions_d * 2^(Global refinements) cells, with the same
   * initial and boundary conditions, EOS, time controls and outputs as the
   * DG driver: statistics.csv, line_probe_NNNN.csv, VTU/PVD fields,
   * summary.json, convergence.csv, and the same screen reports.
   *
   * Serial: it runs on one MPI rank and throws InputError on more.
   * "Courant number" is the FV Courant number (see
   * fv::FiniteVolumeSolver::compute_time_step), stable up to 1 with Strang
   * splitting and up to about 0.5 unsplit.
   */
  template <int dim>
  class FVDriver
  {
  public:
    FVDriver(dealii::ParameterHandler                   &prm,
             std::shared_ptr<const eos::EquationOfState> eos,
             MPI_Comm                                    comm);

    /// One run with @p extra_refinements added to Geometry/Global
    /// refinements; writes into @p directory if @p write_files.
    RunResult
    run(const std::string &directory,
        unsigned int       extra_refinements,
        bool               write_files) const;

    /// A single run or a refinement study (as DGDriver::execute()).
    void
    execute(const std::string &directory, unsigned int study_levels) const;

  private:
    MPI_Comm                                    comm;
    std::shared_ptr<const eos::EquationOfState> eos;
    mesh::BoxGeometry<dim>                      geometry;
    problem::FlowProblem<dim>                   problem;
    postprocess::LineProbe<dim>                 line_probe;
    fv::SchemeSettings                          scheme;
    RunSettings                                 settings;
  };
} // namespace regolith::drivers
