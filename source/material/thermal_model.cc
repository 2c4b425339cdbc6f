// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/material/thermal_model.h>

namespace regolith::material
{
  void
  ThermalModel::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Heat capacity a",
                      "868",
                      dealii::Patterns::Double(),
                      "a in C_v = a + b T + c/T^2, J/(kg K) (paper: 868).");
    prm.declare_entry("Heat capacity b",
                      "0.1788",
                      dealii::Patterns::Double(),
                      "b in C_v = a + b T + c/T^2, J/(kg K^2) (paper: "
                      "0.1788).");
    prm.declare_entry("Heat capacity c",
                      "-1.83e7",
                      dealii::Patterns::Double(),
                      "c in C_v = a + b T + c/T^2, J K/kg (paper: -1.83e7).");
    prm.declare_entry("Reference temperature",
                      "300",
                      dealii::Patterns::Double(0.),
                      "Temperature in K, > 0, of the reference state "
                      "(rho0, e = 0): Bennu's interior ~250-300 K.");
    prm.declare_entry("Temperature floor",
                      "200",
                      dealii::Patterns::Double(0.),
                      "T_f in K, > 0: below it C_v is held at C_v(T_f) "
                      "(the paper's C_v is negative below 143 K). Must "
                      "give C_v(T_f) > 0.");
  }


  void
  ThermalModel::parse_parameters(dealii::ParameterHandler &prm,
                                 const std::string        &path)
  {
    a                     = prm.get_double("Heat capacity a");
    b                     = prm.get_double("Heat capacity b");
    c                     = prm.get_double("Heat capacity c");
    reference_temperature = prm.get_double("Reference temperature");
    temperature_floor     = prm.get_double("Temperature floor");
    check_input(reference_temperature > 0.,
                path + "/Reference temperature",
                "must be > 0 K");
    check_input(temperature_floor > 0. &&
                  a + b * temperature_floor +
                      c / (temperature_floor * temperature_floor) >
                    0.,
                path + "/Temperature floor",
                "must be > 0 K with C_v(T_floor) > 0");
    // C_v must stay positive above the floor (checked on a grid to 1e5 K).
    for (double T = temperature_floor; T < 1e5; T *= 1.01)
      check_input(a + b * T + c / (T * T) > 0.,
                  path + "/Heat capacity a",
                  "C_v(T) = a + b T + c/T^2 must be > 0 for all T above the "
                  "temperature floor");
  }
} // namespace regolith::material
