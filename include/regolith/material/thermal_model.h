// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace regolith::material
{
  /**
   * The paper's heat capacity \f$C_v(\theta) = a + b\theta + c/\theta^2\f$
   * (section 2.2; a = 868 J/kg/K, b = 0.1788 J/kg/K^2, c = -1.83e7 J K/kg)
   * and the thermal energy
   * \f$e_{th}(\theta) = a(\theta - \theta_r) + (b/2)(\theta^2 - \theta_r^2)
   * - c(1/\theta - 1/\theta_r)\f$ (PHYSICS_NOTES §5), zero at the reference
   * temperature \f$\theta_r\f$. \f$C_v\f$ vanishes at 143 K and is negative
   * below, so below the floor \f$\theta_f\f$ it is held at \f$C_v(\theta_f)\f$
   * and \f$e_{th}\f$ is extended linearly: the inversion is then monotone
   * and defined for every energy.
   */
  class ThermalModel
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm, const std::string &path);

    /// Heat capacity in J/(kg K) (constant below the floor).
    double
    heat_capacity(const double T) const
    {
      const double t = std::max(T, temperature_floor);
      return a + b * t + c / (t * t);
    }

    /// Thermal energy relative to the reference temperature, J/kg.
    double
    thermal_energy(const double T) const
    {
      if (T < temperature_floor)
        return primitive(temperature_floor) - primitive(reference_temperature) +
               heat_capacity(temperature_floor) * (T - temperature_floor);
      return primitive(T) - primitive(reference_temperature);
    }

    /**
     * Temperature from the thermal energy: Newton from 1000 K, safeguarded
     * by a bracket, to 1e-12 relative (PHYSICS_NOTES §5).
     */
    double
    temperature(const double e_th) const
    {
      const double e_floor = thermal_energy(temperature_floor);
      if (e_th <= e_floor)
        return temperature_floor +
               (e_th - e_floor) / heat_capacity(temperature_floor);
      double lo = temperature_floor, hi = std::max(2. * temperature_floor, 1e3);
      while (thermal_energy(hi) < e_th)
        hi *= 2.;
      double T = std::min(1e3, hi);
      for (unsigned int k = 0; k < 100; ++k)
        {
          const double f = thermal_energy(T) - e_th;
          if (f > 0.)
            hi = T;
          else
            lo = T;
          double T_new = T - f / heat_capacity(T);
          if (!(T_new > lo && T_new < hi))
            T_new = 0.5 * (lo + hi);
          if (std::abs(T_new - T) <= 1e-13 * T)
            return T_new;
          T = T_new;
        }
      return T;
    }

    double a                     = 868.;    ///< J/(kg K)
    double b                     = 0.1788;  ///< J/(kg K^2)
    double c                     = -1.83e7; ///< J K/kg
    double reference_temperature = 300.;    ///< K, where e_th = 0
    double temperature_floor     = 200.;    ///< K, C_v constant below

  private:
    /// Antiderivative of C_v.
    double
    primitive(const double T) const
    {
      return a * T + 0.5 * b * T * T - c / T;
    }
  };
} // namespace regolith::material
