// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <string>

namespace regolith::eos
{
  /**
   * Stiffened gas (Harlow & Amsden 1971; Saurel & Abgrall 1999):
   * \f$p = (\gamma - 1)\rho e - \gamma\pi\f$,
   * \f$c^2 = \gamma (p + \pi)/\rho\f$, and with the Le Métayer et al. (2004)
   * caloric closure \f$e = c_v T + \pi/\rho\f$. A state is admissible when
   * \f$p + \pi > 0\f$, i.e. \f$e > \pi/\rho\f$.
   */
  class StiffenedGas
  {
  public:
    StiffenedGas(const double gamma = 4.4,
                 const double pi    = 6.e8,
                 const double cv    = 1816.);

    /// See EquationOfStateAdapter and positivity_wave_speed().
    static constexpr bool sound_speed_bounds_positivity = false;

    static std::string
    name()
    {
      return "stiffened gas";
    }

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm, const std::string &path);

    template <typename Number>
    void
    evaluate(const Number &rho, const Number &e, Number &p, Number &c) const
    {
      using std::abs;
      using std::sqrt;
      p = (gamma - 1.) * rho * e - gamma * pi;
      c = sqrt(gamma * abs(p + pi) / rho);
    }

    template <typename Number>
    Number
    internal_energy(const Number &rho, const Number &p) const
    {
      return (p + gamma * pi) / ((gamma - 1.) * rho);
    }

    double
    temperature(const double rho, const double e) const
    {
      return (e - pi / rho) / cv;
    }

    double
    minimum_internal_energy(const double rho) const
    {
      return pi / rho;
    }

    double gamma;
    double pi;
    double cv;
  };
} // namespace regolith::eos
