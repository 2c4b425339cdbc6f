// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/physics/exact_riemann_solver.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>

namespace regolith::physics
{
  namespace
  {
    std::string
    describe(const char                   *side,
             const PrimitiveState1D       &state,
             const StiffenedGasParameters &eos)
    {
      std::ostringstream out;
      out.precision(6);
      out << "the " << side << " state (density " << state.density
          << ", velocity " << state.velocity << ", pressure " << state.pressure
          << "; gamma " << eos.gamma << ", pi " << eos.pi << ")";
      return out.str();
    }

    void
    check_state(const char                   *side,
                const PrimitiveState1D       &state,
                const StiffenedGasParameters &eos)
    {
      const std::string what =
        "Exact Riemann solver: " + describe(side, state, eos);
      for (const double v :
           {state.density, state.velocity, state.pressure, eos.gamma, eos.pi})
        if (!std::isfinite(v))
          throw InputError(what + " has a non-finite entry.");
      if (!(eos.gamma > 1.) || !(eos.pi >= 0.))
        throw InputError(what + " needs gamma > 1 and pi >= 0.");
      if (!(state.density > 0.))
        throw InputError(what + " has a non-positive density.");
      if (!(state.pressure + eos.pi > 0.))
        throw InputError(what + " is inadmissible: it needs p + pi > 0.");
    }
  } // namespace



  ExactRiemannSolver::ExactRiemannSolver(
    const PrimitiveState1D       &left_state,
    const PrimitiveState1D       &right_state,
    const StiffenedGasParameters &eos_left,
    const StiffenedGasParameters &eos_right)
  {
    check_state("left", left_state, eos_left);
    check_state("right", right_state, eos_right);
    pi_min               = std::min(eos_left.pi, eos_right.pi);
    const auto make_side = [this](const PrimitiveState1D       &s,
                                  const StiffenedGasParameters &eos) {
      const double P = s.pressure + eos.pi;
      const double c = std::sqrt(eos.gamma * P / s.density);
      return Side{s.density,
                  s.velocity,
                  s.pressure,
                  eos.gamma,
                  eos.pi,
                  c,
                  P,
                  eos.pi - pi_min};
    };
    left  = make_side(left_state, eos_left);
    right = make_side(right_state, eos_right);

    // The star pressure must keep p + pi > 0 on both sides, i.e. x > 0. If
    // the pressure function is non-negative already at x = 0, the materials
    // separate by a vacuum: for equal pi this is the failure of the
    // pressure-positivity condition (4.40).
    double       derivative;
    const double f_left  = pressure_function(left, 0., derivative);
    const double f_right = pressure_function(right, 0., derivative);
    const double f_floor = f_left + f_right + right.u - left.u;
    has_vacuum           = f_floor >= 0.;
    if (has_vacuum)
      {
        // Toro §4.6: each side is brought to x = 0 by its own wave; for the
        // side(s) with pi = pi_min that is a rarefaction to zero density with
        // tail speed u_K -/+ 2c_K/(gamma_K - 1).
        x_star     = 0.;
        left_wave  = star_wave(left, -1., left.u - f_left);
        right_wave = star_wave(right, +1., right.u + f_right);
        return;
      }
    solve_star_pressure();
    const double u_star = 0.5 * (left.u + right.u) +
                          0.5 * (pressure_function(right, x_star, derivative) -
                                 pressure_function(left, x_star, derivative));
    left_wave  = star_wave(left, -1., u_star); // (4.9)
    right_wave = star_wave(right, +1., u_star);
  }



  double
  ExactRiemannSolver::pressure_function(const Side  &side,
                                        const double x,
                                        double      &derivative)
  {
    const double P = x + side.offset, g = side.gamma;
    if (P > side.P)
      {
        // Shock branch of (4.6, 4.7) with A_K, B_K from (4.8); derivative
        // (4.37).
        const double A = 2. / ((g + 1.) * side.rho);
        const double B = (g - 1.) / (g + 1.) * side.P;
        const double q = std::sqrt(A / (P + B));
        derivative     = q * (1. - 0.5 * (P - side.P) / (P + B));
        return (P - side.P) * q;
      }
    // Rarefaction branch of (4.6, 4.7); derivative (4.37).
    const double ratio = P / side.P;
    derivative = std::pow(ratio, -0.5 * (g + 1.) / g) / (side.rho * side.c);
    return 2. * side.c / (g - 1.) * (std::pow(ratio, 0.5 * (g - 1.) / g) - 1.);
  }



  double
  ExactRiemannSolver::initial_guess() const
  {
    // Toro's adaptive choice (§4.3.2, §9.5), in x = p + pi_min.
    const double du    = right.u - left.u;
    const double p_min = std::min(left.p, right.p);
    const double p_max = std::max(left.p, right.p);
    // Primitive-variable guess (4.47).
    const double p_pv = 0.5 * (left.p + right.p) - 0.125 * du *
                                                     (left.rho + right.rho) *
                                                     (left.c + right.c);
    const bool same_eos = left.gamma == right.gamma && left.pi == right.pi;
    if (p_pv < p_min && same_eos)
      {
        // Two-rarefaction guess (4.46), exact for two rarefactions; here
        // x = P on both sides.
        const double z   = 0.5 * (left.gamma - 1.) / left.gamma;
        const double num = left.c + right.c - 0.5 * (left.gamma - 1.) * du;
        const double den =
          left.c / std::pow(left.P, z) + right.c / std::pow(right.P, z);
        return std::pow(num / den, 1. / z);
      }
    if (p_pv > p_max)
      {
        // Two-shock guess (4.48) with p_0 = p_pv.
        const auto g_K = [p_pv](const Side &s) {
          const double A = 2. / ((s.gamma + 1.) * s.rho);
          const double B = (s.gamma - 1.) / (s.gamma + 1.) * s.P;
          return std::sqrt(A / (p_pv + s.pi + B));
        };
        const double gL = g_K(left), gR = g_K(right);
        return (gL * left.p + gR * right.p - du) / (gL + gR) + pi_min;
      }
    return p_pv + pi_min;
  }



