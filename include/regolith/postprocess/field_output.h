// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>

#include <regolith/dg/dg_operator.h>
#include <regolith/postprocess/derived_quantities.h>

#include <string>
#include <utility>
#include <vector>

namespace regolith::postprocess
{
  /**
   * ParaView output: one VTU per rank and a PVTU per output time, with
   * higher-order Lagrange cells of the solution's degree, and a PVD file
   * (solution.pvd) listing all times.
   */
  template <int dim>
  class FieldOutput
  {
  public:
    FieldOutput(const std::string                          &directory,
                std::shared_ptr<const eos::EquationOfState> eos);

    /// Writes the fields at @p time; the shock-capturing blending factor
    /// of each cell is added as cell data if given.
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

  private:
    std::string                                 directory;
    DerivedQuantities<dim>                      derived;
    std::vector<std::pair<double, std::string>> records;
  };
} // namespace regolith::postprocess
