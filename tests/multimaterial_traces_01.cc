// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Unresolved materials in MultiMaterialSystem (alpha_min = 1e-12: present
// from 1e-10, resolved from 1e-8), steel (Mie-Gruneisen, no tension) in a
// gas (ideal gas 5/3, 1e-3 kg/m^3, 1e5 Pa):
//  1. wave speeds: steel 1.5 % compressed on its cold curve (e - e_min =
//     1e-5 J/kg, 0.8 GPa), resolved (a = 0.3): its positivity wave speed
//     is raised by at most Wave speed raise limit (4) times its sound
//     speed; the same point unresolved (a = 1e-9) is not raised at all;
//  2. relax(): a present, unresolved steel trace (a = 5e-9) expanded to
//     10 kg/m^3 is held at rho0 / 2 (Trace density ratio 2), at the gas's
//     pressure; its volume comes from the gas (sum a = 1), mass kept
//     exactly, sum a_k rho_k e_k equal to the mixture's internal energy.
#include <regolith/physics/multimaterial_system.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include "multimaterial_common.h"

using namespace regolith;
using multimaterial_test::make_eos;

namespace
{
  using System = physics::MultiMaterialSystem<1, 2>;

  /// A state of gas and steel at rest: volume fractions, densities and
  /// specific energies.
  System::StateTensor
  make_state(const double *a, const double *rho, const double *e)
  {
    System::StateTensor w;
    for (unsigned int m = 0; m < 2; ++m)
      {
        w[System::first_volume_fraction + m] = a[m];
        w[System::first_partial_density + m] = a[m] * rho[m];
        w[System::first_partial_energy + m]  = a[m] * rho[m] * e[m];
        w[0] += a[m] * rho[m];
        w[2] += a[m] * rho[m] * e[m];
      }
    return w;
  }
} // namespace

int
main()
{
  physics::MaterialList materials;
  materials.names = {"gas", "steel"};
  materials.eos   = {make_eos(multimaterial_test::monatomic_gas),
                     make_eos(multimaterial_test::steel_without_tension)};
  materials.minimum_volume_fraction = 1e-12;
  materials.exact_relaxation        = true;
  materials.set_energy_floors();
  const System system(materials);
  system.reserve(1);
  bool ok = true;

  const double e_gas = materials.eos[0]->internal_energy(1e-3, 1e5);
  const double rho_s = 7950.;
  const double e_s   = materials.eos[1]->minimum_internal_energy(rho_s) + 1e-5;

  // 1. Wave speeds.
  for (const double a_steel : {0.3, 1e-9})
    {
      const double a[2] = {1. - a_steel, a_steel}, rho[2] = {1e-3, rho_s};
      const double e[2]        = {e_gas, e_s};
      System::StateTensor    w = make_state(a, rho, e);
      System::Thermodynamics thermo;
      thermo.resize(1);
      System::Number p, c;
      system.closure(
        1,
        [&](const unsigned int) { return w; },
        thermo,
        &p,
        &c);
      const double c_steel = thermo.c_k[1][0][0];
      double       bound   = 0.;
      {
        double r = rho_s, en = e_s, ps = thermo.p_k[1][0][0], cs = c_steel;
        materials.eos[1]->positivity_wave_speed(1, &r, &en, &ps, &cs);
        bound = cs;
      }
      system.raise_to_wave_speed_bound(1, thermo, &p, &c);
      const double raised = thermo.c_k[1][0][0];
      std::cout << std::setprecision(4) << "1. steel at a = " << a_steel
                << ", p = " << thermo.p_k[1][0][0] << " Pa: sound speed "
                << c_steel << " m/s, bound " << bound << " m/s, used " << raised
                << " m/s\n";
      ok =
        ok && bound > 100. * c_steel &&
        (a_steel > 1e-8 ? std::abs(raised - 4. * c_steel) <= 1e-12 * c_steel :
                          raised == c_steel);
    }

  // 2. An expanded, unresolved steel trace through relax().
  {
    const double a[2]   = {1. - 5e-9, 5e-9};
    const double rho[2] = {1e-3, 10.};
    const double e[2]   = {e_gas, materials.eos[1]->internal_energy(10., 1e5)};
    System::StateTensor       w      = make_state(a, rho, e);
    const System::StateTensor before = w;
    system.relax(1, &w);
    const double a_s = w[System::first_volume_fraction + 1][0];
    const double m_s = w[System::first_partial_density + 1][0];
    const double r   = m_s / a_s;
    const double p_s =
      materials.eos[1]->pressure(r,
                                 w[System::first_partial_energy + 1][0] / m_s);
    const double sum_a = w[System::first_volume_fraction][0] + a_s;
    const double sum_e = w[System::first_partial_energy][0] +
                         w[System::first_partial_energy + 1][0];
    const double rho0 = materials.eos[1]->reference_density();
    std::cout << "2. steel trace at 10 kg/m^3: after relax() at " << r
              << " kg/m^3 (rho0 / 2 = " << rho0 / 2. << "), p = " << p_s
              << " Pa, |sum a - 1| "
              << (std::abs(sum_a - 1.) < 1e-15 ? "< 1e-15" : "too large")
              << ", |sum a_k rho_k e_k - rho e| / rho e "
              << (std::abs(sum_e - w[2][0]) < 1e-12 * w[2][0] ? "< 1e-12" :
                                                                "too large")
              << '\n';
    ok = ok && std::abs(r - rho0 / 2.) < 1e-9 * rho0 &&
         std::abs(p_s - 1e5) < 1e-6 * 1e5 && std::abs(sum_a - 1.) < 1e-15 &&
         m_s == before[System::first_partial_density + 1][0] &&
         std::abs(sum_e - w[2][0]) < 1e-12 * w[2][0];
  }

  std::cout << (ok ? "OK" : "FAILED") << '\n';
  return ok ? 0 : 1;
}
