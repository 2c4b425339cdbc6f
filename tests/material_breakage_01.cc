// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Breakage model (CI/CM chondrite, Table 2) at a material point:
// isotropic compression to 20 GPa and release for phi0 = 0.4 and 0.1 —
// phi never increases, B never decreases, the dissipation of every step is
// >= 0 and the energy balance e - e0 = stress work holds to round-off;
// simple shear after a 1 % isotropic pre-compression — the dense sample
// (phi0 = 0.1) dilates and the loose one (phi0 = 0.4) compacts, with B
// non-decreasing and dissipation >= 0.

#include <deal.II/base/parameter_handler.h>

#include <regolith/eos/library.h>
#include <regolith/material/load_paths.h>
#include <regolith/material/material.h>

#include <cstdio>

using namespace regolith;

namespace
{
  std::unique_ptr<material::Material>
  make_material(const double phi0)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Material");
    prm.enter_subsection("Equation of state");
    eos::declare_parameters(prm);
    prm.leave_subsection();
    material::declare_parameters(prm);
    prm.leave_subsection();
    prm.parse_input_from_string(R"(
      subsection Material
        subsection Equation of state
          set Model = Tillotson
          subsection Tillotson
            set Minimum pressure = 0
          end
        end
        subsection Constitutive model
          set Model = breakage
        end
      end)");
    prm.enter_subsection("Material");
    prm.enter_subsection("Constitutive model");
    prm.enter_subsection("Breakage");
    prm.set("Initial porosity", std::to_string(phi0));
    prm.leave_subsection();
    prm.leave_subsection();
    auto m = material::create(prm, "Material");
    prm.leave_subsection();
    return m;
  }

  const char *
  yes_no(const bool b)
  {
    return b ? "yes" : "no";
  }
} // namespace

int
main()
{
  for (const double phi0 : {0.4, 0.1})
    {
      const auto             m     = make_material(phi0);
      const auto            &model = m->constitutive_model();
      material::PathSettings s;
      s.type             = material::PathType::isotropic_compression;
      s.maximum_strain   = 0.7;
      s.maximum_pressure = 20e9;
      s.release          = true;
      s.n_steps          = 2000;
      const auto rows =
        material::run_path(s, model, model.initial_state(300., false));
      bool   phi_ok = true, B_ok = true, dis_ok = true;
      double max_energy_error = 0., max_work = 0.;
      for (unsigned int i = 1; i < rows.size(); ++i)
        {
          phi_ok =
            phi_ok && rows[i].state.porosity <= rows[i - 1].state.porosity;
          B_ok   = B_ok && rows[i].state.breakage >= rows[i - 1].state.breakage;
          dis_ok = dis_ok && rows[i].response.dissipation_increment >= 0.;
          max_work = std::max(max_work, std::abs(rows[i].work));
          max_energy_error =
            std::max(max_energy_error,
                     std::abs(rows[i].state.internal_energy -
                              rows[0].state.internal_energy - rows[i].work));
        }
      const auto &last = rows.back();
      std::printf("isotropic compression, phi0 = %.1f: %zu steps\n",
                  phi0,
                  rows.size() - 1);
      std::printf("  final phi %.4f, B %.4f, dissipation %.5g J/kg\n",
                  last.state.porosity,
                  last.state.breakage,
                  last.state.dissipation);
      std::printf("  phi never increases: %s\n", yes_no(phi_ok));
      std::printf("  B never decreases: %s\n", yes_no(B_ok));
      std::printf("  dissipation >= 0 at every step: %s\n", yes_no(dis_ok));
      std::printf("  energy balance |e - e0 - W| < 1e-12 max|W|: %s\n",
                  yes_no(max_energy_error < 1e-12 * max_work));
    }

  for (const double phi0 : {0.1, 0.4})
    {
      const auto             m     = make_material(phi0);
      const auto            &model = m->constitutive_model();
      material::PathSettings s;
      s.type             = material::PathType::simple_shear;
      s.maximum_strain   = 1.;
      s.confining_strain = 0.01;
      s.n_steps          = 2000;
      const auto rows =
        material::run_path(s, model, model.initial_state(300., false));
      const unsigned int n_pre   = s.n_steps / 5;
      const double       phi_pre = rows[n_pre].state.porosity;
      bool               B_ok = true, dis_ok = true;
      for (unsigned int i = 1; i < rows.size(); ++i)
        {
          B_ok   = B_ok && rows[i].state.breakage >= rows[i - 1].state.breakage;
          dis_ok = dis_ok && rows[i].response.dissipation_increment >= 0.;
        }
      const auto &last = rows.back();
      std::printf("simple shear to gamma = 1, phi0 = %.1f:\n", phi0);
      std::printf("  after pre-compression phi %.5f, after shear phi %.5f, "
                  "B %.4f\n",
                  phi_pre,
                  last.state.porosity,
                  last.state.breakage);
      if (phi0 < 0.2)
        std::printf("  dense sample dilates: %s\n",
                    yes_no(last.state.porosity > phi_pre));
      else
        std::printf("  loose sample compacts: %s\n",
                    yes_no(last.state.porosity < phi_pre));
      std::printf("  B never decreases: %s\n", yes_no(B_ok));
      std::printf("  dissipation >= 0 at every step: %s\n", yes_no(dis_ok));
    }
  return 0;
}
