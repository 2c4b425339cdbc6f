// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// The paper's heat capacity C_v = a + bT + c/T^2 (defaults of the thermal
// model): the values of PHYSICS_NOTES §5 (C_v, e_th(T), T(e_th) with
// T_r = 300 K), the zero of C_v at 143.11 K, the round trip T(e_th(T)) = T
// above and below the 200 K floor, monotonicity of e_th, and the melt
// indicator of the default solidus/liquidus.

#include <regolith/material/melt_curves.h>
#include <regolith/material/thermal_model.h>

#include <cmath>
#include <cstdio>

using namespace regolith::material;

int
main()
{
  const ThermalModel t;
  std::printf("C_v(300) = %.5g, C_v(1000) = %.5g, C_v(200) = %.4g J/kg/K\n",
              t.heat_capacity(300.),
              t.heat_capacity(1000.),
              t.heat_capacity(200.));
  // Zero of C_v by bisection on the formula (b T^3 + a T^2 + c = 0).
  double lo = 100., hi = 200.;
  for (unsigned int i = 0; i < 100; ++i)
    {
      const double T                                 = 0.5 * (lo + hi);
      (t.a + t.b * T + t.c / (T * T) > 0. ? hi : lo) = T;
    }
  std::printf("C_v = 0 at T* = %.5g K\n", lo);
  for (const double T : {500., 1000., 1500., 2000.})
    std::printf("e_th(%.0f K) = %.5g J/kg\n", T, t.thermal_energy(T));
  for (const double e : {1e5, 1e6, 2e6})
    std::printf("T(%.0e J/kg) = %.6g K\n", e, t.temperature(e));

  double worst    = 0.;
  bool   monotone = true;
  for (double T = 1.; T < 2e4; T *= 1.05)
    {
      worst =
        std::max(worst, std::abs(t.temperature(t.thermal_energy(T)) - T) / T);
      monotone = monotone && t.thermal_energy(T * 1.05) > t.thermal_energy(T);
    }
  std::printf("round trip 1 K to 20000 K, rel. error < 1e-12: %s\n",
              worst < 1e-12 ? "yes" : "no");
  std::printf("e_th strictly increasing: %s\n", monotone ? "yes" : "no");

  const MeltCurves m;
  for (const double P : {0., 5e9, 25e9, 100e9})
    std::printf("P = %5.1f GPa: solidus %.5g K, liquidus %.5g K\n",
                P / 1e9,
                m.solidus(P),
                m.liquidus(P));
  std::printf("melt fraction at 0 GPa: 1300 K %.3g, 1625 K %.3g, 2000 K "
              "%.3g\n",
              m.melt_fraction(0., 1300.),
              m.melt_fraction(0., 1625.),
              m.melt_fraction(0., 2000.));
  return 0;
}
