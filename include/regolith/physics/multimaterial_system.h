// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/aligned_vector.h>
#include <deal.II/base/tensor.h>

#include <regolith/base/number_types.h>
#include <regolith/eos/equation_of_state.h>
#include <regolith/physics/conserved_state.h>
#include <regolith/physics/multimaterial_layout.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace regolith::physics
{
  /**
   * Non-equilibrium-pressure diffuse-interface model of N materials with
   * one velocity (the six-equation model of Saurel, Petitpas & Berry 2009,
   * JCP 228:1678, with per-material internal energies and the mixture total
   * energy), as a system description for dg::DGOperator. Components:
   *
   *   w = (rho, rho u, rho E, a_k rho_k, a_k rho_k e_k, a_k),  k = 1..N,
   *
   * with rho = sum a_k rho_k, rho E the mixture total energy (conservative),
   * and per material k the volume fraction a_k, partial density a_k rho_k
   * and partial internal energy a_k rho_k e_k. Without relaxation,
   *
   *   d(a_k)/dt            + div(a_k u)            =  a_k div u,
   *   d(a_k rho_k)/dt      + div(a_k rho_k u)      =  0,
   *   d(a_k rho_k e_k)/dt  + div(a_k rho_k e_k u)  = -a_k p_k div u,
   *
   * and the mixture Euler equations with p = sum a_k p_k(rho_k, e_k). The
   * non-conservative products are S(w) div u with S = (a_k, -a_k p_k) on
   * their components: in the volume with div u from the gradients of the
   * state, on faces as the jump of u.n with the mean of S of both sides,
   * half to each side. A uniform u and p across an interface is then
   * advected by a linear operator: it stays uniform to round-off (Abgrall
   * 1996). relax() drives the pressures to equilibrium (the seed paper's
   * A7) and resets the material energies to the mixture energy.
   *
   * With @p strength_ (doc/solids.md), every material also carries its
   * elastic distortion B'e (paper eq. 7) and plastic strain, mass-weighted
   * (a_k rho_k B'e, a_k rho_k eps_p: advected with the material's mass),
   *
   *   d(a_k rho_k B'e)/dt + div(a_k rho_k B'e u)
   *     = a_k rho_k (L B'e + B'e L^T - 2/3 (I:L) B'e),   L = grad u,
   *
   * a non-conservative product linear in L (volume: L from the gradients
   * of the state; faces: (u* - u) (x) n with u* the mean velocity). The
   * stress sigma = -p I + sum_k a_k G_k dev(B'e_k) (paper A6) enters the
   * momentum and energy fluxes, the wave speeds are the longitudinal ones
   * c_L^2 = c^2 + 4 G/(3 rho), and relax() returns B'e to the yield surface
   * through the material's constitutive model (material::ConstitutiveModel,
   * the code of the material-point driver), the stored energy it releases
   * going into the material's energy.
   */
  template <int dim, int n_materials_, bool strength_ = false>
  class MultiMaterialSystem
  {
  public:
    static constexpr unsigned int n_materials  = n_materials_;
    static constexpr bool         has_strength = strength_;
    static constexpr unsigned int n_distortion =
      strength_ ? n_distortion_components(dim) : 0;
    /// Components per material after the volume fractions: B'e, eps_p,
    /// phi, B, G, D (each times a_k rho_k; physics::MultiMaterialLayout).
    static constexpr unsigned int n_history =
      strength_ ? n_history_components(dim) : 0;
    using State                                         = ConservedState<dim>;
    static constexpr unsigned int first_partial_density = dim + 2;
    static constexpr unsigned int first_partial_energy =
      first_partial_density + n_materials;
    static constexpr unsigned int first_volume_fraction =
      first_partial_energy + n_materials;
    static constexpr unsigned int first_history =
      first_volume_fraction + n_materials;
    static constexpr unsigned int n_components =
      first_history + n_materials * n_history;
    static constexpr bool has_nonconservative_terms = true;
    static constexpr bool has_relaxation            = true;
    static constexpr bool has_interface_sharpening  = true;
    static constexpr bool has_trace_materials       = true;
    using Number                                    = VectorizedNumber;
    using StateTensor = dealii::Tensor<1, n_components, Number>;
    using Velocity    = dealii::Tensor<1, dim, Number>;
    using Gradient    = dealii::Tensor<2, dim, Number>;

    static constexpr MultiMaterialLayout
    layout()
    {
      return {dim, n_materials, strength_};
    }

    /// Per point of a batch: mixture density and internal energy, and each
    /// material's density, energy, pressure and sound speed.
    struct Thermodynamics
    {
      dealii::AlignedVector<Number> rho, e, p;
      /// Per material: density, energy, pressure, sound speed, mass
      /// fraction, and 1 where it is present (a_k >= present_fraction()).
      std::array<dealii::AlignedVector<Number>, n_materials> rho_k, e_k, p_k,
        c_k, y_k, present;
      /// With strength: the mixture's stress deviator G sum_k a_k dev(B'e_k)
      /// in the plane of the run, G the Reuss mean (paper A6b), and per
      /// material the share G/G_k of the velocity gradient that distorts it
      /// (stress_deviator()).
      dealii::AlignedVector<Gradient>                        deviator;
      std::array<dealii::AlignedVector<Number>, n_materials> distortion_rate;
      /// With strength: per material its distension alpha = 1/(1 - phi)
      /// (1 where it is not porous; MaterialList::pressure()) and its shear
      /// modulus (shear_modulus_at()).
      std::array<dealii::AlignedVector<Number>, n_materials> alpha_k, G_k;

      /// alpha_k of material m for the EOS calls of MaterialList, nullptr
      /// where m is not porous.
      const Number *
      distension(const MaterialList &materials, const unsigned int m) const
      {
        return strength_ && materials.is_porous(m) ? alpha_k[m].data() :
                                                     nullptr;
      }

      void
      resize(const unsigned int n)
      {
        rho.resize(n);
        e.resize(n);
        p.resize(n);
        if (strength_)
          {
            deviator.resize(n);
            for (auto &v : distortion_rate)
              v.resize(n);
            for (auto &v : alpha_k)
              v.resize(n);
            for (auto &v : G_k)
              v.resize(n);
          }
        for (unsigned int m = 0; m < n_materials; ++m)
          for (auto *v :
               {&rho_k[m], &e_k[m], &p_k[m], &c_k[m], &y_k[m], &present[m]})
            v->resize(n);
      }
    };

    explicit MultiMaterialSystem(const MaterialList &materials)
      : materials(materials)
    {
      AssertDimension(materials.eos.size(), n_materials);
    }

    std::vector<std::string>
    component_names() const
    {
      std::vector<std::string> names(dim + 2, "momentum");
      names.front()  = "density";
      names[dim + 1] = "energy";
      for (const std::string prefix :
           {"partial_density_", "partial_energy_", "volume_fraction_"})
        for (unsigned int m = 0; m < n_materials; ++m)
          names.push_back(prefix + materials.names[m]);
      static const char *const axes[6] = {"xx", "yy", "zz", "xy", "xz", "yz"};
      static const char *const history_names[6] = {
        "partial_plastic_strain_",
        "partial_porosity_",
        "partial_breakage_",
        "partial_shear_modulus_",
        "partial_dissipation_",
        "partial_compaction_strain_"};
      for (unsigned int m = 0; m < n_materials; ++m)
        for (unsigned int j = 0; j < n_history; ++j)
          names.push_back(
            (j < n_distortion ?
               std::string("partial_distortion_") + axes[j] + "_" :
               std::string(history_names[j - n_distortion])) +
            materials.names[m]);
      return names;
    }

    const MaterialList &
    material_list() const
    {
      return materials;
    }

    /// See MaterialList::present_fraction().
    double
    present_fraction() const
    {
      return materials.present_fraction();
    }

    void
    reserve(const unsigned int n) const
    {
      e_ghost.resize(n);
      e_roundtrip.resize(n);
      rho_ghost.resize(n);
      p_ghost.resize(n);
    }

    /// Velocity and mixture pressure for the volume flux.
    template <typename Values>
    void
    volume_closure(const unsigned int n,
                   const Values      &w,
                   Thermodynamics    &thermo,
                   Velocity          *u,
                   Number            *p) const
    {
      for (unsigned int q = 0; q < n; ++q)
        u[q] = velocity<dim>(w(q));
      material_states(n, w, thermo);
      for (unsigned int m = 0; m < n_materials; ++m)
        materials.pressure(m,
                           n,
                           thermo.rho_k[m].data(),
                           thermo.e_k[m].data(),
                           thermo.p_k[m].data(),
                           thermo.distension(materials, m));
      mixture_pressure(n, w, thermo, p);
      if constexpr (strength_)
        stress_deviator(n, w, thermo);
    }

    /// Mixture pressure and frozen sound speed sqrt(sum Y_k c_k^2).
    template <typename Values>
    void
    closure(const unsigned int n,
            const Values      &w,
            Thermodynamics    &thermo,
            Number            *p,
            Number            *c) const
    {
      material_states(n, w, thermo);
      for (unsigned int m = 0; m < n_materials; ++m)
        materials.pressure_and_sound_speed(m,
                                           n,
                                           thermo.rho_k[m].data(),
                                           thermo.e_k[m].data(),
                                           thermo.p_k[m].data(),
                                           thermo.c_k[m].data(),
                                           thermo.distension(materials, m));
      mixture_pressure(n, w, thermo, p);
      if constexpr (strength_)
        stress_deviator(n, w, thermo);
      frozen_sound_speed(n, thermo, c);
      for (unsigned int q = 0; q < n; ++q)
        {
          thermo.rho[q] = w(q)[State::density];
          thermo.e[q]   = specific_internal_energy<dim>(w(q));
        }
    }

    /**
     * With strength: the non-conservative products for a velocity gradient
     * @p L at point @p q (volume: grad u; face: (u* - u) (x) n): S(w) I:L on
     * the volume fractions and energies as nonconservative_coefficients(),
     * and the stretching of paper eq. (7), L H + H L^T - 2/3 (I:L) H, on
     * each H = a_k rho_k B'e (in-plane L; zz, xz, yz stretched by the
     * in-plane parts only), with material k's share of L (G/G_k of paper
     * A6b, thermo.distortion_rate).
     */
    StateTensor
    nonconservative_product(const StateTensor    &w,
                            const Thermodynamics &thermo,
                            const unsigned int    q,
                            const Gradient       &L) const
    {
      return nonconservative_product(w, thermo, q, L, dealii::trace(L));
    }

    /// As above, with the volume fractions and energies driven by the
    /// divergence @p fraction_divergence instead of I:L (faces: the mean
    /// velocity's, while L comes from the contact velocity). In 2D r-z,
    /// @p hoop_rate is L_thetatheta = u_r/r, the out-of-plane (third)
    /// diagonal entry of L (0 in plane strain and 3D).
    StateTensor
    nonconservative_product(const StateTensor    &w,
                            const Thermodynamics &thermo,
                            const unsigned int    q,
                            const Gradient       &L,
                            const Number          fraction_divergence,
                            const Number          hoop_rate = Number()) const
    {
      const Number div = dealii::trace(L) + hoop_rate;
      StateTensor  s =
        nonconservative_coefficients(w, thermo, q) * fraction_divergence;
      for (unsigned int m = 0; m < n_materials; ++m)
        {
          Number H[3][3] = {};
          for (unsigned int j = 0; j < n_distortion; ++j)
            H[distortion_row(j)][distortion_column(j)] =
              H[distortion_column(j)][distortion_row(j)] =
                w[first_history + m * n_history + j];
          for (unsigned int j = 0; j < n_distortion; ++j)
            {
              const unsigned int a = distortion_row(j),
                                 b = distortion_column(j);
              Number r             = Number(-2. / 3.) * div * H[a][b];
              for (unsigned int c = 0; c < dim; ++c)
                {
                  if (a < dim)
                    r += L[a][c] * H[c][b];
                  if (b < dim)
                    r += H[a][c] * L[b][c];
                }
              if constexpr (dim == 2)
                {
                  if (a == 2)
                    r += hoop_rate * H[2][b];
                  if (b == 2)
                    r += H[a][2] * hoop_rate;
                }
              s[first_history + m * n_history + j] =
                thermo.distortion_rate[m][q] * r;
            }
        }
      return s;
    }

    /// grad u at a point from the state and its gradient: (grad m - u (x)
    /// grad rho) / rho.
    static Gradient
    velocity_gradient(
      const StateTensor &w,
      const dealii::Tensor<1, n_components, dealii::Tensor<1, dim, Number>>
        &grad_w)
    {
      const Number inverse_density = Number(1.) / w[State::density];
      Gradient     L;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          L[i][j] = (grad_w[State::first_momentum + i][j] -
                     w[State::first_momentum + i] * inverse_density *
                       grad_w[State::density][j]) *
                    inverse_density;
      return L;
    }

    /**
     * With strength: the reflecting-wall ghost of the distortions of @p w
     * (normal @p n): B'e mirrored, R B'e R with R = I - 2 n n in the plane,
     * so that the wall carries the normal traction and no shear.
     */
    void
    reflect_history(StateTensor &w, const Velocity &n) const
    {
      for (unsigned int m = 0; m < n_materials; ++m)
        {
          Number H[3][3] = {}, R[3][3] = {};
          for (unsigned int j = 0; j < n_distortion; ++j)
            H[distortion_row(j)][distortion_column(j)] =
              H[distortion_column(j)][distortion_row(j)] =
                w[first_history + m * n_history + j];
          for (unsigned int a = 0; a < 3; ++a)
            for (unsigned int b = 0; b < 3; ++b)
              R[a][b] =
                Number(a == b ? 1. : 0.) -
                (a < dim && b < dim ? Number(2.) * n[a] * n[b] : Number());
          for (unsigned int j = 0; j < n_distortion; ++j)
            {
              const unsigned int a = distortion_row(j),
                                 b = distortion_column(j);
              Number r             = Number();
              for (unsigned int c = 0; c < 3; ++c)
                for (unsigned int d = 0; d < 3; ++d)
                  r += R[a][c] * H[c][d] * R[d][b];
              w[first_history + m * n_history + j] = r;
            }
        }
    }

    /// >= 0 where solid m carries stress at @p w
    /// (MaterialList::carries_stress(), for all lanes): the smaller of
    /// a_k - a_resolved and m_k - a_k rho_fragment.
    Number
    stress_margin(const unsigned int m, const StateTensor &w) const
    {
      const Number a = w[first_volume_fraction + m];
      return std::min(a - Number(materials.resolved_fraction(m)),
                      w[first_partial_density + m] -
                        a * Number(materials.fragment_densities[m]));
    }

    /// Porosity phi of material m at @p w (physics::porosity(): within [0,
    /// phi0]); 0 where m is not porous.
    Number
    porosity_at(const StateTensor &w, const unsigned int m) const
    {
      if (!strength_ || !materials.is_porous(m))
        return Number();
      return std::min(
        std::max(w[first_history + m * n_history + n_distortion + 1] /
                   std::max(w[first_partial_density + m], Number(1e-300)),
                 Number()),
        Number(materials.initial_porosities[m]));
    }

    /// Shear modulus of material m at @p w: its history a_k rho_k G over
    /// a_k rho_k (physics::shear_modulus()).
    Number
    shear_modulus_at(const StateTensor &w, const unsigned int m) const
    {
      return std::max(w[first_history + m * n_history + n_distortion + 3] /
                        std::max(w[first_partial_density + m], Number(1e-300)),
                      Number());
    }

    /// Whether material m has strength, i.e. a distortion B'e that the
    /// stress reads (the distortion limiter bounds it).
    bool
    has_distortion(const unsigned int m) const
    {
      return strength_ && materials.shear_modulus(m) > 0.;
    }

    /// (det H)^(-1/3) of material m's H = a_k rho_k B'e at @p w: H times it
    /// is the isochoric B'e (physics::distortion_determinant()); 0 where H
    /// is not positive definite (no stress, no stored energy there).
    Number
    isochoric_scale(const StateTensor &w, const unsigned int m) const
    {
      Number H[n_distortion];
      for (unsigned int j = 0; j < n_distortion; ++j)
        H[j] = w[first_history + m * n_history + j];
      const Number det =
        std::max(distortion_determinant(H, n_distortion), Number(1e-300));
      // det H = m^3 det B'e with det B'e near 1: Newton for y = x^(-1/3) on
      // x = det H / m^3 from y = 1 (y <- y (4 - x y^3)/3, quadratic), then
      // y / m; std::pow in the lanes it has not reached to 1e-14 (a point
      // far from det B'e = 1, or without mass).
      const Number mass =
        std::max(w[first_partial_density + m], Number(1e-300));
      const Number x = det / (mass * mass * mass);
      Number       y(1.);
      for (unsigned int it = 0; it < 4; ++it)
        y = y * (Number(4.) - x * y * y * y) * Number(1. / 3.);
      y /= mass;
      const Number residual = std::abs(det * y * y * y - Number(1.));
      for (unsigned int v = 0; v < n_simd_lanes; ++v)
        {
          double H_v[n_distortion];
          for (unsigned int j = 0; j < n_distortion; ++j)
            H_v[j] = H[j][v];
          // No stress where H is not positive definite (between the points
          // the relaxation and the distortion limiter keep it so).
          if (!distortion_is_positive_definite(H_v, n_distortion))
            y[v] = 0.;
          else if (!(residual[v] < 1e-14))
            y[v] = std::pow(det[v], -1. / 3.);
        }
      return y;
    }

    /// Stored elastic energy per unit volume (physics::stored_elastic_energy())
    /// at a point, 0 without strength.
    Number
    stored_energy(const StateTensor &w) const
    {
      Number W = Number();
      if constexpr (strength_)
        for (unsigned int m = 0; m < n_materials; ++m)
          if (materials.shear_modulus(m) > 0.)
            {
              // Where m carries stress (physics::stored_elastic_energy()).
              const unsigned int h     = first_history + m * n_history;
              const Number       scale = isochoric_scale(w, m);
              W += dealii::compare_and_apply_mask<
                dealii::SIMDComparison::greater_than>(
                dealii::compare_and_apply_mask<
                  dealii::SIMDComparison::greater_than_or_equal>(
                  stress_margin(m, w),
                  Number(),
                  scale,
                  Number()),
                Number(),
                w[first_volume_fraction + m] * Number(0.5) *
                  shear_modulus_at(w, m) *
                  ((w[h] + w[h + 1] + w[h + 2]) * scale - Number(3.)),
                Number());
            }
      return W;
    }

    /// Per material m at @p w, into fractions[m] and fractions[n_materials
    /// + m]: its volume fraction where it is compacted (phi0 - phi > 0.01)
    /// and where it is damaged (B > 0.1), 0 elsewhere and where it is not
    /// porous (the integrands of dg::SolutionIntegrals::compacted_volume and
    /// damaged_volume).
    void
    damage_fractions(const StateTensor &w, Number *fractions) const
    {
      for (unsigned int m = 0; m < n_materials; ++m)
        {
          fractions[m] = fractions[n_materials + m] = Number();
          if (!strength_ || !materials.is_porous(m))
            continue;
          const Number a = w[first_volume_fraction + m];
          const Number B =
            w[first_history + m * n_history + n_distortion + 2] /
            std::max(w[first_partial_density + m], Number(1e-300));
          fractions[m] = dealii::compare_and_apply_mask<
            dealii::SIMDComparison::greater_than>(
            Number(materials.initial_porosities[m]) - porosity_at(w, m),
            Number(0.01),
            a,
            Number());
          fractions[n_materials + m] = dealii::compare_and_apply_mask<
            dealii::SIMDComparison::greater_than>(B, Number(0.1), a, Number());
        }
    }

    /// Each material's sound speed raised to its EOS's wave-speed bound,
    /// then the frozen mixture speed of those (frozen_sound_speed()).
    void
    raise_to_wave_speed_bound(unsigned int    n,
                              Thermodynamics &thermo,
                              const Number *,
                              Number *c) const;

    /// S(w) of the non-conservative products S div u.
    StateTensor
    nonconservative_coefficients(const StateTensor    &w,
                                 const Thermodynamics &thermo,
                                 const unsigned int    q) const
    {
      StateTensor s;
      for (unsigned int m = 0; m < n_materials; ++m)
        {
          s[first_volume_fraction + m] = w[first_volume_fraction + m];
          // A trace (absent) material does its volume work at the mixture
          // pressure: its own state is not resolved.
          const Number p =
            dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
              thermo.present[m][q],
              Number(1.),
              thermo.p_k[m][q],
              thermo.p[q]);
          s[first_partial_energy + m] = -w[first_volume_fraction + m] * p;
        }
      return s;
    }

    /// div u at a point from the state and its gradient:
    /// sum_d (d_d m_d - u_d d_d rho) / rho.
    static Number
    velocity_divergence(
      const StateTensor &w,
      const dealii::Tensor<1, n_components, dealii::Tensor<1, dim, Number>>
        &grad_w)
    {
      const Number inverse_density = Number(1.) / w[State::density];
      Number       div             = Number();
      for (unsigned int d = 0; d < dim; ++d)
        div += grad_w[State::first_momentum + d][d] -
               w[State::first_momentum + d] * inverse_density *
                 grad_w[State::density][d];
      return div * inverse_density;
    }

    /**
     * Ghost states of a characteristic boundary from the ghost density,
     * velocity and pressure: volume and mass fractions of the interior,
     * each material's energy e_k + (e_k(rho_k g, p_k + p_g - p) -
     * e_k(rho_k, p_k)), so that a uniform state equal to the far field is
     * its own ghost; the interior state in lanes where a material's ghost
     * would be inadmissible.
     */
    template <typename Values>
    void
    ghost_states(const unsigned int    n,
                 const Values         &w_m,
                 const Thermodynamics &thermo,
                 const Number         *p_m,
                 Number               *rho_g,
                 const Velocity       *u_g,
                 Number               *p_g,
                 StateTensor          *w_g) const
    {
      for (unsigned int q = 0; q < n; ++q)
        {
          const StateTensor w_q = w_m(q);
          StateTensor       w;
          w[State::density] = rho_g[q];
          Number kinetic    = Number();
          for (unsigned int d = 0; d < dim; ++d)
            {
              w[State::first_momentum + d] = rho_g[q] * u_g[q][d];
              kinetic += u_g[q][d] * u_g[q][d];
            }
          w[State::energy] = Number(0.5) * rho_g[q] * kinetic;
          w_g[q]           = w;
        }
      std::array<bool, n_simd_lanes> bad{};
      for (unsigned int m = 0; m < n_materials; ++m)
        {
          for (unsigned int q = 0; q < n; ++q)
            {
              rho_ghost[q] = thermo.rho_k[m][q] * rho_g[q] / thermo.rho[q];
              p_ghost[q]   = thermo.p_k[m][q] + (p_g[q] - p_m[q]);
            }
          const Number *alpha = thermo.distension(materials, m);
          materials.internal_energy(m,
                                    n,
                                    rho_ghost.data(),
                                    p_ghost.data(),
                                    e_ghost.data(),
                                    alpha);
          materials.internal_energy(m,
                                    n,
                                    thermo.rho_k[m].data(),
                                    thermo.p_k[m].data(),
                                    e_roundtrip.data(),
                                    alpha);
          for (unsigned int q = 0; q < n; ++q)
            {
              const StateTensor w_q = w_m(q);
              const Number      y =
                w_q[first_partial_density + m] / w_q[State::density];
              const Number e_k =
                thermo.e_k[m][q] + (e_ghost[q] - e_roundtrip[q]);
              StateTensor &w               = w_g[q];
              w[first_volume_fraction + m] = w_q[first_volume_fraction + m];
              w[first_partial_density + m] = y * rho_g[q];
              w[first_partial_energy + m]  = y * rho_g[q] * e_k;
              w[State::energy] += y * rho_g[q] * e_k;
              for (unsigned int v = 0; v < n_simd_lanes; ++v)
                if (!(e_k[v] >
                      materials.minimum_internal_energy(m,
                                                        rho_ghost[q][v],
                                                        alpha ? alpha[q][v] :
                                                                1.)))
                  bad[v] = true;
            }
        }
      // The distortions per mass of the interior, and their stored energy.
      if constexpr (strength_)
        for (unsigned int q = 0; q < n; ++q)
          {
            const StateTensor w_q   = w_m(q);
            const Number      ratio = rho_g[q] / w_q[State::density];
            for (unsigned int c = first_history; c < n_components; ++c)
              w_g[q][c] = w_q[c] * ratio;
            w_g[q][State::energy] += stored_energy(w_g[q]);
          }
      for (unsigned int q = 0; q < n; ++q)
        {
          const StateTensor w_q = w_m(q);
          for (unsigned int v = 0; v < n_simd_lanes; ++v)
            if (bad[v])
              for (unsigned int c = 0; c < n_components; ++c)
                w_g[q][c][v] = w_q[c][v];
        }
    }

    // Pointwise functions of one state (double[n_components]).

    static double
    internal_energy(const double *w)
    {
      return specific_internal_energy<dim>(w);
    }

    /// Mixture pressure sum a_k p_k / sum a_k.
    double
    pressure(const double *w) const
    {
      return physics::mixture_pressure(materials, layout(), w);
    }

    /**
     * Admissible: rho > 0, mixture internal energy finite, every volume
     * fraction >= 0 and partial density >= 0, and every material present
     * (a_k rho_k > 0) in its EOS's admissible set.
     */
    bool
    is_admissible(const double *w) const;

    /**
     * 1 in the lanes of each of the @p n points @p w of the last closure()
     * (@p thermo) that are admissible, else 0: is_admissible() for all
     * lanes at once, one EOS call per material and batch (the guard's test
     * at every step).
     */
    template <typename Values>
    void
    admissible_points(const unsigned int    n,
                      const Values         &w,
                      const Thermodynamics &thermo,
                      Number               *mask) const
    {
      for (unsigned int q = 0; q < n; ++q)
        {
          const StateTensor w_q = w(q);
          const Number      e   = specific_internal_energy<dim>(w_q);
          for (unsigned int v = 0; v < n_simd_lanes; ++v)
            {
              bool good = w_q[0][v] > 0. && std::isfinite(e[v]);
              for (unsigned int m = 0; m < n_materials; ++m)
                good = good &&
                       std::isfinite(w_q[first_volume_fraction + m][v]) &&
                       std::isfinite(w_q[first_partial_density + m][v]) &&
                       std::isfinite(w_q[first_partial_energy + m][v]);
              mask[q][v] = good ? 1. : 0.;
            }
        }
      for (unsigned int m = 0; m < n_materials; ++m)
        {
          materials.minimum_internal_energy(m,
                                            n,
                                            thermo.rho_k[m].data(),
                                            e_roundtrip.data(),
                                            thermo.distension(materials, m));
          for (unsigned int q = 0; q < n; ++q)
            {
              const StateTensor w_q = w(q);
              for (unsigned int v = 0; v < n_simd_lanes; ++v)
                if (thermo.present[m][q][v] == 1.)
                  {
                    const double e_k = thermo.e_k[m][q][v];
                    if (!(w_q[first_partial_density + m][v] > 0.) ||
                        !(thermo.rho_k[m][q][v] > 0.) || !std::isfinite(e_k) ||
                        !(e_k > e_roundtrip[q][v]))
                      mask[q][v] = 0.;
                  }
            }
        }
    }

    /**
     * Repairs a cell mean in which an unresolved material (from half the
     * presence fraction, since a point of the polynomial can hold it
     * present by round-off, to MaterialList::resolved_fraction()) is
     * outside its EOS's admissible set: the mean of admissible points need
     * not be admissible (a trace absent at every point can be present at
     * the mean, with a polynomial's round-off-sized energy). Such a
     * material is held within its trace density range (rho0 if it cannot
     * be at the pressure there) and takes the energy at the pressure of
     * the resolved materials; one without a positive mass gives its volume
     * to the largest material and becomes absent. The largest material
     * does the work p dV of the volume it gives or takes, and the resolved
     * materials pay the energy change by mass: rho, rho u, rho E, every
     * mass, sum a_k and sum a_k rho_k e_k are unchanged. Returns false
     * (@p w unchanged) if there is nothing to repair, a resolved material
     * is inadmissible, or the result would not be admissible.
     */
    bool
    repair_mean(double *w) const;

    /// What the limiter's energy condition compares with (from the mean).
    struct Margin
    {
      /// Per material: the distance kept from e_min.
      std::array<double, n_materials> energy{};
      /// The lowest pressure a present material may have at a point.
      double pressure_floor = 0.;
    };

    /**
     * The margins at the cell mean: per material 1e-10 of its distance
     * from e_min, and the pressure floor min(0, min_k p_k(mean)) over the
     * materials present at the mean.
     */
    Margin
    admissibility_margin(const double *w_mean) const;

    /**
     * Every material from half the presence fraction (a margin against
     * round-off for the guard, which checks from the presence fraction)
     * with a positive partial density, above e_min with the margin, and
     * at a pressure not below the floor: a polynomial
     * may not put a material under tension where the cell mean has none
     * (at a mixed point, the ratios a_k rho_k / a_k of two polynomials can
     * be far from both neighbours' densities; a stiffened gas then admits
     * large tensions that the mixture pressure would take over).
     */
    bool
    is_inside(const double *w, const Margin &margin) const;

    /**
     * Largest t in [0, 1] keeping a_k >= a_min and a_k rho_k >= a_min
     * times the mean's material density at the point w_mean + t (w -
     * w_mean) (bounds linear in the state; the mean satisfies them or
     * nothing is done).
     */
    double
    linear_bounds_factor(const double *w_mean, const double *w) const;

    /// THINC steepness beta (Multi-material/THINC steepness), 0 without
    /// sharpening.
    double
    interface_steepness() const
    {
      return materials.interface_steepness;
    }

    /**
     * Interface sharpening (Multi-material/Interface sharpening = THINC):
     * the two materials of a cell's interface, if exactly two have a mean
     * volume fraction above 1e-3 (the others are traces or nearly so) and
     * both a positive mean partial density.
     */
    bool
    interface_pair(const double *w_mean,
                   unsigned int &a,
                   unsigned int &b) const;

    /// The mean of the profile phi that sharpened_states() turns into
    /// material a's mean volume fraction.
    double
    sharpened_profile_mean(const double      *w_mean,
                           const unsigned int a,
                           const unsigned int b) const;

    /**
     * The states at @p n points of a cell whose interface between materials
     * a and b is sharpened, from the cell mean and the profile @p phi
     * (ThincProfile, with the mean sharpened_profile_mean()): a_a = f +
     * (S - 2f) phi and a_b = S - a_a, S the sum of their means and f the
     * presence fraction (both present everywhere); each of the two with the
     * mean's own density and specific energy (a_k rho_k and a_k rho_k e_k
     * in proportion to a_k); every other material, the velocity and the
     * part of the mean total energy that the mean velocity's kinetic energy
     * and the materials' energies do not hold, uniform. Linear in phi, so
     * every mean is kept, and a uniform velocity and pressure stay uniform.
     * @p states holds n_components values per point.
     */
    void
    sharpened_states(const double      *w_mean,
                     const unsigned int a,
                     const unsigned int b,
                     const unsigned int n,
                     const double      *phi,
                     double            *states) const;

    /// rho p and 1 + a_k of every material.
    static constexpr unsigned int n_indicator_quantities = 1 + n_materials;

    /**
     * The shock indicator's quantities at @p n points of one cell: rho p
     * (mixture), then 1 + a_k per material (@p q holds them one quantity
     * after the other). The shift by 1 makes the modal energy of a_k
     * measure its variation against 1, not against its own mean: a
     * material interface inside a cell (a_k varying by more than about
     * 0.1) blends the cell towards its mean like a shock, while the
     * round-off-sized noise of a trace does not.
     */
    void
    indicator_quantity(const unsigned int n,
                       const double      *states,
                       double            *rho,
                       double *,
                       double *q,
                       double *) const
    {
      for (unsigned int i = 0; i < n; ++i)
        {
          const double *w = states + i * n_components;
          rho[i]          = w[0];
          q[i]            = w[0] * pressure(w);
          for (unsigned int m = 0; m < n_materials; ++m)
            q[(1 + m) * n + i] = 1. + w[first_volume_fraction + m];
        }
    }

    /**
     * Pressure relaxation and energy reset at @p n points (the seed paper's
     * A7, iterated to equilibrium): the material energies are first scaled
     * to the mixture energy rho E - |m|^2/(2 rho) (shared in proportion to
     * a_k / (rho_k Gamma_k), so that all pressures move alike); then
     * repeatedly p* = sum(a_k p_k/K_k) / sum(a_k/K_k), K_k = rho_k c_k^2,
     * da_k = a_k (p_k - p*)/K_k, and d(a_k rho_k e_k) = -p* da_k, until
     * |p_k - p*| <= tolerance (|p*| + K), or the iteration limit. Mass,
     * the sum of the a_k and the mixture energy are kept exactly; each step
     * is damped to keep a_k >= a_min.
     */
    void
    relax(const unsigned int n, StateTensor *w) const;

  private:
    /// With strength, at the end of relax(): B'e of every resolved solid
    /// returned to its yield surface by its constitutive model, the
    /// released stored energy added to its energy; B'e = I elsewhere.
    void
    return_to_yield(unsigned int n, StateTensor *w) const;

    /// The specific energy of material m in @p w as the closure sees it
    /// (physics::material_state(): the mixture's where m alone is present).
    double
    energy_of(const unsigned int m, const double *w) const
    {
      return physics::material_state(materials, layout(), m, w).internal_energy;
    }

    /// The distension alpha = 1/(1 - phi) of material m in @p w (1 where
    /// it is not porous).
    double
    distension_of(const unsigned int m, const double *w) const
    {
      return 1. / (1. - physics::porosity(materials, layout(), m, w));
    }

    /// rho_k and e_k of each material at the points (guarded divisions).
    template <typename Values>
    void
    material_states(const unsigned int n,
                    const Values      &w,
                    Thermodynamics    &thermo) const
    {
      const Number tiny(1e-300);
      for (unsigned int q = 0; q < n; ++q)
        {
          const StateTensor w_q = w(q);
          for (unsigned int m = 0; m < n_materials; ++m)
            {
              const Number a_k = std::max(w_q[first_volume_fraction + m], tiny);
              const Number m_k = std::max(w_q[first_partial_density + m], tiny);
              thermo.rho_k[m][q] = m_k / a_k;
              thermo.e_k[m][q]   = w_q[first_partial_energy + m] / m_k;
              thermo.y_k[m][q] =
                std::max(w_q[first_partial_density + m], Number()) /
                w_q[State::density];
              thermo.present[m][q] = dealii::compare_and_apply_mask<
                dealii::SIMDComparison::greater_than_or_equal>(
                w_q[first_volume_fraction + m],
                Number(present_fraction()),
                Number(1.),
                Number(0.));
              if constexpr (strength_)
                {
                  if (materials.is_porous(m))
                    thermo.alpha_k[m][q] =
                      Number(1.) / (Number(1.) - porosity_at(w_q, m));
                  // The point's G where m carries stress; its initial G
                  // where its history is a ratio of small numbers.
                  if (materials.shear_modulus(m) > 0.)
                    thermo.G_k[m][q] = dealii::compare_and_apply_mask<
                      dealii::SIMDComparison::greater_than_or_equal>(
                      stress_margin(m, w_q),
                      Number(),
                      shear_modulus_at(w_q, m),
                      Number(materials.shear_modulus(m)));
                }
            }
          // Where one material alone is present and the mixture's internal
          // energy is reliable, its energy from that less the traces'
          // (material_state()).
          Number count = Number();
          for (unsigned int m = 0; m < n_materials; ++m)
            count += thermo.present[m][q];
          const Number rho_e =
            specific_internal_energy<dim>(w_q) * w_q[State::density] -
            stored_energy(w_q);
          Number floor = Number();
          for (unsigned int m = 0; m < n_materials; ++m)
            floor += std::max(w_q[first_partial_density + m], Number()) *
                     Number(materials.energy_floor(m));
          count = dealii::compare_and_apply_mask<
            dealii::SIMDComparison::greater_than>(
            rho_e - floor,
            Number(materials.dual_energy_threshold) *
              (w_q[State::energy] - floor),
            count,
            Number(0.));
          for (unsigned int m = 0; m < n_materials; ++m)
            {
              Number others = Number();
              for (unsigned int j = 0; j < n_materials; ++j)
                if (j != m)
                  others += w_q[first_partial_energy + j];
              const Number alone =
                dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
                  count,
                  Number(1.),
                  thermo.present[m][q],
                  Number(0.));
              thermo.e_k[m][q] =
                dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
                  alone,
                  Number(1.),
                  (rho_e - others) /
                    std::max(w_q[first_partial_density + m], tiny),
                  thermo.e_k[m][q]);
            }
        }
    }

    template <typename Values>
    void
    mixture_pressure(const unsigned int n,
                     const Values      &w,
                     Thermodynamics    &thermo,
                     Number            *p) const
    {
      for (unsigned int q = 0; q < n; ++q)
        {
          const StateTensor w_q = w(q);
          Number            sum = Number(), a = Number();
          for (unsigned int m = 0; m < n_materials; ++m)
            {
              const Number a_k =
                w_q[first_volume_fraction + m] * thermo.present[m][q];
              // (a_k p_k would be NaN for an absent material with a NaN
              // pressure even with a_k = 0.)
              sum +=
                dealii::compare_and_apply_mask<dealii::SIMDComparison::equal>(
                  thermo.present[m][q],
                  Number(1.),
                  a_k * thermo.p_k[m][q],
                  Number());
              a += a_k;
            }
          p[q]        = sum / a;
          thermo.p[q] = p[q];
        }
    }

    /**
     * thermo.deviator and thermo.distortion_rate: the Reuss (iso-stress)
     * mixing of paper A6b over the solids that carry stress, 1/G_s =
     * sum_k (a_k/a_s)/G_k with a_s = sum_k a_k, softened by the rest of the
     * cell (fluids, fragmented solids, traces: a fraction f = 1 - a_s
     * without shear stiffness) as the self-consistent estimate for
     * spherical voids (Budiansky 1965, JMPS 13:223; its nu = 1/5 form),
     * G = G_s max(0, 1 - 2 f). Then s = G sum_k (a_k/a_s) dev(B'e_k), and
     * material k is distorted by L_k = G/(a_s G_k) L, so that the stress
     * power s : D equals the rate of the stored energy sum_k a_k G_k/2
     * (tr B'e_k - 3). A fluid diffused into a solid (1 %) softens it by
     * 2 %; a cell cut by a free surface with half or more gas carries no
     * shear stress, and the gas's velocity noise does not distort the solid.
     */
    template <typename Values>
    void
    stress_deviator(const unsigned int n,
                    const Values      &w,
                    Thermodynamics    &thermo) const
    {
      for (unsigned int q = 0; q < n; ++q)
        {
          const StateTensor w_q = w(q);
          // Per solid: 1 where it carries stress; the carrying fraction
          // a_s and its Reuss compliance a_s/G_s.
          std::array<Number, n_materials> carries;
          Number                          a_s = Number(), compliance = Number();
          for (unsigned int m = 0; m < n_materials; ++m)
            {
              carries[m] = Number();
              if (!(materials.shear_modulus(m) > 0.))
                continue;
              carries[m] = dealii::compare_and_apply_mask<
                dealii::SIMDComparison::greater_than_or_equal>(
                stress_margin(m, w_q),
                Number(),
                Number(1.),
                Number());
              const Number a = carries[m] * w_q[first_volume_fraction + m];
              a_s += a;
              compliance += a / std::max(thermo.G_k[m][q], Number(1e-300));
            }
          // G/a_s = (1 - 2 f)/compliance, f = 1 - a_s; 0 where nothing
          // carries stress.
          const Number G_per_fraction = dealii::compare_and_apply_mask<
            dealii::SIMDComparison::greater_than>(
            compliance,
            Number(),
            std::max(Number(2.) * a_s - Number(1.), Number()) /
              std::max(compliance, Number(1e-300)),
            Number());
          Gradient s;
          for (unsigned int m = 0; m < n_materials; ++m)
            {
              thermo.distortion_rate[m][q] = Number();
              if (!(materials.shear_modulus(m) > 0.))
                continue;
              const unsigned int h = first_history + m * n_history;
              // The iso-stress share, at most maximum_distortion_share: a
              // solid far softer than the cell (regolith at 1e-3 of steel's
              // G, or nearly molten) would be stretched by many times the
              // cell's strain rate.
              thermo.distortion_rate[m][q] =
                carries[m] *
                std::min(G_per_fraction /
                           std::max(thermo.G_k[m][q], Number(1e-300)),
                         Number(maximum_distortion_share));
              // G (a_k/a_s) (det H)^(-1/3) where m carries stress, else 0.
              const Number factor = carries[m] * G_per_fraction *
                                    w_q[first_volume_fraction + m] *
                                    isochoric_scale(w_q, m);
              const Number third =
                Number(1. / 3.) * (w_q[h] + w_q[h + 1] + w_q[h + 2]);
              for (unsigned int j = 0; j < n_distortion; ++j)
                {
                  const unsigned int a = distortion_row(j),
                                     b = distortion_column(j);
                  if (a < dim && b < dim)
                    {
                      const Number d =
                        factor * (w_q[h + j] - (a == b ? third : Number()));
                      s[a][b] += d;
                      if (a != b)
                        s[b][a] += d;
                    }
                }
            }
          thermo.deviator[q] = s;
        }
    }

    /// The largest share G/(a_s G_k) of the velocity gradient that distorts
    /// a solid (stress_deviator()): the iso-stress partition strains a phase
    /// k times softer than the cell k times faster; beyond 10 the clipped
    /// phase stores less energy than the stress power, which the energy
    /// reset turns into heat.
    static constexpr double maximum_distortion_share = 10.;

    /// sqrt(sum Y_k c_k^2) over the materials whose c_k is a number: a
    /// trace material in an inadmissible state (which the limiter keeps out
    /// of materials that are present) does not poison the wave speed.
    void
    frozen_sound_speed(unsigned int          n,
                       const Thermodynamics &thermo,
                       Number               *c) const;

    MaterialList                          materials;
    mutable dealii::AlignedVector<Number> e_ghost, e_roundtrip, rho_ghost,
      p_ghost;
    mutable Thermodynamics relax_thermo;
  };



} // namespace regolith::physics
