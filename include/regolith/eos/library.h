// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <regolith/eos/equation_of_state.h>

#include <memory>
#include <string>
#include <vector>

namespace regolith::eos
{
  /**
   * The list of all equations of state, in one place (source/eos/library.cc).
   * declare_parameters() declares, in the current subsection,
   * "Model" (a selection of every registered name) and one subsection per
   * model; create() reads "Model" and builds the chosen one. The caller may
   * be any enclosing subsection, e.g. "Equation of state" for a single fluid
   * or a material's subsection later on.
   */
  void
  declare_parameters(dealii::ParameterHandler &prm);

  /// @p path is the enclosing subsection, used in error messages.
  std::unique_ptr<EquationOfState>
  create(dealii::ParameterHandler &prm, const std::string &path);

  /// Names of all registered models.
  std::vector<std::string>
  model_names();
} // namespace regolith::eos
