// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors

// The exact Riemann solver for ideal and stiffened gases: star states and
// wave speeds against the reference numbers of PHYSICS_NOTES.md §8 (Toro's
// tables, ExactPack, Saurel & Abgrall), vacuum generation and cavitation,
// sample() on Sod, Rankine-Hugoniot conditions across the Sod shock,
// convergence against 40-digit roots, and input checking.

#include <regolith/base/exceptions.h>
#include <regolith/physics/exact_riemann_solver.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <iostream>
#include <string>

using namespace regolith::physics;

namespace
{
  unsigned int n_failures = 0;

  void
  report(const std::string &what, const bool ok)
  {
    std::cout << what << ": " << (ok ? "yes" : "no") << std::endl;
    if (!ok)
      ++n_failures;
  }

  void
  check(const std::string &name,
        const double       value,
        const double       reference,
        const double       tolerance)
  {
    const bool ok = reference == 0. ? std::abs(value) < 1.e-12 :
                                      std::abs(value - reference) <=
                                        tolerance * std::abs(reference);
    std::cout << "  " << name << " = " << value + 0. << " ";
    report("agrees with reference", ok);
  }

  ExactRiemannSolver
  solve(const std::string            &title,
        const PrimitiveState1D       &left,
        const PrimitiveState1D       &right,
        const StiffenedGasParameters &eos_left,
        const StiffenedGasParameters &eos_right)
  {
    std::cout << title << std::endl;
    return ExactRiemannSolver(left, right, eos_left, eos_right);
  }

  // Conserved variables and flux of a primitive state for the Rankine-Hugoniot
  // check.
  void
  conserved_and_flux(const PrimitiveState1D       &w,
                     const StiffenedGasParameters &eos,
                     double (&U)[3],
                     double (&F)[3])
  {
    const double E = (w.pressure + eos.gamma * eos.pi) / (eos.gamma - 1.) +
                     0.5 * w.density * w.velocity * w.velocity;
    U[0] = w.density;
    U[1] = w.density * w.velocity;
    U[2] = E;
    F[0] = U[1];
    F[1] = U[1] * w.velocity + w.pressure;
    F[2] = (E + w.pressure) * w.velocity;
  }
} // namespace

