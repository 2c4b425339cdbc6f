// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/material/breakage_model.h>

namespace regolith::material
{
  /**
   * One update of the breakage model (PHYSICS_NOTES §3 item 7): elastic
   * trial of B'_e at fixed phi, cap return for phi, return to the yield
   * surface for Gamma dt, then shear-driven porosity (eq. 10c), breakage
   * (eq. 10a, integrated exactly for a constant weight) and the stored
   * energy W = G (alpha_1 - 3)/2 that the EOS energy excludes. P, Y and G are
   * lagged and the sequence is repeated until the porosity settles.
   */
  template <typename EOS>
  void
  BreakageModel<EOS>::update_point(const Kinematics &k,
                                   const double      rho,
                                   const double      e,
                                   PointState       &s,
                                   PointResponse    &r) const
  {
    namespace ed               = elastic_distortion;
    const double rho_s0        = this->rho_s0;
    const double phi_old       = s.porosity;
    const double B_old         = s.breakage;
    const double inelastic_old = s.plastic_strain + s.compaction_strain;

    const dealii::SymmetricTensor<2, 3> Be_trial =
      ed::push_forward(ed::relative_deformation(k.velocity_gradient,
                                                k.time_step),
                       s.distortion);

    const auto eps_v_of = [&](const double phi) {
      return rho / ((1. - phi) * rho_s0) - 1.;
    };
    double W = 0.5 * shear_modulus(eps_v_of(phi_old), phi_old, B_old) *
               (dealii::trace(Be_trial) - 3.);
    double     e_eos = e - W / rho;
    const auto solid = [&](const double phi, double &P_s, double &c_s) {
      this->solid_pressure(rho / (1. - phi), e_eos, P_s, c_s);
    };
    const auto P_of = [&](const double phi) {
      double P_s, c_s;
      solid(phi, P_s, c_s);
      return (1. - phi) * P_s;
    };
    // Strength vanishes with melt: G and Y times the share retained at the
    // trial state (MaterialCore::strength_retained()).
    const double retained =
      this->strength_retained(rho / (1. - phi_old), e_eos, P_of(phi_old));
    W *= retained;

    double phi = phi_old, phi_c = phi_old, B = B_old, dgamma = 0., G = 0.;
    double Y = 0., P_s_c = 0.;
    dealii::SymmetricTensor<2, 3> Be = Be_trial;
    for (unsigned int pass = 0; pass < 6; ++pass)
      {
        e_eos = e - W / rho;
        // Cap: lower phi until (1 - phi) P_s(rho/(1 - phi), e) = P_c(phi, B).
        phi_c = phi_old;
        if (phi_old > 0. && P_of(phi_old) > cap_pressure(phi_old, B))
          {
            double lo = 0., hi = phi_old;
            for (unsigned int it = 0; it < 60; ++it)
              {
                const double mid                             = 0.5 * (lo + hi);
                (P_of(mid) > cap_pressure(mid, B) ? hi : lo) = mid;
              }
            phi_c = 0.5 * (lo + hi);
          }
        // Distortional return at the cap porosity.
        const double eps_c = eps_v_of(phi_c);
        double       c_s;
        solid(phi_c, P_s_c, c_s);
        G      = retained * shear_modulus(eps_c, phi_c, B_old);
        Y      = retained * yield_stress((1. - phi_c) * P_s_c, eps_c);
        Be     = Be_trial;
        dgamma = ed::return_to_yield(Be, G, Y);
        // Shear-driven porosity, eq. (10c), dilatancy bounded by friction.
        double A_phi =
          (phi_c - critical_porosity(B_old)) / (p.phi_max - p.phi_min);
        if (A_phi < 0.)
          A_phi = std::max(A_phi, -p.dilatancy_bound * Y / std::max(P_s_c, 1.));
        double phi_new = std::clamp(phi_c - dgamma * A_phi, 0., p.phi_max);
        // Bulking stays inside the cap: P(phi) - P_c(phi) rises with phi, so
        // its root bounds the admissible porosity at (rho, e).
        if (phi_new > phi_c && P_of(phi_new) > cap_pressure(phi_new, B))
          {
            double lo = phi_c, hi = phi_new;
            for (unsigned int it = 0; it < 60; ++it)
              {
                const double mid                             = 0.5 * (lo + hi);
                (P_of(mid) > cap_pressure(mid, B) ? hi : lo) = mid;
              }
            phi_new = lo;
          }
        // Breakage, eq. (10a): dB = beta_B w(phi) (b - B) d(inelastic),
        // active past the onset strain eps_vc.
        const double d_compaction  = (phi_old - phi_c) / (1. - phi_c);
        const double inelastic_new = inelastic_old + dgamma + d_compaction;
        const double d_eff =
          std::max(0., inelastic_new - std::max(inelastic_old, p.eps_vc));
        B = B_old >= p.b ?
              B_old :
              p.b - (p.b - B_old) *
                      std::exp(-p.beta_B * breakage_weight(phi_c) * d_eff);
        W = 0.5 * retained * shear_modulus(eps_v_of(phi_new), phi_new, B) *
            (dealii::trace(Be) - 3.);
        const bool settled = std::abs(phi_new - phi) <= 1e-14;
        phi                = phi_new;
        if (settled && pass > 0)
          break;
      }

    // Final state.
    e_eos              = e - W / rho;
    const double eps_v = eps_v_of(phi);
    const double G_end = retained * shear_modulus(eps_v, phi, B);
    double       P_s, c_s;
    solid(phi, P_s, c_s);
    const double P = (1. - phi) * P_s;

    r = PointResponse();
    r.stress =
      -P * dealii::unit_symmetric_tensor<3>() + G_end * dealii::deviator(Be);
    r.pressure       = P;
    r.solid_pressure = P_s;
    r.solid_density  = rho / (1. - phi);
    r.sound_speed    = std::sqrt(c_s * c_s + 4. * G_end / (3. * rho));
    r.shear_modulus  = G_end;
    r.yield_stress   = Y;
    r.stored_energy  = W / rho;
    // rho Dis = Y Gamma - P_s dphi + E_B dB with
    // E_B = -dW/dB = (alpha_1 - 3)/2 (1 - a) g0 zeta (1-phi)^3 (1+eps) eps.
    const double a   = transition(eps_v);
    const double E_B = 0.5 * retained * (dealii::trace(Be) - 3.) * (1. - a) *
                       p.zeta * std::max(granular_modulus(eps_v, phi, 0.), 0.);
    r.dissipation_increment =
      (Y * dgamma - P_s_c * (phi - phi_old) + E_B * (B - B_old)) / rho;
    this->thermal_response(r.solid_density, e_eos, r);

    s.distortion = Be;
    s.compaction_strain += (phi_old - phi_c) / (1. - phi_c);
    s.plastic_strain += dgamma;
    s.porosity        = phi;
    s.breakage        = B;
    s.density         = rho;
    s.internal_energy = e;
    s.dissipation += r.dissipation_increment;
  }
} // namespace regolith::material
