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
  /// Parameters of the P-alpha model.
  struct PAlphaParameters
  {
    double initial_porosity         = 0.4;   ///< phi0, alpha0 = 1/(1 - phi0)
    double elastic_limit_pressure   = 5.e6;  ///< P_e, Pa
    double full_compaction_pressure = 0.5e9; ///< P_s, Pa
    double exponent                 = 2.;    ///< n of the crush curve
    double shear_modulus            = 0.;    ///< solid G, Pa (G/alpha used)
    double yield_strength           = 0.;    ///< solid Y, Pa (Y/alpha used)

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm, const std::string &path);
  };

  /**
   * P–alpha compaction, Carroll–Holt form (PHYSICS_NOTES §4):
   * \f$\alpha = \rho_s/\rho = 1/(1-\phi)\f$, \f$P = P_s(\alpha\rho,
   * e)/\alpha\f$, quadratic-type crush curve \f$\alpha_{cr}(P) = 1 + (\alpha_e
   * - 1)
   * [(P_s - P)/(P_s - P_e)]^n\f$ for \f$P_e \le P < P_s\f$, 1 above
   * \f$P_s\f$. Rate independent and irreversible: when the trial state lies
   * beyond the crush curve, alpha solves \f$\alpha = \alpha_{cr}(P(\alpha))\f$
   * on \f$[1, \alpha_{old}]\f$ by bisection. Simplification: no elastic
   * compaction branch (\f$c_e = c_{s0}\f$, \f$\alpha_e = \alpha_0\f$).
   */
  template <typename EOS>
  class PAlpha : public MaterialCore<EOS>
  {
  public:
    PAlpha(const EOS              &eos,
           const double            rho_s0,
           const ThermalModel     &thermal,
           const MeltCurves       &melt,
           const PAlphaParameters &parameters)
      : MaterialCore<EOS>(eos, rho_s0, thermal, melt)
      , parameters(parameters)
    {}

    static std::string
    name()
    {
      return "P-alpha";
    }

    PointState
    initial_state(const double T, const bool stress_free) const
    {
      return this->make_initial_state(parameters.initial_porosity,
                                      T,
                                      stress_free);
    }

    double
    crush_curve(const double P) const
    {
      const double Pe = parameters.elastic_limit_pressure;
      const double Ps = parameters.full_compaction_pressure;
      if (P >= Ps)
        return 1.;
      const double alpha_e = 1. / (1. - parameters.initial_porosity);
      const double x       = (Ps - std::max(P, Pe)) / (Ps - Pe);
      return 1. + (alpha_e - 1.) * std::pow(x, parameters.exponent);
    }

    void
    update_point(const Kinematics &k,
                 const double      rho,
                 const double      e,
                 PointState       &s,
                 PointResponse    &r) const
    {
      namespace ed           = elastic_distortion;
      const double alpha_old = 1. / (1. - s.porosity);
      s.distortion =
        ed::push_forward(ed::relative_deformation(k.velocity_gradient,
                                                  k.time_step),
                         s.distortion);
      // Lagged stored energy for the EOS energy.
      const double G0    = parameters.shear_modulus / alpha_old;
      const double W0    = 0.5 * G0 * (dealii::trace(s.distortion) - 3.);
      const double e_eos = e - W0 / rho;
      const auto   P_of  = [&](const double alpha) {
        double P_s, c_s;
        this->solid_pressure(alpha * rho, e_eos, P_s, c_s);
        return P_s / alpha;
      };
      double alpha = alpha_old;
      if (alpha_old > 1. &&
          P_of(alpha_old) > parameters.elastic_limit_pressure &&
          crush_curve(P_of(alpha_old)) < alpha_old)
        {
          double lo = 1., hi = alpha_old; // f(lo) <= 0 < f(hi)
          for (unsigned int it = 0; it < 80; ++it)
            {
              const double mid                              = 0.5 * (lo + hi);
              (mid - crush_curve(P_of(mid)) > 0. ? hi : lo) = mid;
            }
          alpha = 0.5 * (lo + hi);
        }
      const double phi_new = 1. - 1. / alpha;

      // Strength vanishes with melt (MaterialCore::strength_retained()).
      double P_t, c_t;
      this->solid_pressure(alpha * rho, e_eos, P_t, c_t);
      const double retained =
        this->strength_retained(alpha * rho, e_eos, P_t / alpha);
      const double G      = retained * parameters.shear_modulus / alpha;
      const double Y      = retained * parameters.yield_strength / alpha;
      const double dgamma = ed::return_to_yield(s.distortion, G, Y);
      double       P_s, c_s;
      this->solid_pressure(alpha * rho, e_eos, P_s, c_s);
      const double P = P_s / alpha;

      r        = PointResponse();
      r.stress = -P * dealii::unit_symmetric_tensor<3>() +
                 G * dealii::deviator(s.distortion);
      r.pressure       = P;
      r.solid_pressure = P_s;
      r.solid_density  = alpha * rho;
      r.sound_speed    = std::sqrt(c_s * c_s + 4. * G / (3. * rho));
      r.shear_modulus  = G;
      r.yield_stress   = Y;
      r.stored_energy  = W0 / rho;
      // rho Dis = Y Gamma - P_s dphi/dt (PHYSICS_NOTES §3, item 6).
      r.dissipation_increment =
        (Y * dgamma - P_s * (phi_new - s.porosity)) / rho;
      this->thermal_response(alpha * rho, e_eos, r);

      s.compaction_strain += (s.porosity - phi_new) / (1. - phi_new);
      s.porosity        = phi_new;
      s.density         = rho;
      s.internal_energy = e;
      s.plastic_strain += dgamma;
      s.dissipation += r.dissipation_increment;
    }

    PAlphaParameters parameters;
  };
} // namespace regolith::material
