// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Elastic-perfectly-plastic steel (Mie-Grueneisen 4340, G = 77 GPa,
// Y = 1 GPa) at a material point. Uniaxial strain: elastic until
// sigma_yy - sigma_xx reaches Y (the Hugoniot elastic limit, at the
// small-strain estimate eps_HEL = Y/(2G)), then on the yield surface;
// release reverses the deviator to -Y. Simple shear: the von Mises stress
// stays at Y, det B'_e = 1, and dissipation equals Y times the plastic
// strain.

#include <deal.II/base/parameter_handler.h>

#include <regolith/eos/library.h>
#include <regolith/material/load_paths.h>
#include <regolith/material/material.h>

#include <cmath>
#include <cstdio>

using namespace regolith;

int
main()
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
        set Model = Mie-Gruneisen
      end
      subsection Constitutive model
        set Model = von Mises
        subsection Von Mises
          set Shear modulus  = 77e9
          set Yield strength = 1e9
        end
      end
    end)");
  prm.enter_subsection("Material");
  const auto m = material::create(prm, "Material");
  prm.leave_subsection();
  const auto &model = m->constitutive_model();

  material::PathSettings s;
  s.type           = material::PathType::uniaxial_strain;
  s.maximum_strain = 0.02;
  s.release        = true;
  s.n_steps        = 2000;
  const auto rows =
    material::run_path(s, model, model.initial_state(300., false));
  double strain_at_yield = -1., max_dev = 0.;
  for (const auto &r : rows)
    {
      const double q = r.response.stress[1][1] - r.response.stress[0][0];
      max_dev        = std::max(max_dev, std::abs(q));
      if (strain_at_yield < 0. && q >= 0.999999e9)
        strain_at_yield = r.strain;
    }
  std::printf("uniaxial strain: yield at strain %.4g (Y/(2G) = %.4g)\n",
              strain_at_yield,
              1e9 / (2. * 77e9));
  std::printf("  |sigma_yy - sigma_xx| <= Y (1 + 1e-9): %s\n",
              max_dev <= 1e9 * (1. + 1e-9) ? "yes" : "no");
  const auto &loaded = rows[s.n_steps];
  std::printf("  at 2 %% strain: P %.6g GPa, sigma_xx %.6g GPa, q = %.6g GPa\n",
              loaded.response.pressure / 1e9,
              loaded.response.stress[0][0] / 1e9,
              (loaded.response.stress[1][1] - loaded.response.stress[0][0]) /
                1e9);
  const auto &end = rows.back();
  std::printf("  after release to sigma_xx = 0: q = %.6g GPa\n",
              (end.response.stress[1][1] - end.response.stress[0][0]) / 1e9);

  s.type             = material::PathType::simple_shear;
  s.maximum_strain   = 0.5;
  s.confining_strain = 0.;
  s.n_steps          = 1000;
  const auto shear =
    material::run_path(s, model, model.initial_state(300., false));
  double worst_yield = 0., worst_det = 0.;
  for (unsigned int i = 200; i < shear.size(); ++i)
    {
      const auto  &sig = shear[i].response.stress;
      const double se  = std::sqrt(1.5) * dealii::deviator(sig).norm();
      worst_yield      = std::max(worst_yield, std::abs(se - 1e9) / 1e9);
      worst_det =
        std::max(worst_det,
                 std::abs(dealii::determinant(shear[i].state.distortion) - 1.));
    }
  const auto &last = shear.back();
  std::printf("simple shear to gamma = 0.5: plastic strain %.6g\n",
              last.state.plastic_strain);
  std::printf("  von Mises stress = Y to 1e-9 once plastic: %s\n",
              worst_yield < 1e-9 ? "yes" : "no");
  std::printf("  det B'_e = 1 to 1e-12: %s\n",
              worst_det < 1e-12 ? "yes" : "no");
  std::printf("  dissipation = Y eps_p / rho to 1e-10: %s\n",
              std::abs(last.state.dissipation -
                       1e9 * last.state.plastic_strain / last.state.density) <
                  1e-10 * last.state.dissipation ?
                "yes" :
                "no");
  return 0;
}
