// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// The tabulated reference isentrope e_c(rho) of the Tillotson CI/CM set
// against an independent fine RK4 integration of de/drho = P/rho^2 from
// (rho0, 0), against the closed form of PHYSICS_NOTES §5 for the E = 0
// branch (A mu^2/2 + B mu^3/3 to leading order; the thermal coupling
// (a + b) rho E makes the isentrope slightly stiffer), and the heating of a
// hydrodynamic uniaxial compression (isentropic) from 300 K.

#include <deal.II/base/parameter_handler.h>

#include <regolith/eos/library.h>
#include <regolith/eos/tillotson.h>
#include <regolith/material/load_paths.h>
#include <regolith/material/material.h>

#include <cmath>
#include <cstdio>

using namespace regolith;

int
main()
{
  const eos::Tillotson t;
  const auto           P = [&](const double rho, const double E) {
    double p, pr, pe;
    t.pressure_and_derivatives(rho, E, p, pr, pe);
    return p;
  };
  double worst = 0.;
  for (const double eta_end : {0.9, 1.05, 1.2, 1.5, 2.})
    {
      // Independent RK4 in rho with 20000 steps.
      const unsigned int n   = 20000;
      const double       h   = (eta_end - 1.) * t.rho0 / n;
      double             rho = t.rho0, e = 0.;
      const auto         f = [&](const double r, const double E) {
        return P(r, E) / (r * r);
      };
      for (unsigned int i = 0; i < n; ++i)
        {
          const double k1 = f(rho, e), k2 = f(rho + h / 2, e + h / 2 * k1);
          const double k3 = f(rho + h / 2, e + h / 2 * k2),
                       k4 = f(rho + h, e + h * k3);
          e += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
          rho += h;
        }
      const double eta = eta_end, A = t.A, B = t.B;
      const double closed = (A * (std::log(eta) + 1. / eta - 1.) +
                             B * (eta - 2. * std::log(eta) - 1. / eta)) /
                            t.rho0;
      worst = std::max(worst, std::abs(t.cold_energy(rho) - e) / std::abs(e));
      std::printf("eta %.2f: e_c = %.6g J/kg, closed form (no thermal "
                  "coupling) %.6g J/kg\n",
                  eta,
                  t.cold_energy(rho),
                  closed);
    }
  std::printf("table agrees with fine RK4 to 1e-8 relative: %s\n",
              worst < 1e-8 ? "yes" : "no");

  dealii::ParameterHandler prm;
  prm.enter_subsection("Material");
  prm.enter_subsection("Equation of state");
  eos::declare_parameters(prm);
  prm.leave_subsection();
  material::declare_parameters(prm);
  prm.leave_subsection();
  prm.parse_input_from_string("subsection Material\nsubsection Equation of "
                              "state\nset Model = Tillotson\nend\nend\n");
  prm.enter_subsection("Material");
  const auto m = material::create(prm, "Material");
  prm.leave_subsection();
  material::PathSettings s;
  s.maximum_strain   = 0.5;
  s.maximum_pressure = 30e9;
  s.n_steps          = 2000;
  const auto rows =
    material::run_path(s,
                       m->constitutive_model(),
                       m->constitutive_model().initial_state(300., false));
  bool   heating = true;
  double T10     = 0.;
  for (unsigned int i = 1; i < rows.size(); ++i)
    {
      heating = heating &&
                rows[i].response.temperature > rows[i - 1].response.temperature;
      if (T10 == 0. && rows[i].response.pressure >= 10e9)
        T10 = rows[i].response.temperature;
    }
  std::printf("isentropic uniaxial compression from 300 K: T(10 GPa) = %.4g "
              "K, T(30 GPa) = %.4g K\n",
              T10,
              rows.back().response.temperature);
  std::printf("temperature rises at every step: %s\n", heating ? "yes" : "no");
  return 0;
}
