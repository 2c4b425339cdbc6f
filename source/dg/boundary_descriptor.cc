// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/dg/boundary_descriptor.h>

namespace regolith::dg
{
  std::string
  boundary_type_names()
  {
    return "reflective wall|outflow|inflow|exact solution|periodic";
  }
} // namespace regolith::dg
