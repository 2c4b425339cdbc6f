// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Energy ceilings (Multi-material/Material N/Maximum specific internal
// energy), the background gas's guard against being shock-heated by the
// pressure relaxation.
// At one point, through MultiMaterialSystem::relax() (equilibrium
// relaxation, gas ideal 5/3 at 1e-3 kg/m^3 with a ceiling of 3e8 J/kg, steel
// Mie-Gruneisen without one):
//  - gas and steel half and half, the gas with 4.5e8 J/kg (3e5 Pa): after
//    relax() the gas holds exactly the ceiling, rho E lost the excess, the
//    steel's energy is what the relaxation alone gives it (a run without
//    ceilings), and sum a_k rho_k e_k equals rho e to 1e-12;
//  - the gas alone (steel at the floor 1e-12): the gas's energy is the
//    mixture's, so rho E loses m_gas (e - ceiling), to 1e-12;
//  - the gas at 1e5 Pa below the ceiling: bitwise the state of a system
//    without ceilings.
// In a run: Sod's problem on a periodic [0, 1] (two Riemann problems, 128
// cells, k = 1, one material through the multi-material path), whose shocked
// gas holds e = 2.85 above the initial 2.0 and 2.5. With a ceiling of 2.6,
// for SSP RK3 and a low-storage scheme (whose stage states reach the new
// state only through their rates), the total energy that left,
// summary.json's removed_energy, equals the loss of the statistics' total
// energy to 1e-10 of it (statistics.csv holds 12 digits; measured: 7e-12
// and 0); without a ceiling the energy is conserved to that.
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
              const double                 e_gas)
  {
    const double        rho_k[2] = {1e-3, 7870.};
    const double        alpha[2] = {alpha_gas, 1. - alpha_gas};
    const double        e_k[2]   = {e_gas,
                                    materials.eos[1]->internal_energy(rho_k[1], 1e5)};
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

  std::string
  sod(const std::string &scheme, const std::string &ceiling)
  {
    return "set Dimension = 1\n"
           "subsection Geometry\n  set Global refinements = 7\nend\n"
           "subsection Boundary conditions\n"
           "  set Types = 0: periodic, 1: periodic\nend\n"
           "subsection Discretization\n  set Polynomial degree = 1\n"
           "  set Numerical flux = HLLC\nend\n"
           "subsection Shock capturing\n  set Indicator blending = true\n"
           "  set Positivity limiter = true\nend\n"
           "subsection Time stepping\n  set Scheme = " +
           scheme +
           "\n  set Courant number = 0.4\n  set End time = 0.15\nend\n"
           "subsection Output\n  set Output directory = out\n"
           "  set Screen output = quiet\n  set Write fields = false\nend\n"
           "subsection Multi-material\n  set Number of materials = 1\n"
           "  subsection Material 1\n    set Name = gas\n"
           "    set Maximum specific internal energy = " +
           ceiling +
           "\n    subsection Initial state\n"
           "      set Density = if(x < 0.5, 1, 0.125)\n"
           "      set Pressure = if(x < 0.5, 1, 0.1)\n    end\n  end\nend\n";
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  physics::MaterialList                    materials;
  materials.names = {"gas", "steel"};
  materials.eos   = {make_eos(multimaterial_test::monatomic_gas),
                     make_eos("set Model = Mie-Gruneisen\n")};
  materials.minimum_volume_fraction = 1e-12;
  materials.exact_relaxation        = true;
  materials.energy_reset            = physics::MaterialList::EnergyReset::mass;
  materials.set_energy_floors();
  const System plain(materials);
  plain.reserve(1);
  const double ceiling      = 3e8;
  materials.energy_ceilings = {ceiling, 0.};
  const System system(materials);
  system.reserve(1);
  std::cout << std::boolalpha;

  {
    System::StateTensor w = point_state(materials, 0.5, 4.5e8);
    System::StateTensor v = w;
    system.relax(1, &w);
    plain.relax(1, &v);
    const double m_gas  = w[System::first_partial_density][0];
    const double e_gas  = w[System::first_partial_energy][0] / m_gas;
    const double excess = v[System::first_partial_energy][0] - m_gas * ceiling;
    double       sum    = 0.;
    for (unsigned int m = 0; m < 2; ++m)
      sum += w[System::first_partial_energy + m][0];
    std::cout << "mixed: gas at the ceiling "
              << (std::abs(e_gas - ceiling) <= 1e-14 * ceiling)
              << ", rho E lost the excess "
              << (excess > 0. && std::abs(v[2][0] - w[2][0] - excess) <=
                                   1e-12 * std::abs(v[2][0]))
              << ", steel as without ceilings "
              << (w[System::first_partial_energy + 1][0] ==
                  v[System::first_partial_energy + 1][0])
              << ", sum a_k rho_k e_k = rho e to 1e-12 "
              << (std::abs(sum - w[2][0]) <= 1e-12 * std::abs(w[2][0])) << '\n';
  }
  {
    System::StateTensor w      = point_state(materials, 1. - 1e-12, 4.5e8);
    const auto          before = w;
    system.relax(1, &w);
    const double m_gas   = w[System::first_partial_density][0];
    const double removed = before[2][0] - w[2][0];
    // The gas alone: its energy is the mixture's less the trace's.
    const double e_gas =
      (w[2][0] - w[System::first_partial_energy + 1][0]) / m_gas;
    std::cout << "alone: rho E lost m (e - ceiling) to 1e-12 "
              << (std::abs(removed - m_gas * (4.5e8 - ceiling)) <=
                  1e-12 * std::abs(before[2][0]))
              << ", gas at the ceiling "
              << (std::abs(e_gas - ceiling) <= 1e-12 * ceiling) << '\n';
  }
  {
    const double        e_cool = materials.eos[0]->internal_energy(1e-3, 1e5);
    System::StateTensor w      = point_state(materials, 0.5, e_cool);
    System::StateTensor v      = w;
    system.relax(1, &w);
    plain.relax(1, &v);
    bool same = true;
    for (unsigned int c = 0; c < System::n_components; ++c)
      same = same && w[c][0] == v[c][0];
    std::cout << "below the ceiling (" << e_cool
              << " J/kg): as without ceilings " << same << '\n';
  }

  for (const std::string scheme : {"SSP RK3", "low storage RK54"})
    for (const std::string limit : {"2.6", "0"})
      {
        const int  status = multimaterial_test::run(sod(scheme, limit));
        const auto statistics =
          multimaterial_test::read_csv("out/statistics.csv");
        const std::size_t last = statistics.rows.size() - 1;
        const double      e0   = statistics.get("energy", 0);
        const double      loss = e0 - statistics.get("energy", last);
        const double      removed =
          multimaterial_test::summary_value("removed_energy");
        std::cout << scheme << ", ceiling " << limit << ": ran "
                  << (status == 0) << ", removed = energy lost to 1e-10 "
                  << (std::abs(removed - loss) <= 1e-10 * e0)
                  << ", removed > 1e-4 of the total " << (removed > 1e-4 * e0)
                  << '\n';
        if (std::getenv("MULTIMATERIAL_VALUES"))
          std::cout << "  removed " << std::setprecision(10) << removed
                    << " loss " << loss << " of " << e0 << '\n';
      }
}
