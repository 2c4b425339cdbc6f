// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/fv/riemann_solver.h>
#include <regolith/physics/numerical_flux.h>
#include <regolith/problem/riemann_problem.h>

#include <cmath>

namespace regolith::fv
{
  std::string
  riemann_solver_names()
  {
    return "exact|HLLC|acoustic";
  }


  RiemannSolverType
  parse_riemann_solver(const std::string &name)
  {
    if (name == "exact")
      return RiemannSolverType::exact;
    if (name == "HLLC")
      return RiemannSolverType::hllc;
    if (name == "acoustic")
      return RiemannSolverType::acoustic;
    throw InputError("Parameter <Finite volume/Riemann solver>: expected one "
                     "of " +
                     riemann_solver_names() + ", got '" + name + "'");
  }


  State
  euler_flux(const double                 rho,
             const std::array<double, 3> &u,
             const double                 p,
             const double                 e,
             const unsigned int           d)
  {
    State        f;
    const double kinetic = 0.5 * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    f[0]                 = rho * u[d];
    for (unsigned int k = 0; k < 3; ++k)
      f[1 + k] = rho * u[d] * u[k];
    f[1 + d] += p;
    // A vacuum (rho = 0) carries no energy; e may be undefined there.
    f[4] = rho > 0. ? u[d] * (rho * (e + kinetic) + p) : u[d] * p;
    return f;
  }


  RiemannSolver::RiemannSolver(const RiemannSolverType                     type,
                               std::shared_ptr<const eos::EquationOfState> eos)
    : type(type)
    , eos(eos)
  {
    if (type == RiemannSolverType::exact)
      check_input(problem::stiffened_gas_parameters(*eos, gas),
                  "Finite volume/Riemann solver",
                  "'exact' needs Material/Equation of state/Model = ideal "
                  "gas or stiffened gas (the model is '" +
                    eos->name() + "'); use HLLC or acoustic");
  }


  State
  RiemannSolver::flux(const FaceState   &left,
                      const FaceState   &right,
                      const unsigned int direction) const
  {
    switch (type)
      {
        case RiemannSolverType::exact:
          return exact_flux(left, right, direction);
        case RiemannSolverType::acoustic:
          return acoustic_flux(left, right, direction);
        default:
          return hllc_flux(left, right, direction);
      }
  }


  State
  RiemannSolver::exact_flux(const FaceState   &left,
                            const FaceState   &right,
                            const unsigned int d) const
  {
    // Toro 2009 §4.5: sample the exact solution on the face, x/t = 0.
    physics::PrimitiveState1D state;
    bool                      from_left = true;
    try
      {
        const physics::ExactRiemannSolver solver({left.rho, left.u[d], left.p},
                                                 {right.rho,
                                                  right.u[d],
                                                  right.p},
                                                 gas,
                                                 gas);
        state     = solver.sample(0.);
        from_left = solver.is_left_material(0.);
      }
    catch (const InputError &error)
      {
        throw UnphysicalStateError(
          std::string("finite volume: no exact Riemann solution on a face: ") +
          error.what());
      }
    std::array<double, 3> u = from_left ? left.u : right.u;
    u[d]                    = state.velocity;
    const double e          = state.density > 0. ?
                                eos->internal_energy(state.density, state.pressure) :
                                0.;
    return euler_flux(state.density, u, state.pressure, e, d);
  }


  State
  RiemannSolver::hllc_flux(const FaceState   &left,
                           const FaceState   &right,
                           const unsigned int d) const
  {
    using Tensor   = dealii::Tensor<1, 5, double>;
    auto conserved = [](const FaceState &s) {
      Tensor w;
      w[0] = s.rho;
      for (unsigned int k = 0; k < 3; ++k)
        w[1 + k] = s.rho * s.u[k];
      w[4] =
        s.rho *
        (s.e + 0.5 * (s.u[0] * s.u[0] + s.u[1] * s.u[1] + s.u[2] * s.u[2]));
      return w;
    };
    dealii::Tensor<1, 3, double> normal;
    normal[d]      = 1.;
    const Tensor f = physics::hllc_flux<3>(conserved(left),
                                           conserved(right),
                                           left.p,
                                           right.p,
                                           left.c,
                                           right.c,
                                           normal);
    return {{f[0], f[1], f[2], f[3], f[4]}};
  }


  State
  RiemannSolver::acoustic_flux(const FaceState   &left,
                               const FaceState   &right,
                               const unsigned int d) const
  {
    const double u_l = left.u[d], u_r = right.u[d];
    // Waves do not reach the face: upwind state.
    if (u_l - left.c >= 0.)
      return euler_flux(left.rho, left.u, left.p, left.e, d);
    if (u_r + right.c <= 0.)
      return euler_flux(right.rho, right.u, right.p, right.e, d);

    // Acoustic star state (Toro 2009 §9.3 with one-sided impedances).
    const double z_l = left.rho * left.c, z_r = right.rho * right.c;
    const double p_star =
      (z_r * left.p + z_l * right.p - z_l * z_r * (u_r - u_l)) / (z_l + z_r);
    const double u_star =
      (z_l * u_l + z_r * u_r - (right.p - left.p)) / (z_l + z_r);
    const FaceState &side = u_star >= 0. ? left : right;
    const double rho_star = side.rho + (p_star - side.p) / (side.c * side.c);
    double       e_star   = 0.;
    if (rho_star > 0.)
      e_star = eos->internal_energy(rho_star, p_star);
    if (!eos->is_admissible(rho_star, e_star))
      {
        ++n_fallbacks;
        return hllc_flux(left, right, d);
      }
    std::array<double, 3> u = side.u;
    u[d]                    = u_star;
    return euler_flux(rho_star, u, p_star, e_star, d);
  }
} // namespace regolith::fv
