// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/eos/ideal_gas.h>

namespace regolith::eos
{
  IdealGas::IdealGas(const double gamma, const double cv)
    : gamma(gamma)
    , cv(cv)
  {}

  void
  IdealGas::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Gamma",
                      "1.4",
                      dealii::Patterns::Double(1.),
                      "Ratio of specific heats (dimensionless), > 1.");
    prm.declare_entry("Specific heat at constant volume",
                      "717.5",
                      dealii::Patterns::Double(0.),
                      "c_v in J/(kg K), > 0; used only for temperature "
                      "output (air: 717.5).");
  }

  void
  IdealGas::parse_parameters(dealii::ParameterHandler &prm,
                             const std::string        &path)
  {
    gamma = prm.get_double("Gamma");
    cv    = prm.get_double("Specific heat at constant volume");
    check_input(gamma > 1., path + "/Gamma", "must be > 1");
    check_input(cv > 0.,
                path + "/Specific heat at constant volume",
                "must be > 0");
  }
} // namespace regolith::eos
