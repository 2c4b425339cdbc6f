// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <regolith/eos/reference_isentrope.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

namespace regolith::eos
{
  /// Coefficients of the Mie–Grüneisen EOS, SI units.
  struct MieGruneisenCoefficients
  {
    double rho0;   ///< kg/m^3
    double c0;     ///< bulk sound speed (Us-up intercept), m/s
    double s;      ///< Us-up slope, dimensionless
    double gamma0; ///< Grüneisen parameter at rho0, dimensionless
  };

  /**
   * Mie–Grüneisen EOS on a linear \f$U_s = c_0 + s u_p\f$ Hugoniot
   * (PHYSICS_NOTES §2): \f$\eta_c = 1 - \rho_0/\rho\f$,
   * \f$P_H = \rho_0 c_0^2\eta_c/(1 - s\eta_c)^2\f$ (compression) or
   * \f$P_H = \rho_0 c_0^2\eta_c\f$ (tension branch, \f$\eta_c < 0\f$),
   * \f$e_H = P_H\eta_c/(2\rho_0)\f$, \f$P = P_H + \Gamma_0\rho_0(e - e_H)\f$ in
   * compression, with \f$\Gamma\rho = \Gamma_0\rho_0\f$ in compression and
   * \f$\Gamma = \Gamma_0\f$ in expansion, where the reference curve is
   * \f$P_r = r P_H\f$, \f$r\f$ ramping linearly from 1 at
   * \f$\rho/\rho_0 = \eta_{cut}\f$ to 0 at \f$\eta_{zero}\f$ (a tension
   * cutoff, as for Tillotson), with its energy
   * \f$e_r' = P_r/\rho^2\f$ (reference_energy()): \f$P = P_r + \Gamma\rho
   * (e - e_r)\f$. Both keep a
   * tenuous phase a gas (the unmodified tension branch gives
   * \f$e_H \sim 10^{14}\f$ J/kg and \f$c \sim 10^7\f$ m/s for steel at
   * 1 kg/m^3) and leave compression unchanged. \f$c^2 = \partial_\rho P +
   * (P/\rho^2)\partial_e P\f$, floored at \f$0.1 c_0\f$; an optional
   * pressure floor \f$P \ge P_{min}\f$ (spall). \f$\eta_c\f$ is capped at
   * \f$0.95/s\f$, where the Hugoniot is singular.
   */
  class MieGruneisen : public MieGruneisenCoefficients
  {
  public:
    MieGruneisen();

    /// See EquationOfStateAdapter and positivity_wave_speed().
    static constexpr bool sound_speed_bounds_positivity = false;

    static std::string
    name()
    {
      return "Mie-Gruneisen";
    }

    static std::string
    parameter_set_names();
    static MieGruneisenCoefficients
    parameter_set(const std::string &set_name);

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm, const std::string &path);

    void
    set_coefficients(const MieGruneisenCoefficients &c);

    /// P and its partial derivatives at constant e and constant rho.
    /// With @p apply_floor false, without the Minimum pressure.
    void
    pressure_and_derivatives(const double rho,
                             const double e,
                             double      &P,
                             double      &P_rho,
                             double      &P_e,
                             const bool   apply_floor = true) const
    {
      const double k     = rho0 * c0 * c0;
      const double eta_c = std::min(1. - rho0 / rho, 0.95 / s);
      const double deta =
        (1. - rho0 / rho < 0.95 / s) ? rho0 / (rho * rho) : 0.;
      double PH, PH_eta;
      if (eta_c >= 0.)
        {
          const double d = 1. - s * eta_c;
          PH             = k * eta_c / (d * d);
          PH_eta         = k * (1. + s * eta_c) / (d * d * d);
        }
      else
        {
          PH     = k * eta_c;
          PH_eta = k;
        }
      const double eH     = PH * eta_c / (2. * rho0);
      const double eH_eta = (PH_eta * eta_c + PH) / (2. * rho0);

      // Expansion: the reference curve's tension ramped to 0 between
      // eta_cut and eta_zero (as Tillotson's), its energy the work of that
      // tension, e_r' = P_r/rho^2 (so that e_r is the 0 K isentrope and the
      // cohesive energy stays bound when the tension is cut), and Gamma =
      // Gamma0 (not Gamma rho = Gamma0 rho0), so that a tenuous phase is a
      // gas, p = Gamma0 rho (e - e_r).
      double Pr = PH, Pr_rho = PH_eta * deta, er = eH, er_rho = eH_eta * deta;
      if (rho < rho0)
        {
          const double eta = rho / rho0;
          double       r = 1., dr = 0.;
          if (tension_cutoff_start > 0. && eta < tension_cutoff_start)
            {
              const bool   ramp  = eta > tension_cutoff_zero;
              const double width = tension_cutoff_start - tension_cutoff_zero;
              r  = ramp ? (eta - tension_cutoff_zero) / width : 0.;
              dr = ramp ? 1. / (rho0 * width) : 0.;
            }
          Pr     = r * PH;
          Pr_rho = dr * PH + r * PH_eta * deta;
          er     = reference_energy(eta);
          er_rho = Pr / (rho * rho);
        }
      const double G     = gamma0 * std::min(rho, rho0);
      const double G_rho = rho < rho0 ? gamma0 : 0.;
      P                  = Pr + G * (e - er);
      P_rho              = Pr_rho + G_rho * (e - er) - G * er_rho;
      P_e                = G;
      if (apply_floor && P < minimum_pressure)
        {
          P     = minimum_pressure;
          P_rho = 0.;
          P_e   = 0.;
        }
    }

