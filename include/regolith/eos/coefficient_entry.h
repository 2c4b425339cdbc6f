// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <regolith/base/exceptions.h>

#include <string>

namespace regolith::eos
{
  /**
   * A coefficient that defaults to the value of a named parameter set: the
   * entry holds "default" (take the set's value) or a number that overrides
   * it. Used by the EOS models that offer parameter sets.
   */
  inline void
  declare_coefficient_entry(dealii::ParameterHandler &prm,
                            const std::string        &entry,
                            const std::string        &unit_and_range)
  {
    prm.declare_entry(entry,
                      "default",
                      dealii::Patterns::Anything(),
                      "'default' (the value of the parameter set) or a "
                      "number overriding it; " +
                        unit_and_range + ".");
  }

  /// Reads an entry declared by declare_coefficient_entry().
  inline double
  get_coefficient_entry(dealii::ParameterHandler &prm,
                        const std::string        &entry,
                        const std::string        &path,
                        const double              set_value)
  {
    const std::string text = prm.get(entry);
    if (text == "default" || text.empty())
      return set_value;
    std::size_t end   = 0;
    double      value = 0.;
    try
      {
        value = std::stod(text, &end);
      }
    catch (...)
      {
        end = 0;
      }
    const bool trailing_blank =
      text.find_first_not_of(" \t", end) == std::string::npos;
    check_input(end > 0 && trailing_blank,
                path + "/" + entry,
                "must be 'default' or a number (got '" + text + "')");
    return value;
  }
} // namespace regolith::eos
