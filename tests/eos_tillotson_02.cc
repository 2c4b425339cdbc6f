// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Tillotson through the EOS library (as the solvers see it): every named
// parameter set builds, a coefficient given in the prm overrides its set,
// the pressure floor and the sound-speed floor act, the batched double and
// VectorizedNumber calls agree with the scalar ones, and
// internal_energy() inverts pressure().

#include <deal.II/base/parameter_handler.h>

#include <regolith/eos/library.h>
#include <regolith/eos/tillotson.h>

#include <cmath>
#include <cstdio>

using namespace regolith;

namespace
{
  std::unique_ptr<eos::EquationOfState>
  make(const std::string &settings)
  {
    dealii::ParameterHandler prm;
    eos::declare_parameters(prm);
    prm.parse_input_from_string("set Model = Tillotson\nsubsection "
                                "Tillotson\n" +
                                settings + "\nend\n");
    return eos::create(prm, "Material/Equation of state");
  }
} // namespace

int
main()
{
  for (const char *set :
       {"CI/CM chondrite", "basalt", "granite", "iron", "water"})
    {
      const auto   e   = make(std::string("set Parameter set = ") + set);
      const auto  &t   = dynamic_cast<const eos::Tillotson &>(*e);
      const double rho = 1.3 * t.rho0;
      std::printf("%-16s rho0 %6.0f: P(1.3 rho0, 1 MJ/kg) = %.6g GPa, c = "
                  "%.6g m/s\n",
                  set,
                  t.rho0,
                  e->pressure(rho, 1e6) / 1e9,
                  e->sound_speed(rho, 1e6));
    }

  const auto  g = make("set Parameter set = granite\nset A = 20e9");
  const auto &t = dynamic_cast<const eos::Tillotson &>(*g);
  std::printf("granite with A overridden: A = %.6g Pa, B = %.6g Pa\n",
              t.A,
              t.B);

  const auto floored =
    make("set Minimum pressure = 0\nset Tension cutoff start = 0");
  std::printf("P(0.9 rho0, 0) with P_min = 0: %.6g Pa\n",
              floored->pressure(0.9 * 2500., 0.));
  std::printf(
    "c(0.79 rho0, 0) floored at 0.5 sqrt(A/rho0) = %.6g m/s: %.6g "
    "m/s\n",
    0.5 * std::sqrt(24.2e9 / 2500.),
    make("set Tension cutoff start = 0")->sound_speed(0.79 * 2500., 0.));

  // Batched calls agree with the scalar kernel.
  const auto   cicm      = make("");
  const double rho[4]    = {2000., 2400., 2700., 3500.};
  const double energy[4] = {3e6, 1e7, 2e5, 2.5e7};
  double       p[4], c[4];
  cicm->pressure_and_sound_speed(4, rho, energy, p, c);
  bool same = true, inverse = true;
  for (unsigned int i = 0; i < 4; ++i)
    {
      VectorizedNumber r = rho[i], e = energy[i], pv, cv;
      cicm->pressure_and_sound_speed(1, &r, &e, &pv, &cv);
      same = same && pv[0] == p[i] && cv[0] == c[i] &&
             p[i] == cicm->pressure(rho[i], energy[i]);
      inverse = inverse && std::abs(cicm->internal_energy(rho[i], p[i]) -
                                    energy[i]) < 1e-9 * energy[i];
    }
  std::printf("batched double, VectorizedNumber and scalar calls agree: %s\n",
              same ? "yes" : "no");
  std::printf("internal_energy(rho, p(rho, e)) = e to 1e-9: %s\n",
              inverse ? "yes" : "no");
  std::printf("admissible (2500, 0): %s, (2500, -1e9): %s\n",
              cicm->is_admissible(2500., 0.) ? "yes" : "no",
              cicm->is_admissible(2500., -1e9) ? "yes" : "no");
  return 0;
}
