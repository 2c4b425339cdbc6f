// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// The granular form of Tillotson (Tension cutoff start = zero = 1,
// Minimum pressure = 0: no tensile cold pressure, the impact target's
// grains at 1400 kg/m^3): the sound speed is continuous at the reference
// density, where a resting aggregate sits. Without the blend below eta = 1
// (Tillotson::granular_sound_speed_blend) it jumps from sqrt(A/rho0) to
// the floor 0.5 sqrt(A/rho0) between the two neighbouring doubles of rho0,
// and the last bit of the density decides the wave speed (the impact runs
// differed between 1 and 2 ranks by up to 30 % after one step). Checked:
// c one ulp below and above rho0 agree to 1e-12; c is the cut form's
// (the floor) from eta = 0.99 down; the pressure is unchanged by the blend
// (continuous, 0 cold part below rho0).

#include <deal.II/base/parameter_handler.h>

#include <regolith/eos/library.h>
#include <regolith/eos/tillotson.h>

#include <cmath>
#include <cstdio>
#include <limits>

using namespace regolith;

int
main()
{
  dealii::ParameterHandler prm;
  eos::declare_parameters(prm);
  prm.parse_input_from_string("set Model = Tillotson\nsubsection Tillotson\n"
                              "set Parameter set = CI/CM chondrite\n"
                              "set Reference density = 1400\n"
                              "set Minimum pressure = 0\n"
                              "set Tension cutoff start = 1\n"
                              "set Tension cutoff zero = 1\nend\n");
  const auto   eos  = eos::create(prm, "Material/Equation of state");
  const auto  &t    = dynamic_cast<const eos::Tillotson &>(*eos);
  const double rho0 = t.rho0, e = 81.8; // 1e5 Pa at rest
  const double below   = std::nextafter(rho0, 0.),
               above   = std::nextafter(rho0, 2. * rho0);
  const double c_below = eos->sound_speed(below, e),
               c_above = eos->sound_speed(above, e);
  std::printf("sqrt(A/rho0) = %.6g m/s, P(rho0, %.1f J/kg) = %.6g Pa\n",
              std::sqrt(t.A / rho0),
              e,
              eos->pressure(rho0, e));
  std::printf("c one ulp below / above rho0: %.10g / %.10g m/s, agree to "
              "1e-12: %s\n",
              c_below,
              c_above,
              std::abs(c_below - c_above) <= 1e-12 * c_above ? "yes" : "no");
  const double floor = t.sound_speed_floor_fraction * std::sqrt(t.A / rho0);
  for (const double eta : {0.999, 0.995, 0.99, 0.98, 0.9})
    std::printf("eta %.3f: c = %.6g m/s (floor %.6g), P = %.6g Pa\n",
                eta,
                eos->sound_speed(eta * rho0, e),
                floor,
                eos->pressure(eta * rho0, e));
  std::printf("c at eta = 0.99 and 0.98 is the floor: %s\n",
              std::abs(eos->sound_speed(0.99 * rho0, e) - floor) <=
                    1e-12 * floor &&
                  std::abs(eos->sound_speed(0.98 * rho0, e) - floor) <=
                    1e-12 * floor ?
                "yes" :
                "no");
  double previous = 0.;
  bool   rising   = true;
  for (unsigned int i = 0; i <= 200; ++i)
    {
      const double c = eos->sound_speed(rho0 * (0.985 + 1e-4 * i), e);
      rising         = rising && c >= previous;
      previous       = c;
    }
  std::printf("c does not fall with rho on [0.985, 1.005] rho0: %s\n",
              rising ? "yes" : "no");
  return 0;
}
