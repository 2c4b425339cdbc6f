// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/physics/numerical_flux.h>

namespace regolith::physics
{
  NumericalFlux
  parse_numerical_flux(const std::string &name)
  {
    if (name == "local Lax-Friedrichs")
      return NumericalFlux::local_lax_friedrichs;
    if (name == "HLLC")
      return NumericalFlux::hllc;
    throw InputError("unknown numerical flux '" + name +
                     "'; accepted: " + numerical_flux_names());
  }

  std::string
  numerical_flux_names()
  {
    return "local Lax-Friedrichs|HLLC";
  }
} // namespace regolith::physics
