// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/eos/equation_of_state.h>
#include <regolith/physics/exact_riemann_solver.h>

#include <array>
#include <memory>
#include <string>

namespace regolith::fv
{
  /**
   * The conserved state of the finite-volume solver, in every dimension
   * (rho, rho u_x, rho u_y, rho u_z, rho E): the layout of
   * physics::ConservedState<3>; unused momentum components stay zero.
   */
  using State = std::array<double, 5>;

  /**
   * A reconstructed state at a cell face: density (kg/m^3), velocity (m/s),
   * pressure (Pa), and the specific internal energy (J/kg) and sound speed
   * (m/s) the EOS gives for them.
   */
  struct FaceState
  {
    double                rho;
    std::array<double, 3> u;
    double                p, e, c;
  };

  /// The Riemann solvers a user can choose in subsection Finite volume.
  enum class RiemannSolverType
  {
    exact,
    hllc,
    acoustic
  };

  /// "exact|HLLC|acoustic", for Patterns::Selection.
  std::string
  riemann_solver_names();

  RiemannSolverType
  parse_riemann_solver(const std::string &name);


  /**
   * The Godunov flux through a face normal to axis @p direction between the
   * states left (lower side) and right (upper side):
   * - exact: physics::ExactRiemannSolver (Toro 2009 ch. 4) sampled at
   *   x/t = 0; ideal and stiffened gas only;
   * - HLLC: physics::hllc_flux (Toro 2009 §10.4), any EOS;
   * - acoustic: the linearized (acoustic) Riemann solver, any EOS: the
   *   star state of the acoustic waves with impedances
   *   \f$Z_K = \rho_K c_K\f$ (Toro 2009 §9.3, the primitive-variable
   *   solver with one-sided impedances),
   *   \f$p^* = \frac{Z_R p_L + Z_L p_R - Z_L Z_R (u_R - u_L)}{Z_L + Z_R}\f$,
   *   \f$u^* = \frac{Z_L u_L + Z_R u_R - (p_R - p_L)}{Z_L + Z_R}\f$,
   *   \f$\rho^*_K = \rho_K + (p^* - p_K)/c_K^2\f$, sampled with the wave
   *   speeds \f$u_L - c_L\f$, \f$u^*\f$, \f$u_R + c_R\f$. Where the
   *   linearization gives an inadmissible star state (strong
   *   rarefactions), that face falls back to HLLC.
   * Transverse velocities are upwinded with the contact.
   */
  class RiemannSolver
  {
  public:
    /// Throws InputError if @p type is exact and the EOS is neither an
    /// ideal nor a stiffened gas.
    RiemannSolver(RiemannSolverType                           type,
                  std::shared_ptr<const eos::EquationOfState> eos);

    State
    flux(const FaceState   &left,
         const FaceState   &right,
         const unsigned int direction) const;

    /// How many faces fell back from the acoustic solver to HLLC.
    mutable unsigned long long n_fallbacks = 0;

  private:
    State
    exact_flux(const FaceState &left,
               const FaceState &right,
               unsigned int     direction) const;
    State
    hllc_flux(const FaceState &left,
              const FaceState &right,
              unsigned int     direction) const;
    State
    acoustic_flux(const FaceState &left,
                  const FaceState &right,
                  unsigned int     direction) const;

    RiemannSolverType                           type;
    std::shared_ptr<const eos::EquationOfState> eos;
    physics::StiffenedGasParameters             gas;
  };

  /// The physical flux F_d(W) of the Euler equations in direction d.
  State
  euler_flux(double                       rho,
             const std::array<double, 3> &u,
             double                       p,
             double                       e,
             unsigned int                 direction);
} // namespace regolith::fv
