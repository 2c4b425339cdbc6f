// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <regolith/material/elastic_distortion.h>
#include <regolith/material/material_core.h>

#include <cmath>
#include <string>

namespace regolith::material
{
  /// Parameters of the elastic-perfectly-plastic model.
  struct VonMisesParameters
  {
    double shear_modulus  = 77.e9; ///< G, Pa
    double yield_strength = 1.e9;  ///< Y, Pa

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm, const std::string &path);
  };

  /**
   * Elastic–perfectly-plastic (von Mises) solid, e.g. the steel impactor
   * (PHYSICS_NOTES §2: G ~ 77-80 GPa, Y ~ 0.8-1.5 GPa). Neo-Hookean
   * distortion: T' = G dev(B'_e), stored energy W = (G/2)(tr B'_e - 3) per
   * unit volume; B'_e follows eq. (7) with the exact rate-independent return
   * (elastic_distortion.h). The EOS sees e - W/rho; the dissipation is
   * Y Gamma dt / rho.
   */
  template <typename EOS>
  class VonMises : public MaterialCore<EOS>
  {
  public:
    VonMises(const EOS                &eos,
             const double              rho_s0,
             const ThermalModel       &thermal,
             const MeltCurves         &melt,
             const VonMisesParameters &parameters)
      : MaterialCore<EOS>(eos, rho_s0, thermal, melt)
      , parameters(parameters)
    {}

    static std::string
    name()
    {
      return "von Mises";
    }

    PointState
    initial_state(const double T, const bool stress_free) const
    {
      return this->make_initial_state(0., T, stress_free);
    }

    void
    update_point(const Kinematics &k,
                 const double      rho,
                 const double      e,
                 PointState       &s,
                 PointResponse    &r) const
    {
      namespace ed = elastic_distortion;
      s.distortion =
        ed::push_forward(ed::relative_deformation(k.velocity_gradient,
                                                  k.time_step),
                         s.distortion);
      // Strength vanishes with melt: G and Y times the share retained at
      // the trial state.
      double retained = 1.;
      {
        const double W_trial =
          0.5 * parameters.shear_modulus * (dealii::trace(s.distortion) - 3.);
        double P, c;
        this->solid_pressure(rho, e - W_trial / rho, P, c);
        retained = this->strength_retained(rho, e - W_trial / rho, P);
      }
      const double G      = retained * parameters.shear_modulus;
      const double Y      = retained * parameters.yield_strength;
      const double dgamma = ed::return_to_yield(s.distortion, G, Y);
      const double W      = 0.5 * G * (dealii::trace(s.distortion) - 3.);
      const double e_eos  = e - W / rho;
      double       P, c;
      this->solid_pressure(rho, e_eos, P, c);

      r        = PointResponse();
      r.stress = -P * dealii::unit_symmetric_tensor<3>() +
                 G * dealii::deviator(s.distortion);
      r.pressure              = P;
      r.solid_pressure        = P;
      r.solid_density         = rho;
      r.sound_speed           = std::sqrt(c * c + 4. * G / (3. * rho));
      r.shear_modulus         = G;
      r.yield_stress          = Y;
      r.stored_energy         = W / rho;
      r.dissipation_increment = Y * dgamma / rho;
      this->thermal_response(rho, e_eos, r);

      s.density         = rho;
      s.internal_energy = e;
      s.plastic_strain += dgamma;
      s.dissipation += r.dissipation_increment;
    }

    VonMisesParameters parameters;
  };
} // namespace regolith::material
