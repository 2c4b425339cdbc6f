// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/material/von_mises.h>

namespace regolith::material
{
  void
  VonMisesParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Shear modulus",
                      "77e9",
                      dealii::Patterns::Double(0.),
                      "G in Pa, > 0 (steel: 77-80 GPa).");
    prm.declare_entry("Yield strength",
                      "1e9",
                      dealii::Patterns::Double(0.),
                      "Von Mises yield stress Y in Pa, >= 0 (steel: "
                      "0.8-1.5 GPa).");
  }


  void
  VonMisesParameters::parse_parameters(dealii::ParameterHandler &prm,
                                       const std::string        &path)
  {
    shear_modulus  = prm.get_double("Shear modulus");
    yield_strength = prm.get_double("Yield strength");
    check_input(shear_modulus > 0., path + "/Shear modulus", "must be > 0 Pa");
    check_input(yield_strength >= 0.,
                path + "/Yield strength",
                "must be >= 0 Pa");
  }
} // namespace regolith::material
