// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/aligned_vector.h>
#include <deal.II/base/tensor.h>

#include <regolith/base/number_types.h>
#include <regolith/eos/equation_of_state.h>
#include <regolith/physics/conserved_state.h>

#include <memory>
#include <string>
#include <vector>

namespace regolith::physics
{
  /**
   * Density and specific internal energy at the points of a batch: what the
   * closure of a system leaves for later calls on the same points (the
   * wave-speed bound, ghost states).
   */
  struct PointThermodynamics
  {
    dealii::AlignedVector<VectorizedNumber> rho, e;

    void
    resize(const unsigned int n)
    {
      rho.resize(n);
      e.resize(n);
    }
  };


  /**
   * The compressible Euler equations of one material as a system description
   * for dg::DGOperator: w = (rho, rho u, rho E), one equation of state.
   *
   * A system gives the operator everything that depends on the physics: the
   * number and names of the components, the closure (pressure, sound speed
   * and a wave-speed bound, one EOS call per batch), the ghost energy of
   * characteristic boundaries, admissibility, and the quantities the
   * limiter works on. The operator keeps the loops. Fluxes are those of
   * physics/numerical_flux.h, shared by all systems whose leading
   * components are (rho, rho u, rho E); components past the energy are
   * transported with u.
   */
  template <int dim>
  class EulerSystem
  {
  public:
    using State                                = ConservedState<dim>;
    static constexpr unsigned int n_components = dim + 2;
    static constexpr bool         has_nonconservative_terms = false;
    static constexpr bool         has_relaxation            = false;
    static constexpr bool         has_interface_sharpening  = false;
    static constexpr bool         has_strength              = false;
    static constexpr bool         has_trace_materials       = false;
    using Thermodynamics = PointThermodynamics;
    using Number         = VectorizedNumber;
    using StateTensor    = dealii::Tensor<1, n_components, Number>;
    using Velocity       = dealii::Tensor<1, dim, Number>;

    explicit EulerSystem(std::shared_ptr<const eos::EquationOfState> eos)
      : eos(std::move(eos))
    {}

    std::vector<std::string>
    component_names() const
    {
      std::vector<std::string> names(n_components, "momentum");
      names.front() = "density";
      names.back()  = "energy";
      return names;
    }

    /// Pointwise update of the irreversible processes: none here.
    static void
    relax(const unsigned int, StateTensor *)
    {}

    /// Scratch for @p n points per batch (called once per reinit()).
    void
    reserve(const unsigned int n) const
    {
      e_ghost.resize(n);
      e_roundtrip.resize(n);
    }

    /**
     * Velocity and pressure at the @p n points of @p w (a callable q ->
     * state) for the volume flux: one division per point.
     */
    template <typename Values>
    void
    volume_closure(const unsigned int   n,
                   const Values        &w,
                   PointThermodynamics &thermo,
                   Velocity            *u,
                   Number              *p) const
    {
      for (unsigned int q = 0; q < n; ++q)
        {
          const StateTensor w_q             = w(q);
          const Number      inverse_density = Number(1.) / w_q[State::density];
          Number            u2              = Number();
          for (unsigned int d = 0; d < dim; ++d)
            {
              u[q][d] = w_q[State::first_momentum + d] * inverse_density;
              u2 += u[q][d] * u[q][d];
            }
          thermo.rho[q] = w_q[State::density];
          thermo.e[q] = w_q[State::energy] * inverse_density - Number(0.5) * u2;
        }
      eos->pressure(n, thermo.rho.data(), thermo.e.data(), p);
    }

    /// Pressure and sound speed at the @p n points of @p w; density and
    /// internal energy stay in @p thermo.
    template <typename Values>
    void
    closure(const unsigned int   n,
            const Values        &w,
            PointThermodynamics &thermo,
            Number              *p,
            Number              *c) const
    {
      for (unsigned int q = 0; q < n; ++q)
        {
          const StateTensor w_q = w(q);
          thermo.rho[q]         = w_q[State::density];
          thermo.e[q]           = specific_internal_energy<dim>(w_q);
        }
      eos->pressure_and_sound_speed(n,
                                    thermo.rho.data(),
                                    thermo.e.data(),
                                    p,
                                    c);
    }

    /// Raises the sound speeds @p c of the last closure() on these points
    /// to the wave-speed bound of EquationOfState::positivity_wave_speed().
    void
    raise_to_wave_speed_bound(const unsigned int         n,
                              const PointThermodynamics &thermo,
                              const Number              *p,
                              Number                    *c) const
    {
      eos->positivity_wave_speed(n, thermo.rho.data(), thermo.e.data(), p, c);
    }