  void
  ExactRiemannSolver::solve_star_pressure()
  {
    const double du = right.u - left.u;
    double       dL, dR;
    const auto   residual = [&](const double x) {
      return pressure_function(left, x, dL) + pressure_function(right, x, dR) +
             du;
    };
    // Near x = 0 the rarefaction of a side with pi = pi_min makes f grow like
    // x^z, z = (gamma - 1)/(2 gamma), so we bisect in y = x^z.
    double z = 1.;
    for (const Side *s : {&left, &right})
      if (s->offset == 0.)
        z = std::min(z, 0.5 * (s->gamma - 1.) / s->gamma);

    // Newton iteration (4.44) in x, safeguarded by the bracket [lo, hi]: f is
    // increasing and concave, so a step from below the root stays below it,
    // while one from above may leave the bracket; then we bisect in y.
    // Tolerances are relative to x (to p for an ideal gas).
    const double tol   = 1.e-14;
    const double scale = std::max(left.p, right.p) + pi_min;
    double       lo = 0., hi = std::numeric_limits<double>::infinity();
    double       x         = std::max(initial_guess(), 1.e-8 * scale);
    double       last_step = std::numeric_limits<double>::infinity();
    for (unsigned int it = 0; it < 100; ++it)
      {
        const double f = residual(x);
        if (f == 0.)
          break;
        (f < 0. ? lo : hi)  = x;
        const double newton = x - f / (dL + dR);
        const bool   inside = newton > lo && newton < hi;
        const double step   = std::abs(newton - x);
        if (step <= tol * x)
          {
            x = inside ? newton : x;
            break;
          }
        // Round-off in f: the steps stopped shrinking in the last few ulps.
        if (step <= 1.e-12 * x && step >= last_step)
          break;
        last_step = step;
        if (inside)
          x = newton;
        else
          {
            x = std::pow(0.5 * (std::pow(lo, z) + std::pow(hi, z)), 1. / z);
            if (!(x > lo && x < hi))
              x = 0.5 * (lo + hi);
          }
        if (hi - lo <= tol * x)
          break;
      }
    x_star = x;
  }



  ExactRiemannSolver::Wave
  ExactRiemannSolver::star_wave(const Side  &side,
                                const double sign,
                                const double u_star) const
  {
    const double g = side.gamma, ratio = (x_star + side.offset) / side.P;
    Wave         w;
    w.u_star = u_star;
    w.shock  = ratio > 1.;
    if (w.shock)
      {
        // Star density (4.50, 4.57) and shock speed (4.52, 4.59).
        const double g6 = (g - 1.) / (g + 1.);
        w.rho_star      = side.rho * (ratio + g6) / (g6 * ratio + 1.);
        w.head          = w.tail =
          side.u + sign * side.c *
                     std::sqrt(0.5 * (g + 1.) / g * ratio + 0.5 * (g - 1.) / g);
      }
    else
      {
        // Star density (4.53, 4.60), head and tail speeds (4.55, 4.62).
        w.rho_star = side.rho * std::pow(ratio, 1. / g);
        w.head     = side.u + sign * side.c;
        w.tail = u_star + sign * side.c * std::pow(ratio, 0.5 * (g - 1.) / g);
      }
    return w;
  }



  PrimitiveState1D
  ExactRiemannSolver::sample_side(const Side  &side,
                                  const double sign,
                                  const Wave  &wave,
                                  const double xi) const
  {
    // Toro §4.5: sign * (xi - speed) >= 0 means "beyond the wave", on the
    // side of the undisturbed state.
    if (sign * (xi - wave.head) >= 0.)
      return {side.rho, side.u, side.p};
    if (sign * (xi - wave.tail) > 0.)
      {
        // Inside the rarefaction fan, (4.56) and (4.63).
        const double g = side.gamma;
        const double base =
          std::max(2. / (g + 1.) -
                     sign * (g - 1.) / ((g + 1.) * side.c) * (side.u - xi),
                   0.); // >= 0 but for round-off at a vacuum front
        return {side.rho * std::pow(base, 2. / (g - 1.)),
                2. / (g + 1.) * (-sign * side.c + 0.5 * (g - 1.) * side.u + xi),
                side.P * std::pow(base, 2. * g / (g - 1.)) - side.pi};
      }
    if (sign * (xi - wave.u_star) >= 0.)
      return {wave.rho_star, wave.u_star, star_pressure()};
    return {0., xi, star_pressure()}; // vacuum
  }



  PrimitiveState1D
  ExactRiemannSolver::sample(const double xi) const
  {
    if (is_left_material(xi))
      return sample_side(left, -1., left_wave, xi);
    return sample_side(right, +1., right_wave, xi);
  }
} // namespace regolith::physics
