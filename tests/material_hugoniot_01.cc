// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Rankine-Hugoniot states of CI/CM chondrite: the solid Tillotson fit
// (hydrodynamic) and 50 % porous material with the breakage model (as in
// parameter_files/material_point_hugoniot_porous.prm), P-alpha and
// epsilon-alpha. Checks: jump conditions to 1e-8; the porous Hugoniot starts
// at the porous density; the pores crush out (phi < 1e-3) above the
// crush-out pressure (breakage: the hollow-sphere cap, 4.6 Y_m; P-alpha: P_s;
// epsilon-alpha: eps_V <= eps_c); at 50 and 100 GPa the crushed porous
// material lies on the solid EOS, i.e. on the Hugoniot of the solid
// Tillotson from the porous density ("crushed"), below the solid Hugoniot by
// the thermal pressure of the extra PdV heat (Gamma = a + b ~ 0.97).

#include <deal.II/base/parameter_handler.h>

#include <regolith/eos/library.h>
#include <regolith/material/hugoniot.h>
#include <regolith/material/material.h>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace regolith;

namespace
{
  using Hugoniot = std::vector<material::HugoniotState>;

  std::unique_ptr<material::Material>
  make_material(const std::string &model)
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
          )" + model + R"(
        end
      end)");
    prm.enter_subsection("Material");
    auto m = material::create(prm, "Material");
    prm.leave_subsection();
    return m;
  }

  Hugoniot
  hugoniot(const material::ConstitutiveModel &model,
           const material::PointState        &initial,
           double                            &max_residual)
  {
    Hugoniot list;
    for (double up = 50.; up <= 8000.; up += 50.)
      {
        list.push_back(material::solve_hugoniot(model, initial, up));
        const auto &h = list.back();
        max_residual  = std::max({max_residual,
                                  h.mass_residual,
                                  h.momentum_residual,
                                  h.energy_residual});
      }
    return list;
  }

  /// Linear interpolation of f on a Hugoniot at normal stress P.
  template <typename F>
  double
  at(const Hugoniot &h, const double P, const F &f)
  {
    for (unsigned int i = 1; i < h.size(); ++i)
      if (h[i].normal_stress >= P)
        {
          const double t = (P - h[i - 1].normal_stress) /
                           (h[i].normal_stress - h[i - 1].normal_stress);
          return (1. - t) * f(h[i - 1]) + t * f(h[i]);
        }
    return std::nan("");
  }

  double
  density(const material::HugoniotState &h)
  {
    return h.state.density;
  }

  /// True if phi < 1e-3 at every point where crushed(h) holds.
  template <typename F>
  bool
  crushed_out(const Hugoniot &h, const F &crushed)
  {
    bool ok = true, any = false;
    for (const auto &s : h)
      if (crushed(s))
        {
          any = true;
          ok  = ok && s.state.porosity < 1e-3;
        }
    return ok && any;
  }
} // namespace

int
main()
{
  const auto solid    = make_material("set Model = hydrodynamic");
  const auto breakage = make_material(R"(set Model = breakage
    subsection Breakage
      set Initial porosity = 0.5
      set phi_max          = 0.51
      set phi_b            = 0.5
    end)");
  const auto palpha   = make_material(R"(set Model = P-alpha
    subsection P-alpha
      set Initial porosity = 0.5
    end)");
  const auto ealpha   = make_material(R"(set Model = epsilon-alpha
    subsection Epsilon-alpha
      set Initial porosity = 0.5
    end)");

  double      max_residual = 0.;
  const auto &ms           = solid->constitutive_model();
  const auto &mb           = breakage->constitutive_model();
  const auto  porous0      = mb.initial_state(300., false);
  const auto  hs = hugoniot(ms, ms.initial_state(300., false), max_residual);
  const auto  hb = hugoniot(mb, porous0, max_residual);
  const auto  hp =
    hugoniot(palpha->constitutive_model(),
             palpha->constitutive_model().initial_state(300., false),
             max_residual);
  const auto he =
    hugoniot(ealpha->constitutive_model(),
             ealpha->constitutive_model().initial_state(300., false),
             max_residual);
  // The solid EOS shocked from the porous density and energy (phi = 0).
  material::PointState crushed0 = ms.initial_state(300., false);
  crushed0.density              = porous0.density;
  crushed0.internal_energy      = porous0.internal_energy;
  const auto hc                 = hugoniot(ms, crushed0, max_residual);

  std::printf("initial density: solid %.6g, porous %.6g kg/m^3\n",
              ms.initial_state(300., false).density,
              porous0.density);
  std::printf(
    "P_x [GPa] | solid rho, T | breakage rho, phi, T | crushed rho\n");
  const auto T   = [](const auto &h) { return h.response.temperature; };
  const auto phi = [](const auto &h) { return h.state.porosity; };
  for (const double P : {1e9, 10e9, 50e9, 100e9})
    std::printf("%5.0f | %.5g %.5g | %.5g %.4f %.5g | %.5g\n",
                P / 1e9,
                at(hs, P, density),
                at(hs, P, T),
                at(hb, P, density),
                at(hb, P, phi),
                at(hb, P, T),
                at(hc, P, density));
  std::printf("max relative jump-condition residual < 1e-8: %s\n",
              max_residual < 1e-8 ? "yes" : "no");

  // The weakest porous shock starts at the porous density.
  const auto h0 = material::solve_hugoniot(mb, porous0, 0.1);
  std::printf("breakage, up = 0.1 m/s: rho %.6g kg/m^3, within 1%% of 1250: "
              "%s\n",
              h0.state.density,
              std::abs(h0.state.density / 1250. - 1.) < 0.01 ? "yes" : "no");

  // Crush-out: hollow-sphere cap (2/3) Y_m ln(1/phi) (Y_m = 0.5 GPa) gives
  // phi < 1e-3 at bulk pressures above (2/3) Y_m ln(1e3); P-alpha above
  // P_s = 0.5 GPa; epsilon-alpha for eps_V = ln(rho0/rho) <= eps_c =
  // eps_e - ln(alpha0)/kappa (eps_e = -1e-5, alpha0 = 2, kappa = 0.98).
  const double P_co  = 2. / 3. * 0.5e9 * std::log(1e3);
  const double eps_c = -1e-5 - std::log(2.) / 0.98;
  std::printf(
    "phi < 1e-3 above crush-out: breakage (P >= %.3g GPa) %s, "
    "P-alpha (P >= 0.5 GPa) %s, epsilon-alpha (eps_V <= %.4f) %s\n",
    P_co / 1e9,
    crushed_out(hb,
                [&](const auto &h) { return h.response.pressure >= P_co; }) ?
      "yes" :
      "no",
    crushed_out(hp,
                [](const auto &h) { return h.response.pressure >= 0.5e9; }) ?
      "yes" :
      "no",
    eps_c,
    crushed_out(he,
                [&](const auto &h) {
                  return std::log(1250. / h.state.density) <= eps_c;
                }) ?
      "yes" :
      "no");

  // At 50 and 100 GPa: below the solid Hugoniot, within 2 % of "crushed".
  for (const double P : {50e9, 100e9})
    {
      const double rb = at(hb, P, density), rs = at(hs, P, density);
      const double rc = at(hc, P, density);
      std::printf("%3.0f GPa: gap to solid %.3f, to crushed %.4f; below the "
                  "solid: %s, within 2%% of crushed: %s\n",
                  P / 1e9,
                  1. - rb / rs,
                  1. - rb / rc,
                  rb < rs ? "yes" : "no",
                  std::abs(rb / rc - 1.) < 0.02 ? "yes" : "no");
    }
  return 0;
}
