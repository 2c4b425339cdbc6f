// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// The energy reset and pressure relaxation of MultiMaterialSystem::relax()
// at one point of steel (Mie-Gruneisen, 7870 kg/m^3) and a tenuous gas
// (ideal gas 5/3, 1e-3 kg/m^3), half and half by volume, both at 1e5 Pa,
// moving at 5 km/s, whose total energy holds 1e-4 of the kinetic energy
// more than the materials' energies (9.8e6 J/m^3, what a mixed cell's
// numerical dissipation leaves there).
// For both ways of sharing that energy (Multi-material/Energy reset):
// masses and the mixture energy kept (to 1e-12), volume fractions summing
// to one, both pressures equal within the relaxation tolerance. Then:
//  - mass: each material takes the same specific energy, so the gas, with
//    1.3e-7 of the mass, takes 1.3e-7 of the energy; the steel's expansion
//    then compresses it nearly isentropically: its entropy function
//    p/rho^gamma changes by less than 1 %;
//  - isobaric: the energy is shared to move both pressures alike, which
//    puts most of it into the gas (a_k/Gamma_k: 0.75 against 0.25): its
//    p/rho^gamma grows more than tenfold.
// Then a cavitated steel trace in the gas (below): Relaxation =
// equilibrium closes it to the common pressure in one call (to 1e-8), the
// linearized steps do not (their pressures still differ by more than 1 %).
#include <regolith/physics/multimaterial_system.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include "multimaterial_common.h"

using namespace regolith;
using multimaterial_test::make_eos;

