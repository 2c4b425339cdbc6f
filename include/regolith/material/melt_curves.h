// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace regolith::material
{
  /**
   * Solidus and liquidus as Simon–Glatzel curves
   * \f$T_m(P) = T_0 (1 + P/P_r)^{1/n}\f$ (P >= 0; T_0 below), and the melt
   * indicator: 0 below the solidus, 1 above the liquidus, linear in T in
   * between. The defaults are an assumption (doc/materials.md): 1-bar
   * chondritic values (1400 K, 1850 K; PHYSICS_NOTES §5) joined to the
   * Andrault et al. (2011) chondritic-mantle curves at 25–100 GPa.
   */
  class MeltCurves
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm, const std::string &path);

    double
    solidus(const double P) const
    {
      return curve(solidus_T0, solidus_P, solidus_n, P);
    }

    double
    liquidus(const double P) const
    {
      return curve(liquidus_T0, liquidus_P, liquidus_n, P);
    }

    /// Melt indicator in [0, 1].
    double
    melt_fraction(const double P, const double T) const
    {
      const double Ts = solidus(P), Tl = liquidus(P);
      if (T <= Ts)
        return 0.;
      if (T >= Tl)
        return 1.;
      return (T - Ts) / (Tl - Ts);
    }

    double solidus_T0  = 1400.;  ///< K
    double solidus_P   = 4.25e9; ///< Pa
    double solidus_n   = 3.35;   ///< dimensionless
    double liquidus_T0 = 1850.;  ///< K
    double liquidus_P  = 18.5e9; ///< Pa
    double liquidus_n  = 2.275;  ///< dimensionless

  private:
    static double
    curve(const double T0, const double Pr, const double n, const double P)
    {
      return T0 * std::pow(1. + std::max(P, 0.) / Pr, 1. / n);
    }
  };
} // namespace regolith::material
