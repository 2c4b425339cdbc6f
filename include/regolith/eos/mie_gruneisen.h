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
   * (PHYSICS_NOTES §2), with \f$\Gamma\rho = \Gamma_0\rho_0\f$:
   * \f$\eta_c = 1 - \rho_0/\rho\f$,
   * \f$P_H = \rho_0 c_0^2\eta_c/(1 - s\eta_c)^2\f$ (compression) or
   * \f$P_H = \rho_0 c_0^2\eta_c\f$ (tension branch, \f$\eta_c < 0\f$),
   * \f$e_H = P_H\eta_c/(2\rho_0)\f$, \f$P = P_H + \Gamma_0\rho_0(e - e_H)\f$,
   * \f$c^2 = P_H' - \Gamma_0\rho_0 e_H' + P\Gamma_0\rho_0/\rho^2\f$.
   * \f$\eta_c\f$ is capped at \f$0.95/s\f$, where the Hugoniot is singular.
   */
  class MieGruneisen : public MieGruneisenCoefficients
  {
  public:
    MieGruneisen();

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
    void
    pressure_and_derivatives(const double rho,
                             const double e,
                             double      &P,
                             double      &P_rho,
                             double      &P_e) const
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
      P                   = PH + gamma0 * rho0 * (e - eH);
      P_rho               = (PH_eta - gamma0 * rho0 * eH_eta) * deta;
      P_e                 = gamma0 * rho0;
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

    double specific_heat         = 449.; ///< J/(kg K) (iron, SWIFT)
    double reference_temperature = 300.; ///< K at e = 0, rho = rho0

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
      // P is linear in e: e = e_H + (p - P_H)/(Gamma0 rho0).
      double P0, P_rho, P_e;
      pressure_and_derivatives(rho, 0., P0, P_rho, P_e);
      return (p - P0) / P_e;
    }

    ReferenceIsentrope isentrope;
  };
} // namespace regolith::eos