int
main()
{
  using System = physics::MultiMaterialSystem<1, 2>;
  physics::MaterialList materials;
  materials.names       = {"gas", "steel"};
  materials.eos         = {make_eos(multimaterial_test::monatomic_gas),
                           make_eos("set Model = Mie-Gruneisen\n")};
  const double rho_k[2] = {1e-3, 7870.}, alpha[2] = {0.5, 0.5}, u = -5000.;
  double       e_k[2];
  for (unsigned int m = 0; m < 2; ++m)
    e_k[m] = materials.eos[m]->internal_energy(rho_k[m], 1e5);
  const double rho     = alpha[0] * rho_k[0] + alpha[1] * rho_k[1];
  const double kinetic = 0.5 * rho * u * u;
  const double rest    = 1e-4 * kinetic;

  bool ok = true;
  for (const auto mode : {physics::MaterialList::EnergyReset::mass,
                          physics::MaterialList::EnergyReset::isobaric})
    {
      materials.energy_reset = mode;
      // Measured from steel's floor (e_min = -134.7 kJ/kg; it has -64.4
      // kJ/kg here) the internal energy is 5.7e-3 of the total, above the
      // dual-energy switch's 1e-3: the energies are reset.
      materials.set_energy_floors();
      const System system(materials);
      system.reserve(1);
      System::StateTensor w;
      w[0]          = rho;
      w[1]          = rho * u;
      double energy = kinetic + rest;
      for (unsigned int m = 0; m < 2; ++m)
        {
          w[System::first_volume_fraction + m] = alpha[m];
          w[System::first_partial_density + m] = alpha[m] * rho_k[m];
          w[System::first_partial_energy + m]  = alpha[m] * rho_k[m] * e_k[m];
          energy += alpha[m] * rho_k[m] * e_k[m];
        }
      w[2]                             = energy;
      const System::StateTensor before = w;
      system.relax(1, &w);

      double sum_alpha = 0., sum_energy = 0., p[2], c[2], r[2];
      for (unsigned int m = 0; m < 2; ++m)
        {
          const double a_k = w[System::first_volume_fraction + m][0];
          const double m_k = w[System::first_partial_density + m][0];
          r[m]             = m_k / a_k;
          const double e   = w[System::first_partial_energy + m][0] / m_k;
          materials.eos[m]->pressure_and_sound_speed(1,
                                                     &r[m],
                                                     &e,
                                                     &p[m],
                                                     &c[m]);
          sum_alpha += a_k;
          sum_energy += w[System::first_partial_energy + m][0];
          ok = ok && m_k == before[System::first_partial_density + m][0];
        }
      const double mixture = w[2][0] - 0.5 * w[1][0] * w[1][0] / w[0][0];
      const double energy_error =
        std::abs(sum_energy - mixture) / (kinetic + rest);
      const double bulk           = r[1] * c[1] * c[1];
      const double pressure_error = std::abs(p[1] - p[0]) / bulk;
      const double gamma          = 5. / 3.;
      const double entropy_ratio =
        (p[0] / std::pow(r[0], gamma)) / (1e5 / std::pow(rho_k[0], gamma));
      const bool by_mass = mode == physics::MaterialList::EnergyReset::mass;
      std::cout << (by_mass ? "mass" : "isobaric") << ": |sum e_k - rho e| "
                << (energy_error < 1e-12 ? "< 1e-12" : "too large")
                << ", |sum a_k - 1| "
                << (std::abs(sum_alpha - 1.) < 1e-14 ? "< 1e-14" : "too large")
                << ", |p_steel - p_gas| / K_steel "
                << (pressure_error < 1e-8 ? "< 1e-8" : "too large") << '\n'
                << std::setprecision(4) << "  p = " << p[0] << " Pa"
                << ", gas p/rho^gamma grew by " << entropy_ratio << '\n';
      ok = ok && energy_error < 1e-12 && std::abs(sum_alpha - 1.) < 1e-14 &&
           pressure_error < 1e-8 && w[0][0] == rho && w[1][0] == rho * u &&
           (by_mass ? entropy_ratio < 1.01 : entropy_ratio > 10.);
    }

  // A cavitated steel trace: steel under a tension cut-off (no tension, as
  // in the impact prm) expanded to 1500 kg/m^3 at 1e3 Pa, a_steel = 1e-3,
  // in the gas at 1e5 Pa, at rest. The linearized steps see the sound
  // speed floor (0.1 c0) and move it little; Relaxation = equilibrium
  // finds the common pressure (the expanded steel is a Gamma_0 = 2 gas
  // under its EOS, so it closes to about 2400 kg/m^3, not to rho0).
  materials.eos[1]       = make_eos(multimaterial_test::steel_without_tension);
  materials.energy_reset = physics::MaterialList::EnergyReset::isobaric;
  materials.set_energy_floors();
  for (const bool exact : {false, true})
    {
      materials.exact_relaxation = exact;
      const System system(materials);
      system.reserve(1);
      const double        r0[2] = {1e-3, 1500.}, a0[2] = {1. - 1e-3, 1e-3};
      const double        p_start[2] = {1e5, 1e3};
      System::StateTensor w;
      double              energy = 0.;
      for (unsigned int m = 0; m < 2; ++m)
        {
          const double e = materials.eos[m]->internal_energy(r0[m], p_start[m]);
          w[System::first_volume_fraction + m] = a0[m];
          w[System::first_partial_density + m] = a0[m] * r0[m];
          w[System::first_partial_energy + m]  = a0[m] * r0[m] * e;
          energy += a0[m] * r0[m] * e;
        }
      w[0] = a0[0] * r0[0] + a0[1] * r0[1];
      w[2] = energy;
      system.relax(1, &w);
      double p[2], r[2], sum_energy = 0.;
      for (unsigned int m = 0; m < 2; ++m)
        {
          const double a_k = w[System::first_volume_fraction + m][0];
          const double m_k = w[System::first_partial_density + m][0];
          r[m]             = m_k / a_k;
          p[m] =
            materials.eos[m]->pressure(r[m],
                                       w[System::first_partial_energy + m][0] /
                                         m_k);
          sum_energy += w[System::first_partial_energy + m][0];
        }
      const double gap = std::abs(p[1] - p[0]) / p[0];
      std::cout << (exact ? "equilibrium" : "linearized")
                << ": cavitated steel at " << std::setprecision(4) << r[1]
                << " kg/m^3, |p_steel - p_gas| / p_gas "
                << (gap < 1e-8 ? "< 1e-8" : "> 1e-8") << ", energy kept: "
                << (std::abs(sum_energy - energy) <= 1e-12 * std::abs(energy) ?
                      "yes" :
                      "no")
                << '\n';
      ok = ok && std::abs(sum_energy - energy) <= 1e-12 * std::abs(energy) &&
           (exact ? gap < 1e-8 && r[1] > 2000. : gap > 1e-2);
    }
  std::cout << (ok ? "OK" : "FAILED") << '\n';
  return ok ? 0 : 1;
}
