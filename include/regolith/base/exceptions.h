// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <stdexcept>
#include <string>

namespace regolith
{
  /**
   * An error in the user's input (parameter file, command line, mesh file).
   * main() prints its message and exits with a non-zero status; nothing is
   * written to the output directory before all input has been validated.
   */
  class InputError : public std::runtime_error
  {
  public:
    explicit InputError(const std::string &message)
      : std::runtime_error(message)
    {}
  };

  /**
   * A run that became unphysical (negative density, inadmissible energy,
   * NaN). The message says where and when.
   */
  class UnphysicalStateError : public std::runtime_error
  {
  public:
    explicit UnphysicalStateError(const std::string &message)
      : std::runtime_error(message)
    {}
  };

  /// A verification check the user asked for (e.g. an expected EOC) failed.
  class CheckFailed : public std::runtime_error
  {
  public:
    explicit CheckFailed(const std::string &message)
      : std::runtime_error(message)
    {}
  };

  /**
   * Throws InputError naming the parameter @p entry (e.g.
   * "Equation of state/Ideal gas/Gamma") unless @p condition holds.
   */
  inline void
  check_input(const bool         condition,
              const std::string &entry,
              const std::string &what_is_accepted)
  {
    if (!condition)
      throw InputError("Parameter <" + entry + ">: " + what_is_accepted);
  }
} // namespace regolith