int
main()
{
  std::cout.precision(6);
  const StiffenedGasParameters air{1.4, 0.};

  {
    const auto s = solve("Sod", {1., 0., 1.}, {0.125, 0., 0.1}, air, air);
    check("p*", s.star_pressure(), 0.303130, 1.e-5);
    check("u*", s.star_velocity(), 0.927453, 1.e-5);
    check("rho*L", s.star_density_left(), 0.426319, 1.e-5);
    check("rho*R", s.star_density_right(), 0.265574, 1.e-5);
    check("shock speed", s.right_head_speed(), 1.752156, 1.e-5);
    check("rarefaction head", s.left_head_speed(), -1.183216, 1.e-5);
    check("rarefaction tail", s.left_tail_speed(), -0.070273, 1.e-5);
    report("  left rarefaction, right shock",
           !s.left_wave_is_shock() && s.right_wave_is_shock() &&
             s.right_head_speed() == s.right_tail_speed());

    std::cout << "  sample (xi: rho u p)" << std::endl;
    for (const double xi : {-2., -1., -0.5, 0.5, 1.0, 1.5, 2.0})
      {
        const PrimitiveState1D w = s.sample(xi);
        std::cout << "    " << xi << ": " << w.density << " " << w.velocity + 0.
                  << " " << w.pressure << std::endl;
      }
    // Just inside the fan at its tail, and right of the contact at xi = 1.
    const PrimitiveState1D w_tail = s.sample(s.left_tail_speed() - 1.e-9);
    const PrimitiveState1D w_star = s.sample(1.);
    report("  sample() matches the star states on both sides of the contact",
           std::abs(s.sample(0.5).density - s.star_density_left()) < 1.e-14 &&
             std::abs(w_star.density - s.star_density_right()) < 1.e-14 &&
             std::abs(w_tail.pressure - s.star_pressure()) < 1.e-8 &&
             s.is_left_material(0.9) && !s.is_left_material(0.93));

    // Rankine-Hugoniot: S (U_R - U*) = F(U_R) - F(U*).
    const double S = s.right_head_speed();
    double       U_star[3], F_star[3], U_R[3], F_R[3];
    conserved_and_flux(s.sample(S - 1.e-9), air, U_star, F_star);
    conserved_and_flux(s.sample(S + 1.e-9), air, U_R, F_R);
    bool rh =
      std::abs(s.sample(S - 1.e-9).density - s.star_density_right()) < 1.e-14;
    for (unsigned int k = 0; k < 3; ++k)
      rh =
        rh && std::abs(S * (U_R[k] - U_star[k]) - (F_R[k] - F_star[k])) <=
                1.e-10 * std::max(std::abs(F_star[k]), std::abs(S * U_star[k]));
    report("  Rankine-Hugoniot conditions hold across the shock to 1e-10", rh);
  }

  {
    const auto s =
      solve("Lax", {0.445, 0.698, 3.528}, {0.5, 0., 0.571}, air, air);
    check("p*", s.star_pressure(), 2.466098, 1.e-5);
    check("u*", s.star_velocity(), 1.528723, 1.e-5);
    check("rho*L", s.star_density_left(), 0.344568, 1.e-5);
    check("rho*R", s.star_density_right(), 1.304085, 1.e-5);
    check("shock speed", s.right_head_speed(), 2.479321, 1.e-5);
  }

  {
    const auto s = solve("Toro 123", {1., -2., 0.4}, {1., 2., 0.4}, air, air);
    // The reference has 5 significant digits (0.00189387342...).
    check("p*", s.star_pressure(), 0.0018939, 1.e-4);
    check("u*", s.star_velocity(), 0., 1.e-5);
    check("rho*L", s.star_density_left(), 0.021852, 1.e-5);
    check("rho*R", s.star_density_right(), 0.021852, 1.e-5);
  }

  {
    const auto s = solve("Toro 3", {1., 0., 1000.}, {1., 0., 0.01}, air, air);
    check("p*", s.star_pressure(), 460.8938, 1.e-5);
    check("u*", s.star_velocity(), 19.59745, 1.e-5);
    check("rho*L", s.star_density_left(), 0.575062, 1.e-5);
    check("rho*R", s.star_density_right(), 5.999241, 1.e-5);
    check("shock speed", s.right_head_speed(), 23.5175, 1.e-5);
  }

  {
    const StiffenedGasParameters gas{5. / 3., 0.};
    const auto                   s = solve("LeBlanc",
                         {1., 0., 2. / 3. * 1.e-1},
                         {1.e-2, 0., 2. / 3. * 1.e-10},
                         gas,
                         gas);
    check("p*", s.star_pressure(), 2.89521e-3, 1.e-4);
    check("u*", s.star_velocity(), 0.465984, 1.e-4);
    check("rho*L", s.star_density_left(), 0.152287, 1.e-4);
    check("rho*R", s.star_density_right(), 0.04, 1.e-4);
    check("shock speed", s.right_head_speed(), 0.621312, 1.e-4);
  }

  {
    const StiffenedGasParameters water{4.4, 6.e8};
    const auto                   s =
      solve("Water-air", {1000., 0., 1.e9}, {50., 0., 1.e5}, water, air);
    check("p*", s.star_pressure(), 1.41905e7, 1.e-4);
    check("u*", s.star_velocity(), 482.610, 1.e-4);
    check("rho*L", s.star_density_left(), 804.445, 1.e-4);
    check("rho*R", s.star_density_right(), 288.168, 1.e-4);
    check("air shock speed", s.right_head_speed(), 583.93, 1.e-4);
    check("water rarefaction head", s.left_head_speed(), -2653.3, 1.e-4);
    check("water rarefaction tail", s.left_tail_speed(), -1350.3, 1.e-4);
    report("  water left of the contact, air right of it",
           s.is_left_material(482.) && !s.is_left_material(483.));
  }

  {
    const auto s =
      solve("Vacuum generation", {1., -10., 1.}, {1., 10., 1.}, air, air);
    report("  a vacuum forms",
           s.vacuum() && s.star_density_left() == 0. &&
             s.star_density_right() == 0.);
    std::cout << "  sampled density at xi = 0: " << s.sample(0.).density
              << std::endl;
    // The fans end at the vacuum fronts u -/+ 2c/(gamma-1) = -/+ 5.8167.
    const double front = 10. - 5. * std::sqrt(1.4);
    report("  fans reach zero density at the vacuum fronts",
           std::abs(s.left_tail_speed() + front) < 1.e-12 &&
             std::abs(s.right_tail_speed() - front) < 1.e-12 &&
             s.sample(-front - 1.e-6).density < 1.e-20 &&
             s.sample(-front - 1.e-1).density > 0.);
  }

  {
    // Water in tension next to air: the air expands to zero density at
    // p = 0, the water is shocked up to p = 0, and a vacuum opens between.
    const StiffenedGasParameters water{4.4, 6.e8};
    const auto                   s = solve("Cavitation, water in tension | air",
                         {1000., 0., -1.e8},
                         {1., 0., 1.},
                         water,
                         air);
    const double gap = s.star_velocity(); // the middle of the vacuum
    report("  a vacuum forms at p = 0 between shocked water and air at zero "
           "density",
           s.vacuum() && s.star_pressure() == 0. && s.left_wave_is_shock() &&
             s.star_density_left() > 1000. && s.star_density_right() == 0. &&
             s.sample(gap).density == 0. &&
             s.is_left_material(s.left_head_speed()));
  }

  {
    // Converged star pressures against roots of (4.5) computed with 40
    // digits (mpmath), to 1e-13 relative.
    const StiffenedGasParameters gas{5. / 3., 0.}, water{4.4, 6.e8};
    const double                 reference[6] = {0.30313017805064682386,
                                                 2.4660979192073567349,
                                                 0.0018938734200547629910,
                                                 460.89378749138354219,
                                                 0.0028952132326552291827,
                                                 14190477.213330200053};
    const ExactRiemannSolver     solvers[6]   = {
            {{1., 0., 1.}, {0.125, 0., 0.1}, air, air},
            {{0.445, 0.698, 3.528}, {0.5, 0., 0.571}, air, air},
            {{1., -2., 0.4}, {1., 2., 0.4}, air, air},
            {{1., 0., 1000.}, {1., 0., 0.01}, air, air},
            {{1., 0., 2. / 3. * 1.e-1}, {1.e-2, 0., 2. / 3. * 1.e-10}, gas, gas},
            {{1000., 0., 1.e9}, {50., 0., 1.e5}, water, air}};
    bool ok = true;
    for (unsigned int i = 0; i < 6; ++i)
      ok = ok && std::abs(solvers[i].star_pressure() - reference[i]) <=
                   1.e-13 * reference[i];
    report("Star pressures agree with 40-digit roots to 1e-13", ok);
  }

  std::cout << "Input checking" << std::endl;
  const auto rejected = [&](const PrimitiveState1D       &left,
                            const StiffenedGasParameters &eos_left) {
    try
      {
        ExactRiemannSolver(left, {1., 0., 1.}, eos_left, air);
      }
    catch (const regolith::InputError &)
      {
        return true;
      }
    return false;
  };
  report("  zero density rejected", rejected({0., 0., 1.}, air));
  report("  negative pressure rejected for an ideal gas",
         rejected({1., 0., -1.}, air));
  report("  p + pi <= 0 rejected for a stiffened gas",
         rejected({1., 0., -6.e8}, {4.4, 6.e8}));
  try
    {
      const StiffenedGasParameters water{4.4, 6.e8};
      ExactRiemannSolver({1000., 0., -1.e8}, {1000., 0., 1.e5}, water, water);
      report("  tension p + pi > 0 accepted for a stiffened gas", true);
    }
  catch (const regolith::InputError &)
    {
      report("  tension p + pi > 0 accepted for a stiffened gas", false);
    }

  return n_failures == 0 ? 0 : 1;
}