    template <typename Number>
    void
    evaluate(const Number &rho, const Number &e, Number &p, Number &c) const
    {
      if constexpr (std::is_same_v<Number, double>)
        evaluate_point(rho, e, p, c);
      else
        for (unsigned int v = 0; v < Number::size(); ++v)
          evaluate_point(rho[v], e[v], p[v], c[v]);
    }

    template <typename Number>
    Number
    internal_energy(const Number &rho, const Number &p) const
    {
      if constexpr (std::is_same_v<Number, double>)
        return internal_energy_point(rho, p);
      else
        {
          Number e;
          for (unsigned int v = 0; v < Number::size(); ++v)
            e[v] = internal_energy_point(rho[v], p[v]);
          return e;
        }
    }

    /// Constant-c_v temperature above the reference isentrope.
    double
    temperature(const double rho, const double e) const
    {
      return reference_temperature + (e - cold_energy(rho)) / specific_heat;
    }

    double
    cold_energy(const double rho) const
    {
      return isentrope.energy(rho);
    }

    /// The energy at T = 0 K of the constant-c_v temperature.
    double
    minimum_internal_energy(const double rho) const
    {
      return cold_energy(rho) - specific_heat * reference_temperature;
    }

    double specific_heat         = 449.;   ///< J/(kg K) (iron, SWIFT)
    double reference_temperature = 300.;   ///< K at e = 0, rho = rho0
    double tension_cutoff_start  = 0.85;   ///< eta_cut; 0 disables
    double tension_cutoff_zero   = 0.80;   ///< eta_zero < eta_cut
    double minimum_pressure      = -1e300; ///< P_min, Pa

  private:
    void
    evaluate_point(const double rho, const double e, double &P, double &c) const
    {
      double P_rho, P_e;
      pressure_and_derivatives(rho, e, P, P_rho, P_e);
      // Floor c >= 0.1 c0 for states far in tension.
      c = std::sqrt(std::max(P_rho + P / (rho * rho) * P_e, 0.01 * c0 * c0));
    }

    double
    internal_energy_point(const double rho, const double p) const
    {
      // P is linear in e above the floor: e = e_r + (p - P_r)/(Gamma rho).
      double P0, P_rho, P_e;
      pressure_and_derivatives(rho, 0., P0, P_rho, P_e, false);
      return (p - P0) / P_e;
    }

    /**
     * The energy of the reference curve in expansion (eta < 1):
     * \f$e_r = \int_{\rho_0}^{\rho} P_r/\rho^2\,d\rho\f$ with
     * \f$P_r = r(\eta)\rho_0c_0^2(1 - 1/\eta)\f$: \f$(k/\rho_0)(1/\eta -
     * 1)^2/2\f$ above eta_cut, plus the integral of the ramp (closed form) down
     * to eta_zero, and constant below.
     */
    double
    reference_energy(const double eta) const
    {
      const double scale = c0 * c0; // k / rho0
      const auto   full  = [](const double x) {
        return 0.5 * (1. / x - 1.) * (1. / x - 1.);
      };
      if (tension_cutoff_start <= 0. || eta >= tension_cutoff_start)
        return scale * full(eta);
      const double z     = tension_cutoff_zero;
      const double width = tension_cutoff_start - z;
      if (width <= 0.) // no tension at all
        return scale * full(tension_cutoff_start);
      const auto ramp = [&](const double x) {
        return (std::log(x) + (1. + z) / x - z / (2. * x * x)) / width;
      };
      const double x = std::max(eta, z);
      return scale * (full(tension_cutoff_start) + ramp(x) -
                      ramp(tension_cutoff_start));
    }

    ReferenceIsentrope isentrope;
  };
} // namespace regolith::eos
