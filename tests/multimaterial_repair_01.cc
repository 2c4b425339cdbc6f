// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// MultiMaterialSystem::repair_mean() on cell means of the 2D impact's
// materials: a gas (ideal gas 5/3, 1e-3 kg/m^3, 1e5 Pa), CI/CM Tillotson
// regolith and Mie-Gruneisen steel (both without tension), alpha_min =
// 1e-12, so that a material is present from 1e-10 and resolved from 1e-8.
//  1. the state the 2D impact stopped on: a steel trace at a = 1.6e-10,
//     7950 kg/m^3, e = -132.6 kJ/kg (below its e_min) in the gas at
//     5 km/s. Repaired: admissible; steel 1.5 % compressed cannot be at
//     1e5 Pa above its cold curve, so it goes to rho0, at the gas's
//     pressure before the repair (to 1e-9; the gas then pays the steel's
//     energy),
//     rho, rho u, rho E and every mass unchanged bitwise, the materials'
//     energies summing to what they summed to before (to 1e-12 of the
//     internal energy);
//  2. a trace present by volume with a negative mass: it becomes absent
//     (a = alpha_min), its volume goes to the largest material, sum a = 1;
//  3. a resolved steel compressed above rho0 below its cold curve (the
//     state the 2D impact stopped on at 0.30 ms: 2 % of a cell at 1.18
//     rho0, e = -64 kJ/kg, with gas and expanded regolith at 5 km/s):
//     expanded to the gas's pressure, the gas giving the volume and taking
//     the work p dV: admissible, conserved components and masses bitwise,
//     sum a_k and sum a_k rho_k e_k kept, rho0 < rho_steel < 9300 kg/m^3;
//     and one that cannot be (steel at a = 1e-3 with e below e_min(rho0)):
//     not repaired (false, the mean unchanged), left to the guard;
//  4. a steel trace expanded to 10 kg/m^3 is held at rho0 / 2, its volume
//     given back to the gas;
//  5. an admissible mean is left alone (false);
//  6. a trace just below the presence fraction with an energy below its
//     e_min (present at a point by round-off) is repaired too;
//  7. steel absent by volume (a = alpha_min) with 99.96 % of a gas cell's
//     mass at 10.5 km/s (the 2D impact's stop at 0.24 ms: the gas, alone
//     present, would take the mixture's internal energy, negative): given
//     the volume of rho0 from the gas at its own energy, then admissible,
//     conserved components and masses bitwise, sum a_k and sum a_k rho_k
//     e_k kept.
#include <regolith/physics/multimaterial_system.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include "multimaterial_common.h"

using namespace regolith;
using multimaterial_test::make_eos;

namespace
{
  using System                        = physics::MultiMaterialSystem<2, 3>;
  constexpr unsigned int n_components = System::n_components;

  /// A mean of the three materials moving at (0, u): volume fractions,
  /// densities and specific energies per material; no dissipated energy.
  void
  make_state(const double *a,
             const double *rho,
             const double *e,
             const double  u,
             double       *w)
  {
    for (unsigned int c = 0; c < n_components; ++c)
      w[c] = 0.;
    double mass = 0., internal = 0.;
    for (unsigned int m = 0; m < 3; ++m)
      {
        w[System::first_volume_fraction + m] = a[m];
        w[System::first_partial_density + m] = a[m] * rho[m];
        w[System::first_partial_energy + m]  = a[m] * rho[m] * e[m];
        mass += a[m] * rho[m];
        internal += a[m] * rho[m] * e[m];
      }
    w[0] = mass;
    w[2] = mass * u;
    w[3] = internal + 0.5 * mass * u * u;
  }

  /// rho, rho u, rho E and every partial density bitwise as @p before.
  bool
  conserved_kept(const double *w, const double *before)
  {
    bool kept = true;
    for (const unsigned int c : {0u, 1u, 2u, 3u})
      kept = kept && w[c] == before[c];
    for (unsigned int m = 0; m < 3; ++m)
      kept = kept && w[System::first_partial_density + m] ==
                       before[System::first_partial_density + m];
    return kept;
  }

