// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Rankine-Hugoniot states of CI/CM chondrite: the solid Tillotson fit
// (hydrodynamic) and the 50 % porous breakage-model material of
// parameter_files/material_point_hugoniot_porous.prm. Checks that every
// point satisfies mass, momentum and energy jump conditions to 1e-8, that
// the porous Hugoniot starts at the porous density, and that it approaches
// the solid one while the pores collapse (the density gap at equal pressure
// shrinks monotonically up to 10 GPa; it reopens a little above, where the
// porous Hugoniot is much hotter).

#include <deal.II/base/parameter_handler.h>

#include <regolith/eos/library.h>
#include <regolith/material/hugoniot.h>
#include <regolith/material/material.h>

#include <cstdio>
#include <vector>

using namespace regolith;

namespace
{
  std::unique_ptr<material::Material>
  make_material(const std::string &text)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Material");
    prm.enter_subsection("Equation of state");
    eos::declare_parameters(prm);
    prm.leave_subsection();
    material::declare_parameters(prm);
    prm.leave_subsection();
    prm.parse_input_from_string(text);
    prm.enter_subsection("Material");
    auto m = material::create(prm, "Material");
    prm.leave_subsection();
    return m;
  }

  /// Density on a Hugoniot at pressure P (linear interpolation).
  double
  density_at(const std::vector<material::HugoniotState> &h, const double P)
  {
    for (unsigned int i = 1; i < h.size(); ++i)
      if (h[i].normal_stress >= P)
        {
          const double t = (P - h[i - 1].normal_stress) /
                           (h[i].normal_stress - h[i - 1].normal_stress);
          return (1. - t) * h[i - 1].state.density + t * h[i].state.density;
        }
    return h.back().state.density;
  }
} // namespace

int
main()
{
  const auto solid  = make_material(R"(
    subsection Material
      subsection Equation of state
        set Model = Tillotson
      end
    end)");
  const auto porous = make_material(R"(
    subsection Material
      subsection Equation of state
        set Model = Tillotson
        subsection Tillotson
          set Minimum pressure = 0
        end
      end
      subsection Constitutive model
        set Model = breakage
        subsection Breakage
          set Initial porosity = 0.5
          set phi_max          = 0.51
          set phi_b            = 0.5
        end
      end
    end)");

  std::vector<material::HugoniotState> hs, hp;
  double                               max_residual = 0.;
  for (const auto *m : {solid.get(), porous.get()})
    {
      const auto                &model   = m->constitutive_model();
      const material::PointState initial = model.initial_state(300., false);
      auto                      &list    = (m == solid.get()) ? hs : hp;
      for (double up = 50.; up <= 7000.; up += 50.)
        {
          list.push_back(material::solve_hugoniot(model, initial, up));
          const auto &h = list.back();
          max_residual  = std::max({max_residual,
                                    h.mass_residual,
                                    h.momentum_residual,
                                    h.energy_residual});
        }
      std::printf("%s, initial density %.6g kg/m^3:\n",
                  m == solid.get() ? "solid" : "porous",
                  initial.density);
      for (const double up : {500., 1000., 2000., 4000.})
        {
          const auto &h = list[static_cast<unsigned int>(up / 50.) - 1];
          std::printf("  up %.6g m/s: Us %.6g m/s, rho %.6g kg/m^3, P_x "
                      "%.6g GPa, T %.6g K, phi %.4f\n",
                      up,
                      h.shock_velocity,
                      h.state.density,
                      h.normal_stress / 1e9,
                      h.response.temperature,
                      h.state.porosity);
        }
    }
  std::printf("max relative jump-condition residual < 1e-8: %s\n",
              max_residual < 1e-8 ? "yes" : "no");

  // The weakest porous shocks start at the porous density.
  {
    const auto &model = porous->constitutive_model();
    const auto  h =
      material::solve_hugoniot(model, model.initial_state(300., false), 0.1);
    std::printf("porous, up = 0.1 m/s: rho %.6g kg/m^3, within 1%% of 1250: "
                "%s\n",
                h.state.density,
                std::abs(h.state.density / 1250. - 1.) < 0.01 ? "yes" : "no");
  }
  // Gap 1 - rho_porous/rho_solid at equal pressure: it closes from 50 %
  // while the pores collapse (to ~10 GPa); above, the hotter porous
  // Hugoniot (thermal pressure) reopens it slightly.
  bool   shrinking = true;
  double previous  = 0.5;
  for (double P = 0.1e9; P <= 10e9; P += 0.1e9)
    {
      const double gap = 1. - density_at(hp, P) / density_at(hs, P);
      shrinking        = shrinking && gap <= previous + 1e-12;
      previous         = gap;
    }
  std::printf("density gap at 1 GPa %.3f, at 10 GPa %.3f, at 100 GPa %.3f\n",
              1. - density_at(hp, 1e9) / density_at(hs, 1e9),
              1. - density_at(hp, 10e9) / density_at(hs, 10e9),
              1. - density_at(hp, 100e9) / density_at(hs, 100e9));
  std::printf("gap shrinks monotonically from 0.1 to 10 GPa: %s\n",
              shrinking ? "yes" : "no");
  return 0;
}
