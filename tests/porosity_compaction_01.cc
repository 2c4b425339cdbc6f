// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// P-alpha and epsilon-alpha compaction (PHYSICS_NOTES §4) on the CI/CM
// Tillotson solid, isotropic compression and release at a material point.
// P-alpha: while compacting, alpha lies on the crush curve alpha_cr(P) to
// 1e-10; alpha = 1 once P >= P_s; alpha never increases; dissipation >= 0.
// epsilon-alpha: alpha equals the closed-form alpha(eps_V) while loading,
// is C0 across the exponential/power-law switch, and stays constant on
// release (irreversible).

#include <deal.II/base/parameter_handler.h>

#include <regolith/eos/library.h>
#include <regolith/eos/tillotson.h>
#include <regolith/material/epsilon_alpha.h>
#include <regolith/material/load_paths.h>
#include <regolith/material/material.h>
#include <regolith/material/p_alpha.h>

#include <cmath>
#include <cstdio>

using namespace regolith;

namespace
{
  std::unique_ptr<material::Material>
  make_material(const std::string &model_text)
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
        end
      end)" + model_text);
    prm.enter_subsection("Material");
    auto m = material::create(prm, "Material");
    prm.leave_subsection();
    return m;
  }
} // namespace

int
main()
{
  {
    const auto  m  = make_material(R"(
      subsection Material
        subsection Constitutive model
          set Model = P-alpha
          subsection P-alpha
            set Initial porosity         = 0.4
            set Elastic limit pressure   = 5e6
            set Full compaction pressure = 0.5e9
          end
        end
      end)");
    const auto &pa = dynamic_cast<const material::PAlpha<eos::Tillotson> &>(
      m->constitutive_model());
    material::PathSettings s;
    s.type              = material::PathType::isotropic_compression;
    s.maximum_strain    = 0.45;
    s.release           = true;
    s.n_steps           = 1000;
    const auto rows     = material::run_path(s,
                                         m->constitutive_model(),
                                         pa.initial_state(300., false));
    double     worst    = 0.;
    bool       monotone = true, dis_ok = true, full = false;
    for (unsigned int i = 1; i < rows.size(); ++i)
      {
        const double a  = 1. / (1. - rows[i].state.porosity);
        const double a0 = 1. / (1. - rows[i - 1].state.porosity);
        monotone        = monotone && a <= a0;
        dis_ok = dis_ok && rows[i].response.dissipation_increment >= 0.;
        if (a < a0)
          worst =
            std::max(worst,
                     std::abs(a - pa.crush_curve(rows[i].response.pressure)));
        if (rows[i].response.pressure >= 0.5e9)
          full = full || a == 1.;
      }
    std::printf("P-alpha, phi0 = 0.4: final phi %.6f, P_max %.6g GPa\n",
                rows.back().state.porosity,
                [&] {
                  double p = 0.;
                  for (const auto &r : rows)
                    p = std::max(p, r.response.pressure);
                  return p / 1e9;
                }());
    std::printf("  compacting steps on the crush curve to 1e-10: %s\n",
                worst < 1e-10 ? "yes" : "no");
    std::printf("  alpha = 1 once P >= P_s: %s\n", full ? "yes" : "no");
    std::printf("  alpha never increases: %s\n", monotone ? "yes" : "no");
    std::printf("  dissipation >= 0 at every step: %s\n",
                dis_ok ? "yes" : "no");
  }
  {
    const auto  m = make_material(R"(
      subsection Material
        subsection Constitutive model
          set Model = epsilon-alpha
          subsection Epsilon-alpha
            set Initial porosity          = 0.4
            set Kappa                     = 0.98
            set Elastic volumetric strain = -1e-3
            set Transition distension     = 1.2
          end
        end
      end)");
    const auto &ea =
      dynamic_cast<const material::EpsilonAlpha<eos::Tillotson> &>(
        m->constitutive_model());
    material::PathSettings s;
    s.type           = material::PathType::isotropic_compression;
    s.maximum_strain = 0.3;
    s.release        = true;
    s.n_steps        = 600;
    const auto rows  = material::run_path(s,
                                         m->constitutive_model(),
                                         ea.initial_state(300., false));
    double     worst = 0.;
    for (unsigned int i = 1; i <= s.n_steps; ++i)
      {
        const double a = 1. / (1. - rows[i].state.porosity);
        worst          = std::max(worst,
                         std::abs(
                           a - ea.distension(rows[i].state.volumetric_strain)));
      }
    const double alpha0 = 1. / 0.6, eps_e = -1e-3;
    const double eps_x      = eps_e + std::log(1.2 / alpha0) / 0.98;
    const double jump       = std::abs(ea.distension(eps_x * (1. + 1e-12)) -
                                 ea.distension(eps_x * (1. - 1e-12)));
    const double phi_loaded = rows[s.n_steps].state.porosity;
    std::printf("epsilon-alpha, phi0 = 0.4: phi at 30 %% strain %.6f, after "
                "release %.6f\n",
                phi_loaded,
                rows.back().state.porosity);
    std::printf("  loading follows alpha(eps_V) to 1e-12: %s\n",
                worst < 1e-12 ? "yes" : "no");
    std::printf("  alpha continuous at eps_X: %s\n",
                jump < 1e-9 ? "yes" : "no");
    std::printf("  release keeps alpha: %s\n",
                rows.back().state.porosity == phi_loaded ? "yes" : "no");
  }
  return 0;
}
