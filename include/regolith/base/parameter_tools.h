// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/utilities.h>

#include <regolith/base/exceptions.h>

#include <array>
#include <string>
#include <vector>

namespace regolith
{
  /**
   * Reads a comma-separated list of one value (used for every direction) or
   * of exactly @p dim values; @p entry names the parameter in errors.
   */
  template <int dim>
  std::array<double, dim>
  parse_per_direction(const std::string &text, const std::string &entry)
  {
    const std::vector<double> values = dealii::Utilities::string_to_double(
      dealii::Utilities::split_string_list(text, ','));
    check_input(values.size() == 1 || values.size() == dim,
                entry,
                (dim == 1 ? std::string("give one value") :
                            "give one value, or " + std::to_string(dim) +
                              " values (one per direction)") +
                  "; got '" + text + "'");
    std::array<double, dim> result;
    for (unsigned int d = 0; d < dim; ++d)
      result[d] = values.size() == 1 ? values[0] : values[d];
    return result;
  }
} // namespace regolith
