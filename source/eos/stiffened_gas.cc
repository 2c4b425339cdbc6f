// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/eos/stiffened_gas.h>

namespace regolith::eos
{
  StiffenedGas::StiffenedGas(const double gamma,
                             const double pi,
                             const double cv)
    : gamma(gamma)
    , pi(pi)
    , cv(cv)
  {}

  void
  StiffenedGas::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Gamma",
                      "4.4",
                      dealii::Patterns::Double(1.),
                      "Ratio of specific heats (dimensionless), > 1 "
                      "(water: 4.4).");
    prm.declare_entry("Reference pressure",
                      "6e8",
                      dealii::Patterns::Double(0.),
                      "Stiffening pressure pi in Pa, >= 0 (water: 6e8; 0 "
                      "gives the ideal gas).");
    prm.declare_entry("Specific heat at constant volume",
                      "1816",
                      dealii::Patterns::Double(0.),
                      "c_v in J/(kg K), > 0; used only for temperature "
                      "output (water: 1816).");
  }

  void
  StiffenedGas::parse_parameters(dealii::ParameterHandler &prm,
                                 const std::string        &path)
  {
    gamma = prm.get_double("Gamma");
    pi    = prm.get_double("Reference pressure");
    cv    = prm.get_double("Specific heat at constant volume");
    check_input(gamma > 1., path + "/Gamma", "must be > 1");
    check_input(pi >= 0., path + "/Reference pressure", "must be >= 0");
    check_input(cv > 0.,
                path + "/Specific heat at constant volume",
                "must be > 0");
  }
} // namespace regolith::eos
