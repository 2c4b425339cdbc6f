// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/base/exceptions.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace regolith::fv
{
  /// Slope limiters of the MUSCL reconstruction (Toro 2009, §13.8, §14.4).
  enum class SlopeLimiter
  {
    none,
    minmod,
    van_leer,
    monotonized_central
  };

  /// "none|minmod|van Leer|MC", for Patterns::Selection.
  inline std::string
  slope_limiter_names()
  {
    return "none|minmod|van Leer|MC";
  }

  inline SlopeLimiter
  parse_slope_limiter(const std::string &name)
  {
    if (name == "none")
      return SlopeLimiter::none;
    if (name == "minmod")
      return SlopeLimiter::minmod;
    if (name == "van Leer")
      return SlopeLimiter::van_leer;
    if (name == "MC")
      return SlopeLimiter::monotonized_central;
    throw InputError("Parameter <Finite volume/Reconstruction limiter>: "
                     "expected one of " +
                     slope_limiter_names() + ", got '" + name + "'");
  }

  /**
   * The limited slope of a cell from the backward and forward differences
   * a = W_i - W_{i-1} and b = W_{i+1} - W_i:
   * - none: the central slope (a + b)/2 (Fromm; not TVD);
   * - minmod: minmod(a, b);
   * - van Leer: 2ab/(a + b) if ab > 0, else 0 (the harmonic mean);
   * - MC: minmod((a + b)/2, 2a, 2b) (van Leer's monotonized central).
   * All but none give a TVD scheme for Courant numbers <= 1 (Toro 2009,
   * §13.8.2, eq. 13.218 ff.).
   */
  inline double
  limited_slope(const SlopeLimiter limiter, const double a, const double b)
  {
    switch (limiter)
      {
        case SlopeLimiter::none:
          return 0.5 * (a + b);
        case SlopeLimiter::minmod:
          if (a * b <= 0.)
            return 0.;
          return a > 0. ? std::min(a, b) : std::max(a, b);
        case SlopeLimiter::van_leer:
          return a * b > 0. ? 2. * a * b / (a + b) : 0.;
        case SlopeLimiter::monotonized_central:
          {
            if (a * b <= 0.)
              return 0.;
            const double s = a > 0. ? 1. : -1.;
            return s * std::min({0.5 * std::abs(a + b),
                                 2. * std::abs(a),
                                 2. * std::abs(b)});
          }
      }
    return 0.;
  }
} // namespace regolith::fv
