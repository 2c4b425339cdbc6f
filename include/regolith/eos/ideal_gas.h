// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <string>

namespace regolith::eos
{
  /**
   * Polytropic ideal gas: \f$p = (\gamma - 1)\rho e\f$,
   * \f$c^2 = \gamma p/\rho\f$, \f$T = e/c_v\f$.
   */
  class IdealGas
  {
  public:
    IdealGas(const double gamma = 1.4, const double cv = 717.5);

    /// See EquationOfStateAdapter and positivity_wave_speed().
    static constexpr bool sound_speed_bounds_positivity = true;

    static std::string
    name()
    {
      return "ideal gas";
    }

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    /// Reads the current subsection; @p path names it in error messages.
    void
    parse_parameters(dealii::ParameterHandler &prm, const std::string &path);

    template <typename Number>
    void
    evaluate(const Number &rho, const Number &e, Number &p, Number &c) const
    {
      using std::abs;
      using std::sqrt;
      p = (gamma - 1.) * rho * e;
      // c^2 = gamma p / rho = gamma (gamma - 1) e, without a division.
      // abs() keeps the sound speed defined for slightly negative e, which
      // the unphysical-state guard reports; it never enters valid states.
      c = sqrt((gamma * (gamma - 1.)) * abs(e));
    }

    template <typename Number>
    Number
    internal_energy(const Number &rho, const Number &p) const
    {
      return p / ((gamma - 1.) * rho);
    }

    double
    temperature(const double /*rho*/, const double e) const
    {
      return e / cv;
    }

    double
    minimum_internal_energy(const double /*rho*/) const
    {
      return 0.;
    }

    double gamma;
    double cv;
  };
} // namespace regolith::eos
