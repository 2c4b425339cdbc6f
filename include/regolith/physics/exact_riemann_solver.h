// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

namespace regolith::physics
{
  /**
   * A one-dimensional primitive state.
   */
  struct PrimitiveState1D
  {
    double density;
    double velocity;
    double pressure;
  };

  /**
   * Stiffened gas \f$p = (\gamma - 1)\rho e - \gamma\pi\f$; \f$\pi = 0\f$ is
   * the ideal gas. A state is admissible when \f$p + \pi > 0\f$.
   */
  struct StiffenedGasParameters
  {
    double gamma;
    double pi = 0.;
  };

  /**
   * The exact solution of the Riemann problem for the Euler equations with a
   * (possibly different) stiffened gas on either side, following Toro,
   * "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed.,
   * ch. 4. The stiffened gas enters through the shifted pressure
   * \f$P = p + \pi\f$ of each side, in which all of Toro's ideal-gas
   * formulas hold unchanged with \f$c^2 = \gamma P/\rho\f$.
   *
   * The star pressure is the root of the pressure function
   * \f$f_L(p) + f_R(p) + u_R - u_L = 0\f$ (4.5), found by a Newton iteration
   * (4.44) from Toro's adaptive initial guess (§4.3.2, §9.5), safeguarded
   * by a bracket and bisection so that it never leaves the admissible range
   * \f$p > p_\text{floor} = \max(-\pi_L, -\pi_R)\f$, and converged to
   * \f$10^{-14}\f$ relative in \f$p - p_\text{floor}\f$ (which the
   * iteration uses as its variable, so that near-vacuum star states keep
   * full relative precision).
   *
   * If \f$f_L + f_R + \Delta u \ge 0\f$ already at \f$p_\text{floor}\f$, no
   * star state exists and a vacuum forms (§4.6). For equal \f$\pi\f$ (the
   * ideal gas in particular) this is the failure of the pressure-positivity
   * condition (4.40): both sides rarefy to zero density, \f$p + \pi = 0\f$,
   * their tails moving at \f$u_K \mp 2c_K/(\gamma_K - 1)\f$.
   * With \f$\pi_L \ne \pi_R\f$ only the side with the smaller \f$\pi\f$
   * reaches zero density; the other side is brought to \f$p_\text{floor}\f$
   * by its own wave and keeps a non-zero star density. The star pressure is
   * \f$p_\text{floor}\f$ (0 for an ideal gas), and sample() returns the
   * vacuum state \f$(0, \xi, p_\text{floor})\f$ between the two sides (the
   * velocity \f$u = \xi\f$ continues the fans; it carries no mass).
   *
   * The constructor throws regolith::InputError for a non-positive density,
   * \f$\gamma \le 1\f$, \f$\pi < 0\f$, \f$p + \pi \le 0\f$ or a
   * non-finite entry.
   */
  class ExactRiemannSolver
  {
  public:
    ExactRiemannSolver(const PrimitiveState1D       &left,
                       const PrimitiveState1D       &right,
                       const StiffenedGasParameters &eos_left,
                       const StiffenedGasParameters &eos_right);

    /** Star pressure p*; max(-pi_L, -pi_R) if a vacuum forms. */
    double
    star_pressure() const
    {
      return x_star - pi_min;
    }
    /**
     * Contact velocity u* (4.9). If a vacuum forms, the midpoint between the
     * velocities of its two edges, which is where is_left_material() divides
     * it.
     */
    double
    star_velocity() const
    {
      return 0.5 * (left_wave.u_star + right_wave.u_star);
    }
    /**
     * Densities between the left wave and the contact, and between the
     * contact and the right wave; for a vacuum 0 on the side(s) with the
     * smaller pi.
     */
    double
    star_density_left() const
    {
      return left_wave.rho_star;
    }
    double
    star_density_right() const
    {
      return right_wave.rho_star;
    }

    /**
     * Speeds of the left and right waves: for a shock its speed (head and
     * tail equal), for a rarefaction the speeds of its head (facing the
     * undisturbed state) and tail (facing the star region or vacuum).
     */
    double
    left_head_speed() const
    {
      return left_wave.head;
    }
    double
    left_tail_speed() const
    {
      return left_wave.tail;
    }
    double
    right_head_speed() const
    {
      return right_wave.head;
    }
    double
    right_tail_speed() const
    {
      return right_wave.tail;
    }
    bool
    left_wave_is_shock() const
    {
      return left_wave.shock;
    }
    bool
    right_wave_is_shock() const
    {
      return right_wave.shock;
    }
    /** Whether the left and right states separate by a vacuum. */
    bool
    vacuum() const
    {
      return has_vacuum;
    }

    /** The state at \f$x/t = \xi\f$, the interface being at \f$\xi = 0\f$. */
    PrimitiveState1D
    sample(const double xi) const;

    /**
     * Whether \f$\xi\f$ lies left of the contact (at it counts as left), i.e.
     * whether the material there is the left one.
     */
    bool
    is_left_material(const double xi) const
    {
      return xi <= star_velocity();
    }

  private:
    /** Data of one side. */
    struct Side
    {
      double rho, u, p, gamma, pi, c;
      /** Shifted pressure p + pi. */
      double P;
      /** pi - min(pi_L, pi_R): P = x + offset at x = p + min(pi_L, pi_R). */
      double offset;
    };

    /** The wave on one side and the star state it leads to. */
    struct Wave
    {
      /** Velocity at this side's edge of the contact (or vacuum). */
      double u_star;
      double rho_star, head, tail;
      bool   shock;
    };

    /**
     * Toro's f_K (4.6, 4.7) at x = p + min(pi_L, pi_R), and its derivative
     * (4.37) in @p derivative. Working in x keeps full relative precision
     * near the lowest admissible pressure, x = 0.
     */
    static double
    pressure_function(const Side &side, const double x, double &derivative);

    /** Toro's adaptive initial guess, as x. */
    double
    initial_guess() const;
    /** Sets x_star to the root of (4.5), given that f < 0 at x = 0. */
    void
    solve_star_pressure();
    /**
     * Star density and wave speeds (4.50-4.62) for the side with @p sign -1
     * (left) or +1 (right), given x_star.
     */
    Wave
    star_wave(const Side &side, const double sign, const double u_star) const;
    /** The state at xi on side @p side (Toro §4.5). */
    PrimitiveState1D
    sample_side(const Side  &side,
                const double sign,
                const Wave  &wave,
                const double xi) const;

    Side   left, right;
    double pi_min;
    /** Star pressure, as x = p* + pi_min. */
    double x_star;
    Wave   left_wave, right_wave;
    bool   has_vacuum;
  };
} // namespace regolith::physics
