// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/eos/reference_isentrope.h>
#include <regolith/material/melt_curves.h>
#include <regolith/material/point_state.h>
#include <regolith/material/thermal_model.h>

#include <cmath>
#include <type_traits>

namespace regolith::material
{
  /**
   * What every constitutive model shares: the solid EOS (a concrete model
   * type, so calls are inline), the thermal model and the melt curves.
   * Temperature follows PHYSICS_NOTES §5: T = T(e_th) with
   * e_th = e_eos - e_c(rho_s), e_c the EOS's reference isentrope.
   */
  template <typename EOS>
  class MaterialCore
  {
  public:
    MaterialCore(const EOS          &eos,
                 const double        solid_reference_density,
                 const ThermalModel &thermal,
                 const MeltCurves   &melt)
      : eos(&eos)
      , rho_s0(solid_reference_density)
      , thermal(thermal)
      , melt(melt)
    {
      if constexpr (has_cold_energy<EOS>::value)
        cold.initialize(
          [&eos](const double rho, const double e) {
            double P, c;
            eos.evaluate(rho, e, P, c);
            return P;
          },
          rho_s0,
          thermal.thermal_energy(0.));
    }

    /**
     * Initial state with porosity @p phi0 at temperature @p T, B'_e = I.
     * With @p stress_free, rho_s solves P_s(rho_s, e_c(rho_s) + e_th(T)) = 0
     * by bracketed bisection; otherwise rho_s = rho_s0.
     */
    PointState
    make_initial_state(const double phi0,
                       const double T,
                       const bool   stress_free) const
    {
      const auto f = [&](const double rho_s) {
        double P, c;
        solid_pressure(rho_s, energy_at_temperature(rho_s, T), P, c);
        return P;
      };
      double rho_s = rho_s0;
      if (stress_free && f(rho_s0) != 0.)
        {
          const double step = f(rho_s0) > 0. ? 0.99 : 1. / 0.99;
          double       lo = rho_s0, hi = rho_s0 * step;
          for (unsigned int k = 0; k < 200 && (f(lo) > 0.) == (f(hi) > 0.); ++k)
            {
              lo = hi;
              hi *= step;
            }
          if ((f(lo) > 0.) != (f(hi) > 0.))
            {
              for (unsigned int k = 0; k < 100; ++k)
                {
                  const double mid                          = 0.5 * (lo + hi);
                  ((f(mid) > 0.) == (f(lo) > 0.) ? lo : hi) = mid;
                }
              rho_s = 0.5 * (lo + hi);
            }
        }
      PointState s;
      s.porosity        = phi0;
      s.density         = (1. - phi0) * rho_s;
      s.internal_energy = energy_at_temperature(rho_s, T);
      return s;
    }

    /// Solid pressure and sound speed at (rho_s, e).
    void
    solid_pressure(const double rho_s,
                   const double e,
                   double      &P_s,
                   double      &c_s) const
    {
      eos->evaluate(rho_s, e, P_s, c_s);
    }

    /**
     * Cold energy of the solid: the isentrope through the 0 K state at
     * rho_s0, shifted by e_th(0) so that it vanishes at rho_s0. Then
     * e_th = e - e_c(rho_s) grows like rho^Gamma under isentropic
     * compression from any temperature (doc/materials.md). 0 for gases.
     */
    double
    cold_energy(const double rho_s) const
    {
      if constexpr (has_cold_energy<EOS>::value)
        return cold.energy(rho_s) - thermal.thermal_energy(0.);
      else
        return 0.;
    }

    /// Fills temperature and melt fraction of @p r.
    void
    thermal_response(const double   rho_s,
                     const double   e_eos,
                     PointResponse &r) const
    {
      r.temperature   = thermal.temperature(e_eos - cold_energy(rho_s));
      r.melt_fraction = melt.melt_fraction(r.pressure, r.temperature);
    }

    /**
     * The share of its strength (G and Y) a solid keeps at grain density
     * @p rho_s, EOS energy @p e_eos and pressure @p P: 1 - the melt
     * fraction, falling linearly from the solidus to the liquidus
     * (MeltCurves; the strength vanishes with melt, doc/materials.md).
     */
    double
    strength_retained(const double rho_s,
                      const double e_eos,
                      const double P) const
    {
      return 1. - melt.melt_fraction(P,
                                     thermal.temperature(e_eos -
                                                         cold_energy(rho_s)));
    }

    /// The EOS energy at (rho_s, T).
    double
    energy_at_temperature(const double rho_s, const double T) const
    {
      return cold_energy(rho_s) + thermal.thermal_energy(T);
    }

    const EOS   *eos;
    double       rho_s0; ///< solid reference density, kg/m^3
    ThermalModel thermal;
    MeltCurves   melt;

  private:
    eos::ReferenceIsentrope cold;

    template <typename T, typename = void>
    struct has_cold_energy : std::false_type
    {};
    template <typename T>
    struct has_cold_energy<
      T,
      std::void_t<decltype(std::declval<const T &>().cold_energy(1.))>>
      : std::true_type
    {};
  };
} // namespace regolith::material
