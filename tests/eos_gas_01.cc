// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Ideal and stiffened gas through the EOS interface, in the scalar and the
// batched SIMD calls the DG operator uses:
// - round trip e -> p(rho, e) -> e(rho, p), relative error <= 1e-13;
// - c^2 = dp/drho|_e + p/rho^2 dp/de|_rho against central differences
//   (step 1e-6 relative), relative error <= 1e-7;
// - the VectorizedNumber batch gives the same numbers as the double batch;
// - admissibility: e > pi/rho for the stiffened gas, e > 0 for the ideal gas.
#include <deal.II/base/mpi.h>

#include <regolith/eos/equation_of_state.h>
#include <regolith/eos/ideal_gas.h>
#include <regolith/eos/stiffened_gas.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

using namespace regolith;

namespace
{
  void
  check(const eos::EquationOfState &model,
        const std::vector<double>  &densities,
        const std::vector<double>  &energies)
  {
    double max_round_trip = 0., max_c2 = 0., max_simd = 0.;
    for (const double rho : densities)
      for (const double e : energies)
        {
          if (!model.is_admissible(rho, e))
            continue;
          const double p  = model.pressure(rho, e);
          const double e2 = model.internal_energy(rho, p);
          max_round_trip  = std::max(max_round_trip, std::abs(e2 - e) / e);

          const double hr = 1e-6 * rho, he = 1e-6 * e;
          const double dp_drho =
            (model.pressure(rho + hr, e) - model.pressure(rho - hr, e)) /
            (2 * hr);
          const double dp_de =
            (model.pressure(rho, e + he) - model.pressure(rho, e - he)) /
            (2 * he);
          const double c2_fd = dp_drho + p / (rho * rho) * dp_de;
          const double c     = model.sound_speed(rho, e);
          max_c2 = std::max(max_c2, std::abs(c * c - c2_fd) / (c * c));

          VectorizedNumber vr = rho, ve = e, vp, vc;
          model.pressure_and_sound_speed(1, &vr, &ve, &vp, &vc);
          for (unsigned int v = 0; v < VectorizedNumber::size(); ++v)
            max_simd =
              std::max(max_simd, std::abs(vp[v] - p) + std::abs(vc[v] - c));
        }
    std::printf("%s: round trip e(rho, p(rho, e)) <= 1e-13: %s\n",
                model.name().c_str(),
                max_round_trip <= 1e-13 ? "yes" : "no");
    std::printf("%s: c^2 matches finite differences to 1e-7: %s\n",
                model.name().c_str(),
                max_c2 <= 1e-7 ? "yes" : "no");
    std::printf("%s: SIMD batch equals scalar batch: %s\n",
                model.name().c_str(),
                max_simd == 0. ? "yes" : "no");
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  const eos::EquationOfStateAdapter<eos::IdealGas> air(1.4, 717.5);
  check(air, {1e-3, 0.125, 1., 1.2, 1e3}, {1e-2, 1., 2.5e5, 1e7});
  std::printf("ideal gas: p(1.2, 2.5e5) = %.6g Pa, c = %.6g m/s, T = %.6g K\n",
              air.pressure(1.2, 2.5e5),
              air.sound_speed(1.2, 2.5e5),
              air.temperature(1.2, 2.5e5));
  std::printf("ideal gas: e = 0 admissible: %s, e = 1 admissible: %s\n",
              air.is_admissible(1., 0.) ? "yes" : "no",
              air.is_admissible(1., 1.) ? "yes" : "no");

  // Water (Saurel & Abgrall 1999): c at 1000 kg/m^3, 1e5 Pa is
  // sqrt(4.4 (1e5 + 6e8)/1000) = 1624.93 m/s.
  const eos::EquationOfStateAdapter<eos::StiffenedGas> water(4.4, 6e8, 1816.);
  check(water, {500., 1000., 1200.}, {1e6, 1e7, 1e8});
  const double e_water = water.internal_energy(1000., 1e5);
  std::printf("stiffened gas: e(1000, 1e5) = %.6g J/kg, c = %.6g m/s\n",
              e_water,
              water.sound_speed(1000., e_water));
  std::printf("stiffened gas: minimum e at 1000 kg/m^3 = %.6g J/kg (pi/rho), "
              "state below it admissible: %s\n",
              water.minimum_internal_energy(1000.),
              water.is_admissible(1000., 0.99 * 6e5) ? "yes" : "no");
}
