// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Strength vanishes with melt (issue 13): a von Mises solid (Mie-Gruneisen
// steel, G = 77 GPa, Y = 1 GPa, the default thermal model and melt curves,
// solidus 1400 K and liquidus 1850 K at zero pressure) sheared elastically
// by a small simple-shear step from rest, stress-free at temperature T
// (expanded to P = 0). Its G and Y are
// scaled by 1 - f, f the melt fraction at the state (linear from solidus to
// liquidus): the von Mises stress of the same step at T over that at 300 K
// is 1 - f to 1e-6 (the pressure, and so the melting range, barely moves),
// and 0 above the liquidus; a step past yield gives (1 - f) Y within
// 0.01 Y (f is taken at the step's trial state; the stored energy the
// return releases heats the point by a few kelvin within the step). The same
// code runs in the DG solver (material::ConstitutiveModel::update()).

#include <deal.II/base/parameter_handler.h>

#include <regolith/eos/library.h>
#include <regolith/material/material.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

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

  // One simple-shear step of strain gamma at temperature T: the von Mises
  // stress and the melt fraction.
  const auto shear = [&](const double T, const double gamma) {
    material::PointState state = model.initial_state(T, true);
    material::Kinematics k;
    k.time_step               = 1.;
    k.velocity_gradient[0][1] = gamma;
    material::PointResponse r;
    model.update(k, state.density, state.internal_energy, state, r);
    const auto   s = dealii::deviator(r.stress);
    const double q = std::sqrt(1.5) * s.norm();
    return std::pair(q, r.melt_fraction);
  };
  const double gamma_elastic = 1e-4, gamma_plastic = 0.03;
  const auto [q_cold, f_cold] = shear(300., gamma_elastic);
  bool   scaled               = f_cold == 0.;
  double worst                = 0.;
  for (const double T : {1000., 1500., 1625., 1750.})
    {
      const auto [q, f]  = shear(T, gamma_elastic);
      const double error = std::abs(q / q_cold - (1. - f));
      worst              = std::max(worst, error);
      scaled             = scaled && error < 1e-6;
      std::printf("T = %4.0f K: melt fraction %.4f, q / q(300 K) = %.6f\n",
                  T,
                  f,
                  q / q_cold);
    }
  const auto [q_liquid, f_liquid] = shear(2000., gamma_elastic);
  const auto [q_yield, f_yield]   = shear(1625., gamma_plastic);
  std::printf("elastic von Mises stress scaled by 1 - f to 1e-6: %s\n",
              scaled ? "yes" : "no");
  std::printf("above the liquidus (f = %.3g): no stress: %s\n",
              f_liquid,
              f_liquid == 1. && q_liquid == 0. ? "yes" : "no");
  std::printf("past yield at f = %.3f: q = (1 - f) Y within 0.01 Y: %s\n",
              f_yield,
              std::abs(q_yield - (1. - f_yield) * 1e9) < 1e7 ? "yes" : "no");
  if (std::getenv("MATERIAL_VALUES"))
    std::printf("(largest error %.3g)\n", worst);
}
