// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <string>
#include <vector>

namespace regolith
{
  /**
   * Runs regolith with the command-line @p arguments (without the program
   * name): `FILE.prm [--set "Section/Name=value"]... [--refinement-study L]`,
   * `--print-parameters` or `--help`. Returns the exit status: 0 on success,
   * 1 for bad input, 2 for a run stopped by an unphysical state, 3 for other
   * errors, 4 for a failed verification check. MPI must be initialized.
   */
  int
  run_application(const std::vector<std::string> &arguments);
} // namespace regolith
