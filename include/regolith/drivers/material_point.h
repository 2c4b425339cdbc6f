// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace regolith::drivers
{
  /**
   * Declares subsection "Material point" at the top level: the prescribed
   * path (uniaxial strain compression and release, isotropic compression,
   * simple shear, Hugoniot), its rates and limits, the cases to run and the
   * CSV file name. See doc/material_point_driver.md.
   */
  void
  declare_material_point_parameters(dealii::ParameterHandler &prm);

  /**
   * Runs the material-point driver on the material of subsection
   * "Material" and writes one CSV per case into @p output_directory
   * (created only after all input has been validated). Prints a short
   * summary per case to stdout.
   */
  void
  run_material_point(dealii::ParameterHandler &prm,
                     const std::string        &output_directory);
} // namespace regolith::drivers
