// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/parameter_handler.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/numerics/data_out.h>

#include <regolith/dg/dg_operator.h>
#include <regolith/postprocess/derived_quantities.h>

#include <string>
#include <utility>
#include <vector>

namespace regolith::postprocess
{
  /// File format of the field output (Output/Field format).
  enum class FieldFormat
  {
    vtu,
    hdf5
  };


  /**
   * ParaView output of the fields at each output time, in one of two
   * formats:
   * - vtu: one VTU per rank and a PVTU per output time, with higher-order
   *   Lagrange cells of the solution's degree, and a PVD file
   *   (solution.pvd) listing all times;
   * - hdf5: one HDF5 file per output time written collectively by all
   *   ranks (solution_NNNN.h5), an XDMF file describing it
   *   (solution_NNNN.xdmf) and the time series solution.xdmf. Each cell is
   *   split into k^dim linear sub-cells with their own vertices: vertices
   *   shared by neighbouring cells are not merged, so the DG traces on both
   *   sides of a face are kept (merging would average them).
   */
  template <int dim>
  class FieldOutput
  {
  public:
    /// Declares "Field format" in the current subsection (Output).
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// Reads "Field format" from the current subsection.
    static FieldFormat
    parse_format(dealii::ParameterHandler &prm);

    /// With @p materials, the fields of the multi-material system.
    FieldOutput(
      const std::string                           &directory,
      std::shared_ptr<const eos::EquationOfState>  eos,
      FieldFormat                                  format    = FieldFormat::vtu,
      std::shared_ptr<const physics::MaterialList> materials = nullptr);

    /// Writes the fields at @p time; the shock-capturing blending factor
    /// of each cell is added as cell data if given. Collective.
    void
    write(const dealii::Mapping<dim>    &mapping,
          const dealii::DoFHandler<dim> &dof_handler,
          const dg::VectorType          &solution,
          double                         time,
          const dealii::Vector<float>   *blending_factors = nullptr);

    unsigned int
    n_outputs() const
    {
      return records.size();
    }

    /**
     * The list of outputs written so far, one line each, for a checkpoint:
     * a resumed run continues the numbering and the PVD/XDMF time series.
     */
    std::vector<std::string>
    save_state() const;

    /// Restores what save_state() returned (same format).
    void
    restore_state(const std::vector<std::string> &lines);

  private:
    /// One output time: its file and, for XDMF, the sizes and data sets.
    struct Record
    {
      double        time = 0.;
      std::string   file_name;
      std::uint64_t n_nodes = 0, n_cells = 0;
      /// (name, number of components) of each data set (hdf5 only).
      std::vector<std::pair<std::string, unsigned int>> data_sets;
    };

    void
    write_hdf5(const dealii::DataOut<dim> &data_out,
               double                      time,
               MPI_Comm                    comm);

    dealii::XDMFEntry
    xdmf_entry(const Record &record) const;

    std::string            directory;
    DerivedQuantities<dim> derived;
    FieldFormat            format;
    std::vector<Record>    records;
  };
} // namespace regolith::postprocess
