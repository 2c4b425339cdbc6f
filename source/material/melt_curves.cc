// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/material/melt_curves.h>

#include <sstream>

namespace regolith::material
{
  namespace
  {
    /// A number in error messages, 6 significant digits.
    std::string
    format_number(const double v)
    {
      std::ostringstream s;
      s << v;
      return s.str();
    }
  } // namespace

  void
  MeltCurves::declare_parameters(dealii::ParameterHandler &prm)
  {
    const char *names[] = {"Solidus", "Liquidus"};
    const char *T0[]    = {"1400", "1850"};
    const char *Pr[]    = {"4.25e9", "18.5e9"};
    const char *n[]     = {"3.35", "2.275"};
    for (unsigned int i = 0; i < 2; ++i)
      {
        const std::string s = names[i];
        prm.declare_entry(s + " temperature at zero pressure",
                          T0[i],
                          dealii::Patterns::Double(0.),
                          "T_0 in K, > 0, of T = T_0 (1 + P/P_r)^(1/n).");
        prm.declare_entry(s + " reference pressure",
                          Pr[i],
                          dealii::Patterns::Double(0.),
                          "P_r in Pa, > 0, of T = T_0 (1 + P/P_r)^(1/n).");
        prm.declare_entry(s + " exponent",
                          n[i],
                          dealii::Patterns::Double(0.),
                          "n, dimensionless, > 0, of T = T_0 (1 + "
                          "P/P_r)^(1/n).");
      }
  }


  void
  MeltCurves::parse_parameters(dealii::ParameterHandler &prm,
                               const std::string        &path)
  {
    solidus_T0  = prm.get_double("Solidus temperature at zero pressure");
    solidus_P   = prm.get_double("Solidus reference pressure");
    solidus_n   = prm.get_double("Solidus exponent");
    liquidus_T0 = prm.get_double("Liquidus temperature at zero pressure");
    liquidus_P  = prm.get_double("Liquidus reference pressure");
    liquidus_n  = prm.get_double("Liquidus exponent");
    for (const double v : {solidus_T0, solidus_P, solidus_n})
      check_input(v > 0., path + "/Solidus ...", "all must be > 0");
    for (const double v : {liquidus_T0, liquidus_P, liquidus_n})
      check_input(v > 0., path + "/Liquidus ...", "all must be > 0");
    // The indicator needs T_liq >= T_sol; checked on 0-200 GPa.
    for (double P = 0.; P <= 200e9; P += 1e9)
      check_input(liquidus(P) >= solidus(P),
                  path + "/Liquidus temperature at zero pressure",
                  "the liquidus must lie above the solidus on 0-200 GPa (it "
                  "falls below at " +
                    format_number(P / 1e9) + " GPa)");
  }
} // namespace regolith::material
