// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <regolith/material/elastic_distortion.h>
#include <regolith/material/material_core.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace regolith::material
{
  /// Parameters of the epsilon-alpha model.
  struct EpsilonAlphaParameters
  {
    double initial_porosity = 0.4;   ///< phi0
    double kappa            = 0.98;  ///< exponential compaction rate
    double elastic_strain   = -1e-5; ///< eps_e < 0, onset of compaction
    double alpha_x          = 1.;    ///< distension at the power-law start
    double minimum_porosity = 0.;    ///< phi_min, alpha >= 1/(1 - phi_min)
    double shear_modulus    = 0.;    ///< solid G, Pa (G/alpha used)
    double yield_strength   = 0.;    ///< solid Y, Pa (Y/alpha used)

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm, const std::string &path);
  };

  /**
   * epsilon–alpha compaction (Wünnemann, Collins & Melosh 2006; PHYSICS_NOTES
   * §4) on the bulk volumetric strain \f$\varepsilon_V = \ln(V/V_0)\f$:
   * \f$\alpha = \alpha_0\f$ for \f$\varepsilon_V \ge \varepsilon_e\f$,
   * \f$\alpha_0 e^{\kappa(\varepsilon_V - \varepsilon_e)}\f$ down to
   * \f$\varepsilon_X\f$, then
   * \f$1 + (\alpha_X - 1)[(\varepsilon_c - \varepsilon_V)/(\varepsilon_c -
   * \varepsilon_X)]^2\f$ with \f$\varepsilon_c\f$ chosen for C1 continuity;
   * irreversible (alpha never increases) and bounded by phi_min.
   * Simplifications: chi = 1 (no elastic compaction), no thermal-expansion
   * correction of the strain rate. P = P_s(alpha rho, e)/alpha.
   */
  template <typename EOS>
  class EpsilonAlpha : public MaterialCore<EOS>
  {
  public:
    EpsilonAlpha(const EOS                    &eos,
                 const double                  rho_s0,
                 const ThermalModel           &thermal,
                 const MeltCurves             &melt,
                 const EpsilonAlphaParameters &parameters)
      : MaterialCore<EOS>(eos, rho_s0, thermal, melt)
      , parameters(parameters)
    {}

    static std::string
    name()
    {
      return "epsilon-alpha";
    }

    PointState
    initial_state(const double T, const bool stress_free) const
    {
      return this->make_initial_state(parameters.initial_porosity,
                                      T,
                                      stress_free);
    }

    /// The crush curve alpha(eps_V) (without irreversibility).
    double
    distension(const double eps_V) const
    {
      const double alpha0 = 1. / (1. - parameters.initial_porosity);
      const double eps_e  = parameters.elastic_strain;
      const double kappa  = parameters.kappa;
      if (eps_V >= eps_e)
        return alpha0;
      const double alpha_x = parameters.alpha_x;
      if (alpha_x > 1.)
        {
          const double eps_x = eps_e + std::log(alpha_x / alpha0) / kappa;
          if (eps_V < eps_x)
            {
              const double eps_c =
                eps_x + 2. * (1. - alpha_x) / (kappa * alpha_x);
              if (eps_V <= eps_c)
                return 1.;
              const double x = (eps_c - eps_V) / (eps_c - eps_x);
              return 1. + (alpha_x - 1.) * x * x;
            }
        }
      return alpha0 * std::exp(kappa * (eps_V - eps_e));
    }

    void
    update_point(const Kinematics &k,
                 const double      rho,
                 const double      e,
                 PointState       &s,
                 PointResponse    &r) const
    {
      namespace ed = elastic_distortion;
      s.volumetric_strain += std::log(s.density / rho);
      const double alpha_old = 1. / (1. - s.porosity);
      const double alpha_min = 1. / (1. - parameters.minimum_porosity);
      const double alpha =
        std::max(alpha_min,
                 std::min(alpha_old, distension(s.volumetric_strain)));
      const double phi_new = 1. - 1. / alpha;

      s.distortion =
        ed::push_forward(ed::relative_deformation(k.velocity_gradient,
                                                  k.time_step),
                         s.distortion);
      // Strength vanishes with melt (MaterialCore::strength_retained()).
      double retained = 1.;
      {
        const double W_trial = 0.5 * parameters.shear_modulus / alpha *
                               (dealii::trace(s.distortion) - 3.);
        double P_t, c_t;
        this->solid_pressure(alpha * rho, e - W_trial / rho, P_t, c_t);
        retained =
          this->strength_retained(alpha * rho, e - W_trial / rho, P_t / alpha);
      }
      const double G      = retained * parameters.shear_modulus / alpha;
      const double Y      = retained * parameters.yield_strength / alpha;
      const double dgamma = ed::return_to_yield(s.distortion, G, Y);
      const double W      = 0.5 * G * (dealii::trace(s.distortion) - 3.);
      const double e_eos  = e - W / rho;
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
      r.stored_energy  = W / rho;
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

    EpsilonAlphaParameters parameters;
  };
} // namespace regolith::material
