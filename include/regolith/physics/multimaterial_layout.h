// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/aligned_vector.h>

#include <regolith/eos/equation_of_state.h>
#include <regolith/material/material.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace regolith::physics
{
  /// The materials of a multi-material run: names and equations of state.
  struct MaterialList
  {
    std::vector<std::string>                                 names;
    std::vector<std::shared_ptr<const eos::EquationOfState>> eos;
    /// Floor of the volume fractions (Multi-material/Minimum volume
    /// fraction).
    double minimum_volume_fraction = 1e-8;
    /// Pressure relaxation stops at max |p_k - p*| / (rho_k c_k^2) below
    /// this.
    double       relaxation_tolerance      = 1e-8;
    unsigned int max_relaxation_iterations = 50;
    /// Dual-energy switch (Bryan et al. 1995): where the mixture's internal
    /// energy rho E - |rho u|^2/(2 rho) is below this fraction of rho E, it
    /// is a small difference of large numbers, and the materials keep
    /// their own energies (Multi-material/Dual energy threshold).
    double dual_energy_threshold = 1e-3;
    /// How the energy reset shares the mixture's internal energy that the
    /// material energies do not hold (Multi-material/Energy reset): in
    /// proportion to a_k rho_k / (dp_k/de_k), so that every pressure moves
    /// alike (isobaric), or to the partial densities (mass: every material
    /// takes the same specific energy).
    enum class EnergyReset
    {
      isobaric,
      mass
    };
    EnergyReset energy_reset = EnergyReset::isobaric;
    /// Pressure relaxation (Multi-material/Relaxation): damped linearized
    /// steps (false), or a bracketed solve of the equilibrium (true).
    bool exact_relaxation = false;
    /// THINC steepness of interface sharpening (Multi-material/Interface
    /// sharpening, THINC steepness); 0: none.
    double interface_steepness = 0.;
    /// See energy_floor().
    std::vector<double> energy_floors;
    /// An unresolved condensed material (present, below resolved_fraction())
    /// is kept at a density within [rho0 / r, r rho0] of its EOS's rho0
    /// (Multi-material/Trace density ratio r).
    double trace_density_ratio = 2.;
    /// Each resolved material's sound speed is raised to its EOS's
    /// positivity wave speed by at most this factor (Multi-material/Wave
    /// speed raise limit).
    double wave_speed_raise_limit = 4.;
    /// See energy_ceiling().
    std::vector<double> energy_ceilings;
    /// What a material holds above its energy_ceiling(): removed from the
    /// mixture (false), or given to the point's resolved materials below
    /// their ceilings, by mass (true; Multi-material/Energy above
    /// ceiling).
    bool ceiling_energy_kept = false;
    /// Per material: the constitutive model of a solid (Multi-material/
    /// Material N/Constitutive model), null for a fluid, and its shear
    /// modulus G (0 for a fluid).
    std::vector<std::shared_ptr<const material::Material>> solids;
    std::vector<double>                                    shear_moduli;

    /// Per material: whether it is porous (a P-alpha model): its density
    /// in the system is the bulk density rho = rho_s/alpha, alpha = 1/(1 -
    /// phi) its distension, phi carried as a history component.
    std::vector<bool> porous;

    bool
    is_porous(const unsigned int m) const
    {
      return m < porous.size() && porous[m];
    }

    /// Whether some material has strength or porosity (the run needs the
    /// system with history components: elastic distortion, plastic strain,
    /// porosity).
    bool
    has_strength() const
    {
      return std::any_of(shear_moduli.begin(),
                         shear_moduli.end(),
                         [](const double g) { return g > 0.; }) ||
             std::find(porous.begin(), porous.end(), true) != porous.end();
    }

    /**
     * @name Material m's equation of state at bulk density
     * For a porous material with distension alpha the solid's at the grain
     * density alpha rho, P = P_s(alpha rho, e)/alpha (Carroll & Holt 1972,
     * JAP 43:1626; PHYSICS_NOTES §4), so c = c_s(alpha rho, e) at fixed
     * alpha, e(rho, P) = e_s(alpha rho, alpha P), e_min(rho) = e_s,min(alpha
     * rho); otherwise the EOS itself. Batched over @p n points (double or
     * VectorizedNumber) with alpha per point (nullptr: 1); one virtual call
     * per batch.
     */
    /// @{
    template <typename T>
    void
    pressure(const unsigned int m,
             const unsigned int n,
             const T           *rho,
             const T           *e,
             T                 *p,
             const T           *alpha) const
    {
      const bool porous_here = alpha && is_porous(m);
      T         *rho_s       = const_cast<T *>(rho);
      if (porous_here)
        {
          rho_s = porous_scratch<T>(n, 0);
          for (unsigned int i = 0; i < n; ++i)
            rho_s[i] = alpha[i] * rho[i];
        }
      // (The EOS's pressure alone is batched for VectorizedNumber only.)
      if constexpr (std::is_same_v<T, VectorizedNumber>)
        eos[m]->pressure(n, rho_s, e, p);
      else
        eos[m]->pressure_and_sound_speed(n,
                                         rho_s,
                                         e,
                                         p,
                                         porous_scratch<T>(n, 1));
      if (porous_here)
        for (unsigned int i = 0; i < n; ++i)
          p[i] /= alpha[i];
    }

    template <typename T>
    void
    pressure_and_sound_speed(const unsigned int m,
                             const unsigned int n,
                             const T           *rho,
                             const T           *e,
                             T                 *p,
                             T                 *c,
                             const T           *alpha) const
    {
      if (!alpha || !is_porous(m))
        return eos[m]->pressure_and_sound_speed(n, rho, e, p, c);
      T *rho_s = porous_scratch<T>(n, 0);
      for (unsigned int i = 0; i < n; ++i)
        rho_s[i] = alpha[i] * rho[i];
      eos[m]->pressure_and_sound_speed(n, rho_s, e, p, c);
      for (unsigned int i = 0; i < n; ++i)
        p[i] /= alpha[i];
    }

    template <typename T>
    void
    internal_energy(const unsigned int m,
                    const unsigned int n,
                    const T           *rho,
                    const T           *p,
                    T                 *e,
                    const T           *alpha) const
    {
      if (!alpha || !is_porous(m))
        return eos[m]->internal_energy(n, rho, p, e);
      T *rho_s = porous_scratch<T>(n, 0), *p_s = porous_scratch<T>(n, 1);
      for (unsigned int i = 0; i < n; ++i)
        {
          rho_s[i] = alpha[i] * rho[i];
          p_s[i]   = alpha[i] * p[i];
        }
      eos[m]->internal_energy(n, rho_s, p_s, e);
    }

    void
    minimum_internal_energy(const unsigned int      m,
                            const unsigned int      n,
                            const VectorizedNumber *rho,
                            VectorizedNumber       *e_min,
                            const VectorizedNumber *alpha) const
    {
      if (!alpha || !is_porous(m))
        return eos[m]->minimum_internal_energy(n, rho, e_min);
      auto *rho_s = porous_scratch<VectorizedNumber>(n, 0);
      for (unsigned int i = 0; i < n; ++i)
        rho_s[i] = alpha[i] * rho[i];
      eos[m]->minimum_internal_energy(n, rho_s, e_min);
    }

    /// The positivity wave speed (eos::EquationOfState::
    /// positivity_wave_speed()) at bulk pressure @p p: |P|/(rho sqrt(2 (e -
    /// e_min))) is the same in bulk and grain quantities.
    void
    positivity_wave_speed(const unsigned int      m,
                          const unsigned int      n,
                          const VectorizedNumber *rho,
                          const VectorizedNumber *e,
                          const VectorizedNumber *p,
                          VectorizedNumber       *c,
                          const VectorizedNumber *alpha) const
    {
      if (!alpha || !is_porous(m))
        return eos[m]->positivity_wave_speed(n, rho, e, p, c);
      auto *rho_s = porous_scratch<VectorizedNumber>(n, 0),
           *p_s   = porous_scratch<VectorizedNumber>(n, 1);
      for (unsigned int i = 0; i < n; ++i)
        {
          rho_s[i] = alpha[i] * rho[i];
          p_s[i]   = alpha[i] * p[i];
        }
      eos[m]->positivity_wave_speed(n, rho_s, e, p_s, c);
    }

    double
    pressure(const unsigned int m,
             const double       rho,
             const double       e,
             const double       alpha = 1.) const
    {
      return is_porous(m) ? eos[m]->pressure(alpha * rho, e) / alpha :
                            eos[m]->pressure(rho, e);
    }

    double
    internal_energy(const unsigned int m,
                    const double       rho,
                    const double       p,
                    const double       alpha = 1.) const
    {
      return is_porous(m) ? eos[m]->internal_energy(alpha * rho, alpha * p) :
                            eos[m]->internal_energy(rho, p);
    }

    double
    minimum_internal_energy(const unsigned int m,
                            const double       rho,
                            const double       alpha = 1.) const
    {
      return eos[m]->minimum_internal_energy(is_porous(m) ? alpha * rho : rho);
    }

    bool
    is_admissible(const unsigned int m,
                  const double       rho,
                  const double       e,
                  const double       alpha = 1.) const
    {
      return eos[m]->is_admissible(is_porous(m) ? alpha * rho : rho, e);
    }

    /// The bulk reference density of material m: the EOS's rho0, divided by
    /// the initial distension of a porous material.
    double
    reference_density(const unsigned int m) const
    {
      return eos[m]->reference_density() *
             (m < initial_porosities.size() ? 1. - initial_porosities[m] : 1.);
    }

    /// Per material: the initial porosity phi0 of a porous material, 0
    /// otherwise.
    std::vector<double> initial_porosities;
    /// Per material: the initial breakage B0 (the breakage model), else 0.
    std::vector<double> initial_breakages;
    /// @}

    /// G of material m in its initial state (0 for a fluid): whether it is
    /// a solid, and the G a point starts from. A point's G is carried with
    /// it (physics::MultiMaterialLayout::shear_modulus(), set by the model:
    /// G_s/alpha for P-alpha, eq. 13 for the breakage model).
    double
    shear_modulus(const unsigned int m) const
    {
      return m < shear_moduli.size() ? shear_moduli[m] : 0.;
    }

    unsigned int
    size() const
    {
      return names.size();
    }

    /// The lowest specific energy material @p m admits: its EOS's e_min at
    /// its reference density (the cold curve's minimum), or 0 if that is
    /// positive (a stiffened gas's e_min falls with density). The dual-energy
    /// switch measures internal energies from there, since the zero of e
    /// is a convention (Mie-Gruneisen steel at 300 K and 1e5 Pa has e =
    /// -64 kJ/kg). 0 before set_energy_floors().
    double
    energy_floor(const unsigned int m) const
    {
      return m < energy_floors.size() ? energy_floors[m] : 0.;
    }

    /// The highest specific internal energy relax() leaves material @p m
    /// (Multi-material/Material N/Maximum specific internal energy; the
    /// excess leaves the mixture or goes to the other materials,
    /// ceiling_energy_kept), for a background gas standing in for vacuum;
    /// +infinity where none is set.
    double
    energy_ceiling(const unsigned int m) const
    {
      return m < energy_ceilings.size() && energy_ceilings[m] > 0. ?
               energy_ceilings[m] :
               std::numeric_limits<double>::infinity();
    }

    /// Whether any material has an energy_ceiling().
    bool
    has_energy_ceilings() const
    {
      return std::any_of(energy_ceilings.begin(),
                         energy_ceilings.end(),
                         [](const double e) { return e > 0.; });
    }

    /// Fills energy_floor() (and resolved_fraction(m)) from the equations
    /// of state.
    void
    set_energy_floors()
    {
      resolved_fractions.clear();
      fragment_densities.clear();
      for (unsigned int m = 0; m < eos.size(); ++m)
        {
          resolved_fractions.push_back(resolved_fraction(m));
          fragment_densities.push_back(reference_density(m) /
                                       trace_density_ratio);
        }
      energy_floors.clear();
      for (const auto &model : eos)
        energy_floors.push_back(
          std::min(0.,
                   model->minimum_internal_energy(model->reference_density())));
    }


    /// Volume fraction from which a material takes part in the mixture's
    /// pressure, sound speed, admissibility and relaxation: below it, a
    /// material is a trace whose density and energy are ratios of
    /// round-off-sized numbers (100 times the floor).
    double
    present_fraction() const
    {
      return 100. * minimum_volume_fraction;
    }

    /// The densities [lo, hi] an unresolved material m is held within:
    /// [rho0 / r, r rho0] for a condensed one (r = trace_density_ratio),
    /// any for a gas.
    void
    trace_density_range(const unsigned int m, double &lo, double &hi) const
    {
      const bool condensed = eos[m]->is_condensed();
      lo = condensed ? reference_density(m) / trace_density_ratio : 0.;
      hi = condensed ? reference_density(m) * trace_density_ratio : 1e300;
    }

    /// Volume fraction from which a present material's density and energy
    /// are its own (100 times the presence fraction); below it they are
    /// pinned to the pressure of the resolved materials.
    double
    resolved_fraction() const
    {
      return 100. * present_fraction();
    }

    /// Volume fraction from which material @p m's density, energy and
    /// distortion are its own: resolved_fraction(), for a condensed material
    /// at least 1e-4 (below, a solid or liquid is a spray whose m_k / a_k is
    /// a ratio of small polynomials; the 2D impact stopped on regolith at
    /// 1.9e-5 of a gas cell's volume and 99.7 % of its mass at 7.5 rho0).
    /// A solid below it is held stress-free.
    double
    resolved_fraction(const unsigned int m) const
    {
      if (m < resolved_fractions.size())
        return resolved_fractions[m];
      return eos[m]->is_condensed() ? std::max(resolved_fraction(), 1e-4) :
                                      resolved_fraction();
    }

    /// Scratch array @p slot (0 or 1) of at least @p n entries for the
    /// porous EOS calls (per thread, grown once).
    template <typename T>
    static T *
    porous_scratch(const unsigned int n, const unsigned int slot)
    {
      static thread_local dealii::AlignedVector<T> scratch[2];
      if (scratch[slot].size() < n)
        scratch[slot].resize(n);
      return scratch[slot].data();
    }

    /// resolved_fraction(m) of every material, kept by set_energy_floors()
    /// (no virtual call per point).
    std::vector<double> resolved_fractions;

    /// The density below which a solid is fragmented and carries no stress:
    /// rho0 / r of its EOS (r = trace_density_ratio, Multi-material/Trace
    /// density ratio). Kept by set_energy_floors().
    std::vector<double> fragment_densities;

    /**
     * Whether material m with volume fraction @p a and partial density
     * @p mass carries stress: a solid (shear_modulus(m) > 0), resolved
     * (a >= resolved_fraction(m): below it, its distortion is a ratio of
     * small numbers), and not expanded below fragment_densities[m] (the
     * seed's regolith carries no tension; a point of a polynomial across a
     * free surface can hold a solid at 1e-4 rho0, whose shear wave speed
     * sqrt(4G/(3 rho)) would set the time step).
     */
    bool
    carries_stress(const unsigned int m,
                   const double       a,
                   const double       mass) const
    {
      return shear_modulus(m) > 0. && a >= resolved_fraction(m) &&
             mass >= a * (m < fragment_densities.size() ?
                            fragment_densities[m] :
                            reference_density(m) / trace_density_ratio);
    }
  };


  /// Number of components of the unimodular elastic distortion B'e kept
  /// in dimension @p dim: xx, yy, zz (1D), and xy (2D), xz, yz (3D).
  constexpr unsigned int
  n_distortion_components(const int dim)
  {
    return dim == 1 ? 3 : (dim == 2 ? 4 : 6);
  }

  /// Number of history components per material with strength in dimension
  /// @p dim (MultiMaterialLayout): B'e, then eps_p, phi, B, G, D, eps_c.
  constexpr unsigned int
  n_history_components(const int dim)
  {
    return n_distortion_components(dim) + 6;
  }

  /// Row and column of distortion component @p j (xx, yy, zz, xy, xz, yz).
  constexpr unsigned int
  distortion_row(const unsigned int j)
  {
    return j < 3 ? j : (j == 5 ? 1 : 0);
  }
  constexpr unsigned int
  distortion_column(const unsigned int j)
  {
    return j < 3 ? j : (j == 3 ? 1 : 2);
  }

  /**
   * det H of the symmetric distortion H (components xx, yy, zz, xy, xz, yz,
   * the first @p n of them; the missing ones zero). The isochoric part of
   * B'e = H / m is H / (det H)^(1/3), whatever the mass m: the stored
   * energy and the stress are taken from it (the isochoric neo-Hookean
   * form, Simo & Hughes 1998, sec. 9.2), so that an error in det B'e (the
   * DG polynomials of H and m are separate) holds no energy.
   */
  template <typename T>
  inline T
  distortion_determinant(const T *H, const unsigned int n)
  {
    if (n == 3)
      return H[0] * H[1] * H[2];
    if (n == 4)
      return H[2] * (H[0] * H[1] - H[3] * H[3]);
    return H[0] * (H[1] * H[2] - H[5] * H[5]) -
           H[3] * (H[3] * H[2] - H[5] * H[4]) +
           H[4] * (H[3] * H[5] - H[1] * H[4]);
  }


  /**
   * Whether the symmetric distortion H (the layout of
   * distortion_determinant()) is positive definite (Sylvester's criterion
   * on its leading minors): only then is H / (det H)^(1/3) an isochoric
   * B'e. The DG polynomial of a_k rho_k B'e is positive definite where the
   * relaxation left it (its Gauss points), but need not be between them
   * where the mass varies steeply; such a point carries no stress.
   */
  template <typename T>
  inline bool
  distortion_is_positive_definite(const T *H, const unsigned int n)
  {
    if (n == 3)
      return H[0] > 0. && H[1] > 0. && H[2] > 0.;
    if (!(H[0] > 0. && H[0] * H[1] - H[3] * H[3] > 0.))
      return false;
    return n == 4 ? H[2] > 0. : distortion_determinant(H, n) > 0.;
  }

  /**
   * tr H / (det H)^(1/3): the trace of the isochoric B'e of H, at least 3
   * (3 for H proportional to I), and 2 W / G + 3 with W the stored energy
   * per volume; +infinity where H is not positive definite. The distortion
   * limiter bounds it (dg_limiter.templates.h).
   */
  inline double
  isochoric_trace(const double *H, const unsigned int n)
  {
    if (!distortion_is_positive_definite(H, n))
      return std::numeric_limits<double>::infinity();
    return (H[0] + H[1] + H[2]) / std::cbrt(distortion_determinant(H, n));
  }


  /**
   * Where the quantities of material m sit in the state of the
   * multi-material system with n materials in dimension dim
   * (MultiMaterialSystem): after (rho, rho u, rho E) come the n partial
   * densities, the n partial energies and the n volume fractions; with
   * strength, then per material its mass-weighted history: a_k rho_k B'e
   * (n_distortion_components()), then a_k rho_k times: eps_p (equivalent
   * plastic strain), phi (porosity; 0 unless porous), B (breakage; 0 unless
   * the breakage model), G (the shear modulus at the point as the model
   * last set it; 0 for a fluid), D (the energy dissipated per mass:
   * plastic work, compaction, breakage) and eps_c (the accumulated
   * compaction strain, the integral of -dphi/(1 - phi), which with eps_p
   * decides the onset of breakage, paper eq. 10a and Table 2's eps_vc).
   */
  struct MultiMaterialLayout
  {
    unsigned int dim, n_materials;
    bool         strength = false;

    unsigned int
    n_history() const
    {
      return strength ? n_history_components(dim) : 0;
    }
    /// a_k rho_k B'e_j of material m (j < n_distortion_components(dim)).
    unsigned int
    distortion(const unsigned int m, const unsigned int j) const
    {
      return dim + 2 + 3 * n_materials + m * n_history() + j;
    }
    unsigned int
    plastic_strain(const unsigned int m) const
    {
      return distortion(m, n_distortion_components(dim));
    }
    unsigned int
    porosity(const unsigned int m) const
    {
      return distortion(m, n_distortion_components(dim) + 1);
    }
    unsigned int
    breakage(const unsigned int m) const
    {
      return distortion(m, n_distortion_components(dim) + 2);
    }
    unsigned int
    shear_modulus(const unsigned int m) const
    {
      return distortion(m, n_distortion_components(dim) + 3);
    }
    unsigned int
    dissipation(const unsigned int m) const
    {
      return distortion(m, n_distortion_components(dim) + 4);
    }
    unsigned int
    compaction_strain(const unsigned int m) const
    {
      return distortion(m, n_distortion_components(dim) + 5);
    }

    unsigned int
    partial_density(const unsigned int m) const
    {
      return dim + 2 + m;
    }
    unsigned int
    partial_energy(const unsigned int m) const
    {
      return dim + 2 + n_materials + m;
    }
    unsigned int
    volume_fraction(const unsigned int m) const
    {
      return dim + 2 + 2 * n_materials + m;
    }
    unsigned int
    n_components() const
    {
      return dim + 2 + 3 * n_materials + n_materials * n_history();
    }
  };


  /**
   * The porosity phi of material @p m at @p w: its history a_k rho_k phi
   * over a_k rho_k, within [0, phi0] (compaction only lowers it; the bound
   * keeps a polynomial's overshoot out); 0 for a material that is not
   * porous or has no mass.
   */
  inline double
  porosity(const MaterialList        &materials,
           const MultiMaterialLayout &layout,
           const unsigned int         m,
           const double              *w)
  {
    const double mass = w[layout.partial_density(m)];
    if (!layout.strength || !materials.is_porous(m) || !(mass > 0.))
      return 0.;
    return std::min(std::max(w[layout.porosity(m)] / mass, 0.),
                    materials.initial_porosities[m]);
  }


  /**
   * The shear modulus of material @p m at @p w: its history a_k rho_k G over
   * a_k rho_k (not below 0); 0 without strength or mass.
   */
  inline double
  shear_modulus(const MultiMaterialLayout &layout,
                const unsigned int         m,
                const double              *w)
  {
    const double mass = w[layout.partial_density(m)];
    if (!layout.strength || !(mass > 0.))
      return 0.;
    return std::max(w[layout.shear_modulus(m)] / mass, 0.);
  }


  /**
   * Stored elastic energy per unit volume of the mixture at @p w, sum_k a_k
   * (G_k/2)(tr B'e_k - 3) (the neo-Hookean energy of material::VonMises),
   * over the materials with strength and a positive mass; 0 without
   * strength. The material energies a_k rho_k e_k are thermodynamic (the
   * EOS's); rho E holds this besides them and the kinetic energy. Only
   * solids that carry stress (MaterialList::carries_stress()) hold it.
   */
  inline double
  stored_elastic_energy(const MaterialList        &materials,
                        const MultiMaterialLayout &layout,
                        const double              *w)
  {
    if (!layout.strength)
      return 0.;
    double W = 0.;
    for (unsigned int m = 0; m < layout.n_materials; ++m)
      {
        const double mass = w[layout.partial_density(m)];
        const double G    = shear_modulus(layout, m, w);
        if (materials.carries_stress(m, w[layout.volume_fraction(m)], mass))
          {
            const unsigned int n = n_distortion_components(layout.dim);
            if (!distortion_is_positive_definite(w + layout.distortion(m, 0),
                                                 n))
              continue;
            const double det =
              distortion_determinant(w + layout.distortion(m, 0), n);
            W += w[layout.volume_fraction(m)] * 0.5 * G *
                 ((w[layout.distortion(m, 0)] + w[layout.distortion(m, 1)] +
                   w[layout.distortion(m, 2)]) /
                    std::cbrt(det) -
                  3.);
          }
      }
    return W;
  }


  /**
   * The mixture's shear modulus at @p w as MultiMaterialSystem::
   * stress_deviator(): the Reuss mean G_s of the solids that carry stress
   * (paper A6b), softened by the fraction f = 1 - a_s without shear
   * stiffness as G_s max(0, 1 - 2 f) (self-consistent estimate, Budiansky
   * 1965).
   */
  inline double
  mixture_shear_modulus(const MaterialList        &materials,
                        const MultiMaterialLayout &layout,
                        const double              *w)
  {
    double a_s = 0., compliance = 0.;
    for (unsigned int m = 0; m < layout.n_materials; ++m)
      {
        const double a = w[layout.volume_fraction(m)];
        if (materials.carries_stress(m, a, w[layout.partial_density(m)]))
          {
            a_s += a;
            compliance += a / std::max(shear_modulus(layout, m, w), 1e-300);
          }
      }
    return compliance > 0. ? std::max(0., 2. * a_s - 1.) * a_s / compliance :
                             0.;
  }


  /**
   * The stress deviator G_m dev(B'e_m) of material @p m at @p w (3 x 3,
   * tension positive) into @p s, and its von Mises equivalent sqrt(3/2)|s|
   * returned; zero for a fluid, a material without mass, or without
   * strength in the layout, or one that carries no stress
   * (MaterialList::carries_stress()).
   */
  inline double
  material_deviator(const MaterialList        &materials,
                    const MultiMaterialLayout &layout,
                    const unsigned int         m,
                    const double              *w,
                    double (&s)[3][3])
  {
    for (auto &row : s)
      for (double &v : row)
        v = 0.;
    const double mass = w[layout.partial_density(m)];
    const double G    = shear_modulus(layout, m, w);
    if (!layout.strength || !(mass > 0.) ||
        !materials.carries_stress(m, w[layout.volume_fraction(m)], mass))
      return 0.;
    const unsigned int n = n_distortion_components(layout.dim);
    if (!distortion_is_positive_definite(w + layout.distortion(m, 0), n))
      return 0.;
    const double det = distortion_determinant(w + layout.distortion(m, 0), n);
    for (unsigned int j = 0; j < n; ++j)
      s[distortion_row(j)][distortion_column(j)] =
        s[distortion_column(j)][distortion_row(j)] =
          G * w[layout.distortion(m, j)] / std::cbrt(det);
    const double third = (s[0][0] + s[1][1] + s[2][2]) / 3.;
    double       norm2 = 0.;
    for (unsigned int i = 0; i < 3; ++i)
      {
        s[i][i] -= third;
        for (unsigned int j = 0; j < 3; ++j)
          norm2 += s[i][j] * s[i][j];
      }
    return std::sqrt(1.5 * norm2);
  }


  /// Volume fraction, density and specific internal energy of material @p m
  /// in the state @p w (zero density where the material is absent).
  struct MaterialPointState
  {
    double volume_fraction = 0., density = 0., internal_energy = 0.;
    /// Distension alpha = 1/(1 - phi) of a porous material, else 1.
    double distension = 1.;

    /// The pressure of this state (MaterialList::pressure()).
    double
    pressure(const MaterialList &materials, const unsigned int m) const
    {
      return materials.pressure(m, density, internal_energy, distension);
    }
  };

  /**
   * The state of material @p m in @p w as the solver sees it
   * (MultiMaterialSystem::closure()): its partial density over its volume
   * fraction, and its partial energy over its partial density, except
   * where it is the only material present and the mixture's internal
   * energy rho e = rho E - |rho u|^2/(2 rho) is at least the dual-energy
   * threshold times rho E (both measured from the materials' energy
   * floors, MaterialList::energy_floor()): there its energy is rho e less the
   * traces' partial energies, so that a pure material's pressure comes from the
   * conservative total energy (as in the Euler system). A fast, cold
   * solid (5 km/s steel: e/E ~ 1e-6) keeps its own energy.
   */
  inline MaterialPointState
  material_state(const MaterialList        &materials,
                 const MultiMaterialLayout &layout,
                 const unsigned int         m,
                 const double              *w)
  {
    MaterialPointState s;
    s.volume_fraction = w[layout.volume_fraction(m)];
    const double mass = w[layout.partial_density(m)];
    if (!(mass > 0. && s.volume_fraction > 0.))
      return s;
    s.density             = mass / s.volume_fraction;
    s.distension          = 1. / (1. - porosity(materials, layout, m, w));
    double       energy   = w[layout.partial_energy(m)];
    const double presence = materials.present_fraction();
    bool         alone    = s.volume_fraction >= presence;
    double       others   = 0.;
    for (unsigned int j = 0; j < layout.n_materials; ++j)
      if (j != m)
        {
          alone = alone && !(w[layout.volume_fraction(j)] >= presence);
          others += w[layout.partial_energy(j)];
        }
    if (alone)
      {
        double kinetic = 0., floor = 0.;
        for (unsigned int d = 0; d < layout.dim; ++d)
          kinetic += w[1 + d] * w[1 + d];
        for (unsigned int j = 0; j < layout.n_materials; ++j)
          floor += std::max(w[layout.partial_density(j)], 0.) *
                   materials.energy_floor(j);
        const double total = w[layout.dim + 1],
                     rho_e = total - 0.5 * kinetic / w[0] -
                             stored_elastic_energy(materials, layout, w);
        if (rho_e - floor > materials.dual_energy_threshold * (total - floor))
          energy = rho_e - others;
      }
    s.internal_energy = energy / mass;
    return s;
  }

  /// Mixture pressure sum a_k p_k / sum a_k over the materials present
  /// (MaterialList::present_fraction()).
  inline double
  mixture_pressure(const MaterialList        &materials,
                   const MultiMaterialLayout &layout,
                   const double              *w)
  {
    double p = 0., a = 0.;
    for (unsigned int m = 0; m < layout.n_materials; ++m)
      {
        const MaterialPointState s = material_state(materials, layout, m, w);
        if (s.density > 0. && s.volume_fraction >= materials.present_fraction())
          {
            p += s.volume_fraction * s.pressure(materials, m);
            a += s.volume_fraction;
          }
      }
    return a > 0. ? p / a : 0.;
  }
} // namespace regolith::physics