    /**
     * Completes ghost states of a characteristic boundary: @p rho_g, @p u_g
     * and @p p_g per point from the waves, @p thermo and @p p_m of the
     * interior (closure()). The ghost energy is e + (e(rho_g, p_g) -
     * e(rho, p)), so a uniform state equal to the far field is its own
     * ghost; lanes where the ghost would be inadmissible keep the interior
     * state.
     */
    template <typename Values>
    void
    ghost_states(const unsigned int         n,
                 const Values              &w_m,
                 const PointThermodynamics &thermo,
                 const Number              *p_m,
                 Number                    *rho_g,
                 const Velocity            *u_g,
                 Number                    *p_g,
                 StateTensor               *w_g) const
    {
      eos->internal_energy(n, rho_g, p_g, e_ghost.data());
      eos->internal_energy(n, thermo.rho.data(), p_m, e_roundtrip.data());
      for (unsigned int q = 0; q < n; ++q)
        {
          const StateTensor w_q = w_m(q);
          const Number      e_g = thermo.e[q] + (e_ghost[q] - e_roundtrip[q]);
          StateTensor       w;
          w[State::density] = rho_g[q];
          Number kinetic    = Number();
          for (unsigned int d = 0; d < dim; ++d)
            {
              w[State::first_momentum + d] = rho_g[q] * u_g[q][d];
              kinetic += u_g[q][d] * u_g[q][d];
            }
          w[State::energy] = rho_g[q] * (e_g + Number(0.5) * kinetic);
          for (unsigned int v = 0; v < Number::size(); ++v)
            if (!(eos->is_admissible(rho_g[q][v], e_g[v])))
              for (unsigned int c = 0; c < n_components; ++c)
                w[c][v] = w_q[c][v];
          w_g[q] = w;
        }
    }

    // Pointwise functions of one state (double[n_components]), for the
    // limiter, the guard and set-up: not in the flux loops.

    /// Specific internal energy (E - |m|^2/(2 rho))/rho.
    static double
    internal_energy(const double *w)
    {
      return specific_internal_energy<dim>(w);
    }

    double
    pressure(const double *w) const
    {
      return eos->pressure(w[0], internal_energy(w));
    }

    /// 1 in the lanes of each of the @p n points of the last closure()
    /// that are admissible, else 0: is_admissible() for all lanes at once
    /// (one EOS call per batch; the guard's test at every step).
    template <typename Values>
    void
    admissible_points(const unsigned int n,
                      const Values &,
                      const PointThermodynamics &thermo,
                      Number                    *mask) const
    {
      eos->minimum_internal_energy(n, thermo.rho.data(), mask);
      for (unsigned int q = 0; q < n; ++q)
        for (unsigned int v = 0; v < Number::size(); ++v)
          {
            const double rho = thermo.rho[q][v], e = thermo.e[q][v];
            mask[q][v] =
              rho > 0. && std::isfinite(e) && e > mask[q][v] ? 1. : 0.;
          }
    }

    bool
    is_admissible(const double *w) const
    {
      return eos->is_admissible(w[0], internal_energy(w));
    }

    /// Distance kept from the admissible set's boundary by the limiter,
    /// relative to the cell mean @p w_mean.
    double
    admissibility_margin(const double *w_mean) const
    {
      return 1e-10 * std::abs(internal_energy(w_mean) -
                              eos->minimum_internal_energy(w_mean[0]));
    }

    /// Admissible with the margin of admissibility_margin().
    bool
    is_inside(const double *w, const double margin) const
    {
      return internal_energy(w) > eos->minimum_internal_energy(w[0]) + margin;
    }

    /// Largest t in [0, 1] with w_mean + t (w - w_mean) within the bounds
    /// that are linear in the state (none for one material).
    static double
    linear_bounds_factor(const double *, const double *)
    {
      return 1.;
    }

    /// Quantities whose modal energy the shock indicator takes.
    static constexpr unsigned int n_indicator_quantities = 1;

    /**
     * The quantity of the shock indicator, rho p, at @p n points of one
     * cell: @p states holds the points' states one after the other.
     */
    void
    indicator_quantity(const unsigned int n,
                       const double      *states,
                       double            *rho,
                       double            *e,
                       double            *p,
                       double            *c) const
    {
      for (unsigned int i = 0; i < n; ++i)
        {
          rho[i] = states[i * n_components];
          e[i]   = internal_energy(states + i * n_components);
        }
      eos->pressure_and_sound_speed(n, rho, e, p, c);
      for (unsigned int i = 0; i < n; ++i)
        p[i] *= rho[i];
    }

    const eos::EquationOfState &
    equation_of_state() const
    {
      return *eos;
    }

  private:
    std::shared_ptr<const eos::EquationOfState> eos;
    mutable dealii::AlignedVector<Number>       e_ghost, e_roundtrip;
  };
} // namespace regolith::physics
