// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Mie-Grueneisen (steel 4340): c^2 against finite differences in
// compression and in the tension branch, continuity at rho0, the round trip
// e(rho, p(rho, e)), and the Rankine-Hugoniot solver of the material
// library reproducing the linear Us = c0 + s up from (rho0, e = 0).

#include <deal.II/base/parameter_handler.h>

#include <regolith/eos/library.h>
#include <regolith/eos/mie_gruneisen.h>
#include <regolith/material/hugoniot.h>
#include <regolith/material/material.h>

#include <cmath>
#include <cstdio>

using namespace regolith;

int
main()
{
  const eos::MieGruneisen g; // steel 4340
  const auto              P = [&](const double rho, const double e) {
    double p, p_rho, p_e;
    g.pressure_and_derivatives(rho, e, p, p_rho, p_e);
    return p;
  };
  std::printf("c(rho0, e = 0) = %.6g m/s (c0 = %.6g)\n",
              std::sqrt([&] {
                double p, pr, pe;
                g.pressure_and_derivatives(g.rho0, 0., p, pr, pe);
                return pr;
              }()),
              g.c0);
  std::printf("rel. jump of P at rho0 < 1e-11: %s\n",
              std::abs(P(g.rho0 * (1. + 1e-13), 1e5) -
                       P(g.rho0 * (1. - 1e-13), 1e5)) <
                  1e-11 * g.rho0 * g.c0 * g.c0 ?
                "yes" :
                "no");
  for (const double eta : {0.9, 0.97, 1.1, 1.4})
    for (const double e : {0., 5e5})
      {
        const double rho = eta * g.rho0;
        double       p, p_rho, p_e, pp, c;
        g.pressure_and_derivatives(rho, e, p, p_rho, p_e);
        const double h  = 1e-6 * rho;
        const double fd = (P(rho + h, e) - P(rho - h, e)) / (2. * h);
        const double c2 = p_rho + p / (rho * rho) * p_e;
        g.evaluate(rho, e, pp, c);
        std::printf("eta %.2f e %.0e: P %.6g GPa, c %.6g m/s, dP/drho FD "
                    "rel. error < 1e-7: %s, round trip: %s\n",
                    eta,
                    e,
                    p / 1e9,
                    std::sqrt(c2),
                    std::abs(fd - p_rho) < 1e-7 * std::abs(p_rho) ? "yes" :
                                                                    "no",
                    std::abs(g.internal_energy(rho, p) - e) < 1e-6 ? "yes" :
                                                                     "no");
      }

  // Hugoniot from the reference state through the material library.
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
        set Model = Mie-Gruneisen
      end
    end)");
  prm.enter_subsection("Material");
  const auto m = material::create(prm, "Material");
  prm.leave_subsection();
  const auto &model   = m->constitutive_model();
  const auto  initial = model.initial_state(300., false);
  double      worst   = 0.;
  for (const double up : {100., 500., 1000., 2000., 3000.})
    {
      const auto h = material::solve_hugoniot(model, initial, up);
      worst        = std::max(worst,
                       std::abs(h.shock_velocity - (g.c0 + g.s * up)) /
                         h.shock_velocity);
      if (up == 1000.)
        std::printf("up 1000 m/s: Us %.6g m/s, P %.6g GPa\n",
                    h.shock_velocity,
                    h.normal_stress / 1e9);
    }
  std::printf("Us = c0 + s up to 1e-9 relative: %s\n",
              worst < 1e-9 ? "yes" : "no");
  return 0;
}
