// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/mpi.h>

#include <regolith/dg/dg_operator.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace regolith::postprocess
{
  /**
   * statistics.csv, one row every few steps: step,time,dt,mass,momentum_x,
   * momentum_y,momentum_z,energy,min_density,max_density,min_pressure,
   * max_pressure,n_cells (active cells, which change on an adaptive
   * mesh). Written by rank 0, flushed at every row so that a killed
   * run keeps its history.
   */
  template <int dim>
  class StatisticsFile
  {
  public:
    /// Starts the file, or, if @p resume_size > 0, keeps its first
    /// @p resume_size bytes (the rows up to a checkpoint) and appends.
    /// With @p materials (a multi-material run), each material's mass and
    /// volume follow the common columns.
    StatisticsFile(const std::string               &file_name,
                   MPI_Comm                         comm,
                   std::uintmax_t                   resume_size     = 0,
                   const std::vector<std::string>  &materials       = {},
                   bool                             strength        = false,
                   bool                             boundary_fluxes = false,
                   const std::vector<std::string>  &extra_columns   = {},
                   const std::vector<unsigned int> &boundary_ids    = {});

    /// One row; @p removed_energy: the energy taken at the energy ceilings
    /// so far (multi-material runs: column removed_energy);
    /// @p boundary_fluxes: the time integral of the outward boundary flux
    /// per solution component so far (DG runs: columns boundary_flux_*), so
    /// that energy + removed_energy + boundary_flux_energy stays at the
    /// initial energy, and likewise mass and momentum; then the same per
    /// boundary id of the constructor's @p boundary_ids (columns
    /// boundary<id>_flux_*; dg::DGOperatorBase::take_boundary_fluxes()).
    void
    write(unsigned int                      step,
          double                            time,
          double                            dt,
          const dg::SolutionIntegrals<dim> &s,
          unsigned long long                n_cells,
          double                            removed_energy  = 0.,
          const std::vector<double>        &boundary_fluxes = {},
          const std::vector<double>        &extra           = {});

    /// Bytes written so far (rank 0; 0 elsewhere): where a resumed run
    /// continues the file.
    std::uintmax_t
    size() const;

  private:
    unsigned int n_materials = 0;
    bool         strength    = false;
    /// Columns after the boundary fluxes (e.g. ImpactDiagnostics).
    unsigned int n_extra = 0;
    /// DG runs (the FV driver has no boundary fluxes to report).
    bool                      fluxes = false;
    std::vector<unsigned int> flux_ids;
    std::string               file_name;
    std::ofstream             out;
  };
} // namespace regolith::postprocess
