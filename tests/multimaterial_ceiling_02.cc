// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Multi-material/Energy above ceiling = kept: what the background gas holds
// above its Maximum specific internal energy goes to the point's resolved
// materials instead of leaving the mixture (the standoff burst lost 58 % of
// its deposit to the ceiling in 0.85 ms with `removed`, doc/standoff.md).
// At one point, through MultiMaterialSystem::relax() (equilibrium
// relaxation, gas ideal 5/3 at 1e-3 kg/m^3 with a ceiling of 3e8 J/kg, steel
// Mie-Gruneisen), against the same relax() without ceilings:
//  - gas and steel half and half, the gas with 4.5e8 J/kg: the gas holds
//    the ceiling, rho E is unchanged (to 1e-13), the steel took exactly the
//    gas's excess (to 1e-12 of it), sum a_k rho_k e_k = rho e to 1e-12;
//  - the steel (at 1e9 Pa, a positive energy) with a ceiling of its own,
//    half the excess above its energy:
//    it takes what it has room for, and rho E loses the other half (1e-12);
//  - the gas alone (steel at the floor 1e-12, not resolved): nothing takes
//    the excess, and rho E loses m_gas (e - ceiling) as with `removed`.
#include <regolith/physics/multimaterial_system.h>

#include <iomanip>

#include "multimaterial_common.h"

using namespace regolith;
using multimaterial_test::make_eos;

namespace
{
  using System = physics::MultiMaterialSystem<1, 2>;

  System::StateTensor
  point_state(const physics::MaterialList &materials,
              const double                 alpha_gas,
              const double                 e_gas,
              const double                 p_steel = 1e5)
  {
    const double        rho_k[2] = {1e-3, 7870.};
    const double        alpha[2] = {alpha_gas, 1. - alpha_gas};
    const double        e_k[2]   = {e_gas,
                                    materials.eos[1]->internal_energy(rho_k[1],
                                                             p_steel)};
    System::StateTensor w;
    double              rho = 0., energy = 0.;
    for (unsigned int m = 0; m < 2; ++m)
      {
        w[System::first_volume_fraction + m] = alpha[m];
        w[System::first_partial_density + m] = alpha[m] * rho_k[m];
        w[System::first_partial_energy + m]  = alpha[m] * rho_k[m] * e_k[m];
        rho += alpha[m] * rho_k[m];
        energy += alpha[m] * rho_k[m] * e_k[m];
      }
    w[0] = rho;
    w[1] = 0.;
    w[2] = energy;
    return w;
  }
} // namespace


int
main()
{
  physics::MaterialList materials;
  materials.names = {"gas", "steel"};
  materials.eos   = {make_eos(multimaterial_test::monatomic_gas),
                     make_eos("set Model = Mie-Gruneisen\n")};
  materials.minimum_volume_fraction = 1e-12;
  materials.exact_relaxation        = true;
  materials.energy_reset            = physics::MaterialList::EnergyReset::mass;
  materials.set_energy_floors();
  const System plain(materials);
  plain.reserve(1);
  const double ceiling          = 3e8;
  materials.energy_ceilings     = {ceiling, 0.};
  materials.ceiling_energy_kept = true;
  const System system(materials);
  system.reserve(1);
  std::cout << std::boolalpha;

  // Without ceilings: the gas's excess and the steel's energy after relax().
  System::StateTensor v = point_state(materials, 0.5, 4.5e8);
  plain.relax(1, &v);
  const double m_gas   = v[System::first_partial_density][0];
  const double m_steel = v[System::first_partial_density + 1][0];
  const double excess  = v[System::first_partial_energy][0] - m_gas * ceiling;
  const double steel   = v[System::first_partial_energy + 1][0];
  std::cout << "excess above the ceiling > 0: " << (excess > 0.) << '\n';
  if (std::getenv("MULTIMATERIAL_VALUES"))
    std::cout << std::setprecision(10) << "  excess " << excess
              << " J/m^3, steel " << steel << " J/m^3\n";

  {
    System::StateTensor w = point_state(materials, 0.5, 4.5e8);
    system.relax(1, &w);
    const double e_gas = w[System::first_partial_energy][0] / m_gas;
    const double sum   = w[System::first_partial_energy][0] +
                       w[System::first_partial_energy + 1][0];
    std::cout << "kept: gas at the ceiling "
              << (std::abs(e_gas - ceiling) <= 1e-14 * ceiling)
              << ", rho E unchanged "
              << (std::abs(w[2][0] - v[2][0]) <= 1e-13 * std::abs(v[2][0]))
              << ", steel took the excess "
              << (std::abs(w[System::first_partial_energy + 1][0] - steel -
                           excess) <= 1e-12 * excess)
              << ", sum a_k rho_k e_k = rho e to 1e-12 "
              << (std::abs(sum - w[2][0]) <= 1e-12 * std::abs(w[2][0])) << '\n';
  }
  {
    // Steel at 1e9 Pa (a positive energy, which a ceiling can bound), its
    // ceiling half the gas's excess above its energy after relax().
    System::StateTensor r = point_state(materials, 0.5, 4.5e8, 1e9);
    plain.relax(1, &r);
    const double m_s  = r[System::first_partial_density + 1][0];
    const double over = r[System::first_partial_energy][0] -
                        r[System::first_partial_density][0] * ceiling;
    const double          hot     = r[System::first_partial_energy + 1][0];
    physics::MaterialList limited = materials;
    limited.energy_ceilings[1]    = (hot + 0.5 * over) / m_s;
    const System with_room(limited);
    with_room.reserve(1);
    System::StateTensor w = point_state(limited, 0.5, 4.5e8, 1e9);
    with_room.relax(1, &w);
    std::cout << "steel with room for half: positive energy " << (hot > 0.)
              << ", steel at its ceiling "
              << (std::abs(w[System::first_partial_energy + 1][0] - hot -
                           0.5 * over) <= 1e-12 * hot)
              << ", rho E lost the other half "
              << (std::abs(r[2][0] - w[2][0] - 0.5 * over) <= 1e-12 * hot)
              << '\n';
    if (std::getenv("MULTIMATERIAL_VALUES"))
      std::cout << std::setprecision(10) << "  excess " << over
                << " J/m^3, steel " << hot << " J/m^3\n";
  }
  {
    System::StateTensor w      = point_state(materials, 1. - 1e-12, 4.5e8);
    const auto          before = w;
    system.relax(1, &w);
    const double m_alone = w[System::first_partial_density][0];
    std::cout << "alone: rho E lost m (e - ceiling) to 1e-12 "
              << (std::abs(before[2][0] - w[2][0] -
                           m_alone * (4.5e8 - ceiling)) <=
                  1e-12 * std::abs(before[2][0]))
              << '\n';
  }
}
