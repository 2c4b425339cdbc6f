// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/mpi_remote_point_evaluation.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>

#include <regolith/dg/dg_operator.h>
#include <regolith/physics/multimaterial_layout.h>

#include <string>
#include <vector>

namespace regolith::postprocess
{
  /**
   * Samples the solution at n equally spaced points on a segment and writes
   * line_probe_NNNN.csv with columns x,y,z,density,velocity_x,velocity_y,
   * velocity_z,pressure. A point on a face between two cells gets the
   * average of both traces.
   */
  template <int dim>
  class LineProbe
  {
  public:
    /// Declares "Line probe" in the current subsection.
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /**
     * Reads "Line probe" from the current subsection; @p path for errors.
     * Both end points must lie in the box [@p lower, @p upper] (the domain),
     * so that every point of the segment does.
     */
    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const std::string        &path,
                     const dealii::Point<dim> &lower,
                     const dealii::Point<dim> &upper);

    bool
    enabled() const
    {
      return !points.empty();
    }

    /**
     * Evaluates (collective) and, on rank 0, writes the CSV file: x, y, z,
     * density, velocity, pressure and, with @p materials (a multi-material
     * state), the mixture pressure and each material's volume fraction,
     * density and pressure.
     */
    void
    write(const dealii::Mapping<dim>    &mapping,
          const dealii::DoFHandler<dim> &dof_handler,
          const dg::VectorType          &solution,
          const eos::EquationOfState    &eos,
          const std::string             &file_name,
          const physics::MaterialList   *materials = nullptr) const;

    std::vector<dealii::Point<dim>> points;
  };
} // namespace regolith::postprocess
