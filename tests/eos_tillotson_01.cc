// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Tillotson, CI/CM chondrite set: the check values of PHYSICS_NOTES §1,
// continuity of P across the region boundaries (eta = 1, E = Eiv, E = Ecv),
// the analytic c^2 against central finite differences of P(rho, E) in all
// four regions and the tension ramp, and the round trip e(rho, p(rho, e)).

#include <regolith/eos/tillotson.h>

#include <cmath>
#include <cstdio>

using regolith::eos::Tillotson;

namespace
{
  double
  pressure(const Tillotson &eos, const double rho, const double E)
  {
    double P, P_rho, P_E;
    eos.pressure_and_derivatives(rho, E, P, P_rho, P_E);
    return P;
  }
} // namespace

int
main()
{
  Tillotson    eos; // CI/CM chondrite, basalt energies
  const double rho0 = eos.rho0;

  std::printf("check values (E = 0):\n");
  std::printf("c(rho0) = %.6g m/s\n", std::sqrt(eos.A / rho0));
  double p, c;
  eos.evaluate(rho0, 0., p, c);
  std::printf("evaluate: c(rho0) = %.6g m/s\n", c);
  std::printf("Pc(1.2 rho0) = %.6g GPa\n", pressure(eos, 1.2 * rho0, 0.) / 1e9);
  std::printf("Pc(1.5 rho0) = %.6g GPa\n", pressure(eos, 1.5 * rho0, 0.) / 1e9);
  std::printf("Pc(0.9 rho0) = %.6g GPa\n", pressure(eos, 0.9 * rho0, 0.) / 1e9);
  eos.evaluate(1.2 * rho0, 0., p, c);
  std::printf("c^2(1.2 rho0) = %.6g m^2/s^2\n", c * c);

  // Without the tension ramp: the minimum of Pc(E = 0) at eta = 0.8.
  Tillotson raw;
  raw.tension_cutoff_start       = 0.;
  raw.sound_speed_floor_fraction = 0.;
  double P, P_rho, P_E;
  raw.pressure_and_derivatives(0.8 * rho0, 0., P, P_rho, P_E);
  std::printf("no cutoff: Pc(0.8 rho0) = %.6g GPa, c^2 = %.6g m^2/s^2\n",
              P / 1e9,
              P_rho + P / (0.64 * rho0 * rho0) * P_E);

  // Continuity: relative jump of P across each boundary.
  const double scale = eos.A;
  double       jump  = 0.;
  for (const double E : {1e5, 3e6, 1e7, 2.5e7})
    jump = std::max(jump,
                    std::abs(pressure(eos, rho0 * (1. + 1e-12), E) -
                             pressure(eos, rho0 * (1. - 1e-12), E)) /
                      scale);
  for (const double eta : {0.7, 0.82, 0.9, 0.99})
    for (const double Eb : {eos.Eiv, eos.Ecv})
      jump = std::max(jump,
                      std::abs(pressure(eos, eta * rho0, Eb * (1. + 1e-12)) -
                               pressure(eos, eta * rho0, Eb * (1. - 1e-12))) /
                        scale);
  std::printf("max relative jump across region boundaries < 1e-9: %s\n",
              jump < 1e-9 ? "yes" : "no");

  // c^2 against finite differences, floor off.
  struct Point
  {
    double eta, E;
  };
  const Point points[] = {{1.3, 2e6},   // region 1
                          {0.9, 1e6},   // region 2
                          {0.83, 1e6},  // region 2, tension ramp
                          {0.9, 1e7},   // region 3 (hybrid)
                          {0.6, 1.2e7}, // region 3
                          {0.9, 3e7},   // region 4
                          {0.5, 5e7}};  // region 4
  for (const auto &pt : points)
    {
      Tillotson t;
      t.sound_speed_floor_fraction = 0.;
      const double rho             = pt.eta * rho0;
      t.pressure_and_derivatives(rho, pt.E, P, P_rho, P_E);
      const double hr = 1e-5 * rho;
      const double he = 1e-5 * pt.E;
      const double Pr_fd =
        (pressure(t, rho + hr, pt.E) - pressure(t, rho - hr, pt.E)) / (2. * hr);
      const double Pe_fd =
        (pressure(t, rho, pt.E + he) - pressure(t, rho, pt.E - he)) / (2. * he);
      const double c2_fd = Pr_fd + P / (rho * rho) * Pe_fd;
      double       pp, cc;
      t.evaluate(rho, pt.E, pp, cc);
      const double c2  = P_rho + P / (rho * rho) * P_E;
      const double err = std::abs(c2 - c2_fd) / std::max(std::abs(c2), 1e4);
      std::printf("region %u eta %.2f E %.3g: c^2 = %.6g m^2/s^2, "
                  "rel. FD error < 1e-6: %s\n",
                  t.region(rho, pt.E),
                  pt.eta,
                  pt.E,
                  c2,
                  err < 1e-6 ? "yes" : "no");
      const double e_back = t.internal_energy(rho, P);
      std::printf("  round trip |e(rho, p) - e|/e < 1e-10: %s\n",
                  std::abs(e_back - pt.E) / pt.E < 1e-10 ? "yes" : "no");
    }

  // Sound-speed floor: c >= 0.5 sqrt(A/rho0) where c^2 < 0.
  eos.evaluate(0.8 * rho0, 0., p, c);
  std::printf("floored c(0.8 rho0, E = 0) = %.6g m/s\n", c);
  return 0;
}
