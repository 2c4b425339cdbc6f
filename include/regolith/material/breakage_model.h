// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/material/breakage_parameters.h>
#include <regolith/material/elastic_distortion.h>
#include <regolith/material/material_core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace regolith::material
{
  /**
   * Porous granular breakage model of the paper's section 2.2 with the
   * closure "SBP" of PHYSICS_NOTES §3 where the paper is silent (every
   * assumption is listed in doc/materials.md).
   *
   * Solid/pore split (eqs. 1-6): rho = (1 - phi) rho_s, P = (1 - phi) P_s,
   * P_s the solid EOS; eq. (10b) integrates to 1 + eps_v = rho_s/rho_s0.
   * Distortion B'_e follows eq. (7) with the rate-independent return to the
   * pressure-dependent yield stress Y of eqs. (11)-(12) (plus the granular
   * friction mu_g P); G from eq. (13); T' = G dev(B'_e).
   * Compaction cap P <= P_c(phi, B); breakage and porosity follow
   * eqs. (10a), (10c) with the closure functions A_B, A_phi. The plastic
   * multiplier Gamma dt, the cap porosity and B are found by a fixed-point
   * iteration at each update (lagged P, Y, G), as in PHYSICS_NOTES §3 item 7.
   */
  template <typename EOS>
  class BreakageModel : public MaterialCore<EOS>
  {
  public:
    BreakageModel(const EOS                &eos,
                  const double              rho_s0,
                  const ThermalModel       &thermal,
                  const MeltCurves         &melt,
                  const BreakageParameters &parameters)
      : MaterialCore<EOS>(eos, rho_s0, thermal, melt)
      , p(parameters)
    {}

    static std::string
    name()
    {
      return "breakage";
    }

    PointState
    initial_state(const double T, const bool stress_free) const
    {
      PointState s =
        this->make_initial_state(p.initial_porosity, T, stress_free);
      s.breakage = p.B0;
      return s;
    }

    /// Transition weight of eq. (12) with x = m1 <eps_v - eps_vH>.
    double
    transition(const double eps_v) const
    {
      const double x = p.m1 * std::max(eps_v - p.eps_vH, 0.);
      return x * x / (1. + x * x);
    }

    /// Granular part of eq. (13) (without the transition weight).
    double
    granular_modulus(const double eps_v, const double phi, const double B) const
    {
      const double s = 1. - phi;
      return p.g0 * (1. - p.zeta * B) * s * s * s * (1. + eps_v) * eps_v;
    }

    /// Shear modulus, eq. (13), floored at a fraction of g0.
    double
    shear_modulus(const double eps_v, const double phi, const double B) const
    {
      const double a = transition(eps_v);
      return std::max((1. - a) * granular_modulus(eps_v, phi, B) + a * p.g0s,
                      p.minimum_shear_modulus * p.g0);
    }

    /// Yield stress, eq. (11) (Lundborg forms; friction added to My).
    double
    yield_stress(const double P, const double eps_v) const
    {
      const double a  = transition(eps_v);
      const double Pp = std::max(P, 0.);
      const double x1 = (p.My + p.friction) * Pp / p.Ys0;
      const double x2 = p.Myhi * Pp / p.Ys0;
      return p.Ys0 * ((1. - a) * x1 / (1. + x1) + a * x2 / (1. + x2));
    }

    /// Compaction cap P_c(phi, B) = min(P_g, P_m): the granular cap
    /// P_g = Ys0 (1 - zeta B)[(phi_max - phi)/(phi - phi_min)]^(1/m)
    /// (PHYSICS_NOTES §3 item 3; rearrangement and breakage, infinite at
    /// phi_min) and the hollow-sphere pore collapse of the grain matrix,
    /// P_m = (2/3) Y_m ln(1/phi) (Carroll & Holt 1972), which crushes the
    /// pores out (phi < 1e-3 above 4.6 Y_m). Both rise as phi falls.
    double
    cap_pressure(const double phi, const double B) const
    {
      if (phi <= 0.)
        return std::numeric_limits<double>::max();
      const double P_m = 2. / 3. * p.pore_collapse_yield * std::log(1. / phi);
      if (phi <= p.phi_min)
        return P_m;
      const double x = std::max(p.phi_max - phi, 0.) / (phi - p.phi_min);
      return std::min(P_m, p.Ys0 * (1. - p.zeta * B) * std::pow(x, 1. / p.m));
    }

    /// Critical-state porosity phi_cs(B) (item 5).
    double
    critical_porosity(const double B) const
    {
      return p.phi_min +
             (p.phi_b - p.phi_min) * std::pow(std::max(1. - B / p.b, 0.), p.m);
    }

    /// Breakage weight A_B(phi)/beta_B in [0, 1] (item 4).
    double
    breakage_weight(const double phi) const
    {
      return std::clamp((phi - p.phi_min) / (p.phi_b - p.phi_min), 0., 1.);
    }

    void
    update_point(const Kinematics &k,
                 const double      rho,
                 const double      e,
                 PointState       &s,
                 PointResponse    &r) const;

    BreakageParameters p;
  };
} // namespace regolith::material

#include <regolith/material/breakage_update.h>
