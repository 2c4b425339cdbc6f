// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/material/hugoniot.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace regolith::material
{
  namespace
  {
    /**
     * The shocked state of @p shocked (v2 -> momentum residual, filling the
     * state) with the first root of the residual below v1: v2 = v1 (1 - x)
     * bracketed on a geometric scan of x from 1e-7 and refined by
     * bisection; then the relative residuals of the three jump conditions,
     * recomputed from the state. Throws UnphysicalStateError (with @p what)
     * if no root is found.
     */
    template <typename Shocked>
    HugoniotState
    solve_jump(const PointState  &initial,
               const double       Px1,
               const Shocked     &shocked,
               const std::string &what)
    {
      const double  v1 = 1. / initial.density;
      HugoniotState h;
      double        x_lo = 1e-7, x_hi = x_lo;
      double        f_lo = shocked(v1 * (1. - x_lo), h), f_hi = f_lo;
      bool          bracketed = false;
      for (unsigned int i = 0; i < 400 && !bracketed; ++i)
        {
          x_lo      = x_hi;
          f_lo      = f_hi;
          x_hi      = std::min(x_hi * 1.1, 1. - 1e-3 * (1. - x_hi) - 1e-6);
          f_hi      = shocked(v1 * (1. - x_hi), h);
          bracketed = (f_lo < 0.) && (f_hi >= 0.);
        }
      if (!bracketed)
        throw UnphysicalStateError(what);
      for (unsigned int i = 0; i < 200 && x_hi - x_lo > 1e-16; ++i)
        {
          const double x                                 = 0.5 * (x_lo + x_hi);
          (shocked(v1 * (1. - x), h) < 0. ? x_lo : x_hi) = x;
        }
      shocked(v1 * (1. - 0.5 * (x_lo + x_hi)), h);

      const double rho2 = h.state.density, v2 = 1. / rho2;
      const double Us = h.shock_velocity, up = h.particle_velocity;
      const double rho1 = initial.density;
      h.mass_residual =
        std::abs(rho1 * Us - rho2 * (Us - up)) / std::abs(rho1 * Us);
      h.momentum_residual = std::abs(h.normal_stress - Px1 - rho1 * Us * up) /
                            std::max(std::abs(h.normal_stress - Px1), 1.);
      const double de = h.state.internal_energy - initial.internal_energy;
      h.energy_residual =
        std::abs(de - 0.5 * (Px1 + h.normal_stress) * (v1 - v2)) /
        std::max(std::abs(de), 1e-300);
      return h;
    }

    /// One uniaxial-strain Cayley step from volume v to v_next (F_xx =
    /// v_next/v exactly with dt = 1).
    Kinematics
    uniaxial_step(const double v, const double v_next)
    {
      const double ratio = v_next / v;
      Kinematics   k;
      k.time_step               = 1.;
      k.velocity_gradient[0][0] = 2. * (ratio - 1.) / (ratio + 1.);
      return k;
    }
  } // namespace


  HugoniotState
  solve_hugoniot(const ConstitutiveModel &model,
                 const PointState        &initial,
                 const double             velocity,
                 const bool               given_shock_velocity)
  {
    const PointResponse r1                = model.response(initial);
    const double        v1                = 1. / initial.density;
    const double        Px1               = -r1.stress[0][0];
    const double        e1                = initial.internal_energy;
    const auto          particle_velocity = [&](const double v2) {
      return given_shock_velocity ? velocity * (1. - v2 / v1) : velocity;
    };
    // State after a single uniaxial step to v2, and the momentum residual.
    const auto shocked = [&](const double v2, HugoniotState &out) {
      const double up = particle_velocity(v2);
      const double e2 = e1 + Px1 * (v1 - v2) + 0.5 * up * up;
      out.state       = initial;
      model.update(uniaxial_step(v1, v2), 1. / v2, e2, out.state, out.response);
      out.particle_velocity = up;
      out.shock_velocity    = up * v1 / (v1 - v2);
      out.normal_stress     = -out.response.stress[0][0];
      return out.normal_stress - Px1 - up * up / (v1 - v2);
    };
    return solve_jump(initial,
                      Px1,
                      shocked,
                      "Hugoniot: no shocked state found for velocity " +
                        std::to_string(velocity) + " m/s");
  }


  HugoniotState
  solve_steady_shock(const ConstitutiveModel &model,
                     const PointState        &initial,
                     const double             velocity,
                     const unsigned int       n_steps)
  {
    const PointResponse r1  = model.response(initial);
    const double        v1  = 1. / initial.density;
    const double        Px1 = -r1.stress[0][0];
    const double        e1  = initial.internal_energy;
    const double        up  = velocity;
    // March along the Rayleigh line to v2 in n_steps steps; the momentum
    // residual at the end.
    const auto shocked = [&](const double v2, HugoniotState &out) {
      const double j2 = up * up / ((v1 - v2) * (v1 - v2));
      out.state       = initial;
      double v        = v1;
      for (unsigned int i = 1; i <= n_steps; ++i)
        {
          const double v_next = v1 + (v2 - v1) * i / n_steps;
          const double e =
            e1 + Px1 * (v1 - v_next) + 0.5 * j2 * (v1 - v_next) * (v1 - v_next);
          model.update(uniaxial_step(v, v_next),
                       1. / v_next,
                       e,
                       out.state,
                       out.response);
          v = v_next;
        }
      out.particle_velocity = up;
      out.shock_velocity    = up * v1 / (v1 - v2);
      out.normal_stress     = -out.response.stress[0][0];
      return out.normal_stress - Px1 - up * up / (v1 - v2);
    };
    return solve_jump(initial,
                      Px1,
                      shocked,
                      "steady shock: no end state found for velocity " +
                        std::to_string(velocity) + " m/s");
  }
} // namespace regolith::material