  /// Material @p m's pressure from its own density and energy in @p w.
  double
  pressure_of(const physics::MaterialList &materials,
              const unsigned int           m,
              const double                *w)
  {
    return materials.eos[m]->pressure(w[System::first_partial_density + m] /
                                        w[System::first_volume_fraction + m],
                                      w[System::first_partial_energy + m] /
                                        w[System::first_partial_density + m]);
  }

  double
  sum_of(const double *w, const unsigned int first)
  {
    return w[first] + w[first + 1] + w[first + 2];
  }
} // namespace

int
main()
{
  physics::MaterialList materials;
  materials.names = {"gas", "regolith", "steel"};
  materials.eos   = {make_eos(multimaterial_test::monatomic_gas),
                     make_eos("set Model = Tillotson\n"
                              "subsection Tillotson\n"
                              "  set Parameter set = CI/CM chondrite\n"
                              "  set Minimum pressure = 0\n"
                              "  set Tension cutoff start = 1\n"
                              "  set Tension cutoff zero = 1\n"
                              "end\n"),
                     make_eos(multimaterial_test::steel_without_tension)};
  materials.minimum_volume_fraction = 1e-12;
  materials.set_energy_floors();
  const System system(materials);
  bool         ok = true;

  const double e_gas = materials.eos[0]->internal_energy(1e-3, 1e5);
  const double e_reg = materials.eos[1]->internal_energy(2500., 1e5);

  // 1. The impact's stop.
  {
    const double a[3]   = {1. - 1.6e-10 - 1e-12, 1e-12, 1.6e-10};
    const double rho[3] = {1e-3, 2500., 7950.};
    const double e[3]   = {e_gas, e_reg, -132.6e3};
    double       w[n_components], before[n_components];
    make_state(a, rho, e, -5000., w);
    std::copy(w, w + n_components, before);
    const double e_min = materials.eos[2]->minimum_internal_energy(7950.);
    std::cout << std::setprecision(5) << "1. steel trace: e = -132.6 kJ/kg, "
              << "e_min = " << e_min / 1e3
              << " kJ/kg, admissible before: " << system.is_admissible(w)
              << '\n';
    const bool   repaired = system.repair_mean(w);
    const bool   kept     = conserved_kept(w, before);
    const double internal = before[3] - 0.5 * before[2] * before[2] / before[0];
    const double energy_change =
      std::abs(sum_of(w, System::first_partial_energy) -
               sum_of(before, System::first_partial_energy)) /
      internal;
    const double p_steel = pressure_of(materials, 2, w);
    const double p_gas   = pressure_of(materials, 0, before);
    const double gap     = std::abs(p_steel - p_gas) / p_gas;
    std::cout << "   repaired: " << repaired
              << ", admissible after: " << system.is_admissible(w)
              << ", conserved components and masses kept: " << kept
              << ", |p_steel - p_gas| / p_gas "
              << (gap < 1e-9 ? "< 1e-9" : "too large")
              << ", change of sum a_k rho_k e_k / rho e "
              << (energy_change < 1e-12 ? "< 1e-12" : "too large") << '\n';
    ok = ok && !system.is_admissible(before) && repaired &&
         system.is_admissible(w) && kept && gap < 1e-9 && energy_change < 1e-12;
  }

  // 2. A trace present by volume with a negative mass.
  {
    const double a[3]   = {1. - 2e-1 - 5e-9, 2e-1, 5e-9};
    const double rho[3] = {1e-3, 2500., -10.};
    const double e[3]   = {e_gas, e_reg, 1e5};
    double       w[n_components];
    make_state(a, rho, e, 0., w);
    const bool   repaired = system.repair_mean(w);
    const double a_sum    = sum_of(w, System::first_volume_fraction);
    std::cout << "2. negative steel mass at a = 5e-9: repaired " << repaired
              << ", steel a = " << w[System::first_volume_fraction + 2]
              << ", gas a - 0.8 = " << w[System::first_volume_fraction] - 0.8
              << ", |sum a - 1| "
              << (std::abs(a_sum - 1.) < 1e-15 ? "< 1e-15" : "too large")
              << '\n';
    ok = ok && repaired && system.is_admissible(w) &&
         w[System::first_volume_fraction + 2] == 1e-12 &&
         std::abs(a_sum - 1.) < 1e-15;
  }

  // 3. A resolved, compressed steel below its cold curve: expanded.
  {
    const double a[3]   = {0.625219, 0.349701, 0.0250795};
    const double rho[3] = {0.00131999, 0.749951, 9283.72};
    const double e[3]   = {3e8, 3.67908e6, -63962.};
    double       w[n_components], before[n_components];
    make_state(a, rho, e, -5000., w);
    std::copy(w, w + n_components, before);
    const bool   repaired = system.repair_mean(w);
    const bool   kept     = conserved_kept(w, before);
    const double a_change =
      std::abs(sum_of(w, System::first_volume_fraction) -
               sum_of(before, System::first_volume_fraction));
    const double energy_change =
      std::abs(sum_of(w, System::first_partial_energy) -
               sum_of(before, System::first_partial_energy)) /
      std::abs(sum_of(before, System::first_partial_energy));
    const double r_s = w[System::first_partial_density + 2] /
                       w[System::first_volume_fraction + 2];
    const double p_steel = pressure_of(materials, 2, w);
    const double p_gas   = pressure_of(materials, 0, before);
    const double gap     = std::abs(p_steel - p_gas) / p_gas;
    std::cout << "3. resolved steel (a = 0.025) at 9284 kg/m^3 below e_min: "
              << "admissible before " << system.is_admissible(before)
              << ", repaired " << repaired << ", admissible after "
              << system.is_admissible(w) << ", conserved components and "
              << "masses kept: " << kept << ", steel at "
              << std::setprecision(6) << r_s << std::setprecision(5)
              << " kg/m^3, |p_steel - p_gas| / p_gas "
              << (gap < 1e-6 ? "< 1e-6" : "too large") << ", |change of sum "
              << "a| " << (a_change < 1e-15 ? "< 1e-15" : "too large")
              << ", change of sum a_k rho_k e_k "
              << (energy_change < 1e-12 ? "< 1e-12" : "too large") << '\n';
    ok = ok && !system.is_admissible(before) && repaired &&
         system.is_admissible(w) && kept &&
         r_s > materials.eos[2]->reference_density() && r_s < 9283.72 &&
         gap < 1e-6 && a_change < 1e-15 && energy_change < 1e-12;
  }
  //    One that expansion cannot help: below e_min at rho0 too.
  {
    const double a[3]   = {1. - 1e-3 - 1e-12, 1e-12, 1e-3};
    const double rho[3] = {1e-3, 2500., 7950.};
    const double e[3]   = {e_gas, e_reg, -200e3};
    double       w[n_components], before[n_components];
    make_state(a, rho, e, 0., w);
    std::copy(w, w + n_components, before);
    const bool repaired  = system.repair_mean(w);
    bool       unchanged = true;
    for (unsigned int c = 0; c < n_components; ++c)
      unchanged = unchanged && w[c] == before[c];
    std::cout << "   resolved steel (a = 1e-3) below e_min(rho0): repaired "
              << repaired << ", unchanged " << unchanged << '\n';
    ok = ok && !repaired && unchanged;
  }

  // 4. An expanded steel trace (10 kg/m^3, a = 5e-9, e below e_min): held
  //    at rho0 / 2 (Trace density ratio 2), its volume given back to the
  //    gas with the work p dV, the energies' sum kept.
  {
    const double a[3]   = {1. - 5e-9 - 1e-12, 1e-12, 5e-9};
    const double rho[3] = {1e-3, 2500., 10.};
    const double e[3]   = {e_gas, e_reg, -2e5};
    double       w[n_components], before[n_components];
    make_state(a, rho, e, 0., w);
    std::copy(w, w + n_components, before);
    const double rho0     = materials.eos[2]->reference_density();
    const bool   repaired = system.repair_mean(w);
    const double r_s      = w[System::first_partial_density + 2] /
                       w[System::first_volume_fraction + 2];
    const double a_sum = sum_of(w, System::first_volume_fraction);
    const double energy_change =
      std::abs(sum_of(w, System::first_partial_energy) -
               sum_of(before, System::first_partial_energy)) /
      before[3];
    std::cout << "4. steel trace expanded to 10 kg/m^3: repaired " << repaired
              << ", steel at " << r_s << " kg/m^3, |sum a - 1| "
              << (std::abs(a_sum - 1.) < 1e-15 ? "< 1e-15" : "too large")
              << ", change of sum a_k rho_k e_k / rho E "
              << (energy_change < 1e-12 ? "< 1e-12" : "too large") << '\n';
    ok = ok && repaired && system.is_admissible(w) &&
         std::abs(r_s - rho0 / 2.) < 1e-9 * rho0 &&
         std::abs(a_sum - 1.) < 1e-15 && energy_change < 1e-12;
  }

  // 5. An admissible mean.
  {
    const double a[3]   = {0.5, 0.5 - 1e-9, 1e-9};
    const double rho[3] = {1e-3, 2500., 7870.};
    const double e[3]   = {e_gas,
                           e_reg,
                           materials.eos[2]->internal_energy(7870., 1e5)};
    double       w[n_components];
    make_state(a, rho, e, 100., w);
    const bool repaired = system.repair_mean(w);
    std::cout << "5. admissible mean: repaired " << repaired << '\n';
    ok = ok && !repaired;
  }

  // 6. A steel trace just below the presence fraction (a = 0.6e-10) with
  //    the energy of case 1: admissible at the mean, but present at a point
  //    by round-off, so repaired too.
  {
    const double a[3]   = {1. - 0.6e-10 - 1e-12, 1e-12, 0.6e-10};
    const double rho[3] = {1e-3, 2500., 7950.};
    const double e[3]   = {e_gas, e_reg, -132.6e3};
    double       w[n_components];
    make_state(a, rho, e, -5000., w);
    const bool   admissible = system.is_admissible(w);
    const bool   repaired   = system.repair_mean(w);
    const double e_s        = w[System::first_partial_energy + 2] /
                       w[System::first_partial_density + 2];
    const double r_s = w[System::first_partial_density + 2] /
                       w[System::first_volume_fraction + 2];
    std::cout << "6. steel trace at a = 0.6e-10 below e_min: admissible "
              << admissible << ", repaired " << repaired
              << ", then above e_min: "
              << (e_s > materials.eos[2]->minimum_internal_energy(r_s)) << '\n';
    ok = ok && admissible && repaired &&
         e_s > materials.eos[2]->minimum_internal_energy(r_s);
  }

  // 7. A dense steel spray absent by volume.
  {
    double w[n_components] = {2.10719,
                              -2.42721,
                              -10539.7,
                              2.63445e7,
                              8.66107e-4,
                              2.16804e-19,
                              2.10632,
                              20071.,
                              8.15723e-15,
                              -8857.86,
                              1.,
                              1e-12,
                              1e-12};
    double before[n_components];
    std::copy(w, w + n_components, before);
    const bool   admissible = system.is_admissible(w);
    const bool   repaired   = system.repair_mean(w);
    const bool   kept       = conserved_kept(w, before);
    const double a_change =
      std::abs(sum_of(w, System::first_volume_fraction) -
               sum_of(before, System::first_volume_fraction));
    const double energy_change =
      std::abs(sum_of(w, System::first_partial_energy) -
               sum_of(before, System::first_partial_energy)) /
      std::abs(sum_of(before, System::first_partial_energy));
    const double r_s = w[System::first_partial_density + 2] /
                       w[System::first_volume_fraction + 2];
    std::cout << "7. steel at a = 1e-12 with 99.96 % of the mass: admissible "
              << admissible << ", repaired " << repaired
              << ", admissible after " << system.is_admissible(w)
              << ", conserved components and masses kept: " << kept
              << ", steel at " << r_s << " kg/m^3, |change of sum a| "
              << (a_change < 1e-15 ? "< 1e-15" : "too large")
              << ", change of sum a_k rho_k e_k "
              << (energy_change < 1e-12 ? "< 1e-12" : "too large") << '\n';
    ok = ok && !admissible && repaired && system.is_admissible(w) && kept &&
         std::abs(r_s - materials.eos[2]->reference_density()) < 1e-9 * r_s &&
         a_change < 1e-15 && energy_change < 1e-12;
  }

  std::cout << (ok ? "OK" : "FAILED") << '\n';
  return ok ? 0 : 1;
}
