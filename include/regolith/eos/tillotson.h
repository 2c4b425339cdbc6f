// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <regolith/eos/reference_isentrope.h>

#include <cmath>
#include <string>
#include <type_traits>

namespace regolith::eos
{
  /// The ten Tillotson coefficients, SI units (PHYSICS_NOTES §1 table).
  struct TillotsonCoefficients
  {
    double rho0;  ///< reference density, kg/m^3
    double A;     ///< bulk modulus, Pa
    double B;     ///< nonlinear compression coefficient, Pa
    double a;     ///< dimensionless
    double b;     ///< dimensionless
    double alpha; ///< dimensionless
    double beta;  ///< dimensionless
    double E0;    ///< J/kg
    double Eiv;   ///< incipient vaporization energy, J/kg
    double Ecv;   ///< complete vaporization energy, J/kg
  };

  /**
   * Tillotson (1962) equation of state with all four regions
   * (PHYSICS_NOTES §1). With \f$\eta = \rho/\rho_0\f$, \f$\mu = \eta - 1\f$,
   * \f$z = 1/\eta - 1\f$, \f$\omega = 1 + E/(E_0\eta^2)\f$:
   * compressed/cold form \f$P_c = (a + b/\omega)\rho E + A\mu + B\mu^2\f$,
   * expanded/hot form \f$P_e = a\rho E + [b\rho E/\omega + A\mu e^{-\beta
   * z}]e^{-\alpha z^2}\f$; region 1 (\f$\eta \ge 1\f$) and region 2
   * (\f$\eta < 1, E \le E_{iv}\f$) use \f$P_c\f$, region 4 (\f$\eta < 1, E
   * \ge E_{cv}\f$) uses \f$P_e\f$, and the hybrid region 3 blends them
   * linearly in E. The sound speed is the true derivative
   * \f$c^2 = \partial_\rho P|_E + (P/\rho^2)\partial_E P|_\rho\f$ including
   * the blend term \f$(P_e - P_c)/(E_{cv} - E_{iv})\f$ in region 3.
   *
   * Treatments of the known defects (all documented in doc/materials.md):
   * omega held at 1/2 where it would fall below (the form is singular at
   * omega = 0); a sound-speed floor \f$c \ge f_c\sqrt{A/\rho_0}\f$; a linear
   * ramp of the cold terms \f$A\mu + B\mu^2\f$ of \f$P_c\f$ to zero between
   * \f$\eta_{cut}\f$ and \f$\eta_{zero}\f$ in the expanded regions 2–3
   * (tension cutoff; SWIFT ramps all of \f$P_c\f$, we keep its thermal
   * part); an optional pressure floor \f$P \ge P_{min}\f$.
   */
  class Tillotson : public TillotsonCoefficients
  {
  public:
    Tillotson();

    /// See EquationOfStateAdapter and positivity_wave_speed().
    static constexpr bool sound_speed_bounds_positivity = false;

    static std::string
    name()
    {
      return "Tillotson";
    }

    /// Names of the built-in parameter sets, separated by '|'.
    static std::string
    parameter_set_names();
    /// Coefficients of a named set; throws InputError if unknown.
    static TillotsonCoefficients
    parameter_set(const std::string &set_name);

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm, const std::string &path);

    /// Sets the coefficients and rebuilds the reference isentrope.
    void
    set_coefficients(const TillotsonCoefficients &c);

    /**
     * Pressure and its partial derivatives \f$\partial_\rho P|_E\f$,
     * \f$\partial_E P|_\rho\f$ (tension ramp and pressure floor included,
     * no sound-speed floor).
     */
    void
    pressure_and_derivatives(const double rho,
                             const double E,
                             double      &P,
                             double      &P_rho,
                             double      &P_E) const
    {
      pressure_and_derivatives(rho, E, P, P_rho, P_E, true);
    }

    /**
     * Width in eta below 1 over which the sound speed of the granular form
     * (Tension cutoff start = zero = 1) goes from the uncut one (the
     * compressed side's at eta = 1) to the cut one: the cold terms vanish
     * at eta < 1 at once, and without the blend c would jump (by the floor
     * factor 1/f_c) at the density of a resting aggregate, so that the
     * last bit of rho decides the wave speed of the whole surface (the
     * 1 vs 2 ranks difference of the impact runs, doc/materials.md).
     */
    static constexpr double granular_sound_speed_blend = 0.01;

    /// Region (1–4) of a state, for tests and diagnostics.
    unsigned int
    region(const double rho, const double E) const
    {
      if (rho >= rho0)
        return 1;
      return E <= Eiv ? 2 : (E >= Ecv ? 4 : 3);
    }

    template <typename Number>
    void
    evaluate(const Number &rho, const Number &e, Number &p, Number &c) const
    {
      if constexpr (std::is_same_v<Number, double>)
        evaluate_point(rho, e, p, c);
      else
        for (unsigned int v = 0; v < Number::size(); ++v)
          evaluate_point(rho[v], e[v], p[v], c[v]);
    }

    template <typename Number>
    Number
    internal_energy(const Number &rho, const Number &p) const
    {
      if constexpr (std::is_same_v<Number, double>)
        return internal_energy_point(rho, p);
      else
        {
          Number e;
          for (unsigned int v = 0; v < Number::size(); ++v)
            e[v] = internal_energy_point(rho[v], p[v]);
          return e;
        }
    }

    /// Constant-c_v temperature above the reference isentrope (rough; the
    /// material's thermal model replaces it with C_v(T)).
    double
    temperature(const double rho, const double e) const
    {
      return reference_temperature + (e - cold_energy(rho)) / specific_heat;
    }

    /// Energy on the reference isentrope through (rho0, E = 0), J/kg.
    double
    cold_energy(const double rho) const
    {
      return isentrope.energy(rho);
    }

    /**
     * The admissible states are those at or above 0 K of temperature():
     * \f$e \ge e_{iso}(\rho) - c_v T_{ref}\f$ in compression (the
     * reference isentrope, as for Mie–Grüneisen) and
     * \f$e \ge -c_v T_{ref}\f$ in expansion. Both pieces are convex in the
     * sense the positivity limiter needs (\f$\rho e_{min}\f$ convex: the
     * compression branch has \f$(\rho e_{iso})'' = c^2/\rho\f$; the pieces
     * meet with equal slope at \f$\rho_0\f$), unlike the singularity bound
     * \f$-E_0\eta^2/2\f$, whose \f$\rho e\f$ is concave and let the
     * mean of admissible states leave the set (issue 18).
     */
    double
    minimum_internal_energy(const double rho) const
    {
      return (rho > rho0 ? cold_energy(rho) : 0.) -
             specific_heat * reference_temperature;
    }

    double sound_speed_floor_fraction = 0.5;    ///< f_c, dimensionless
    double tension_cutoff_start       = 0.85;   ///< eta_cut; 0 disables
    double tension_cutoff_zero        = 0.80;   ///< eta_zero < eta_cut
    double minimum_pressure           = -1e300; ///< P_min, Pa
    double specific_heat              = 800.;   ///< J/(kg K), for temperature()
    double reference_temperature      = 300.;   ///< K at E = 0, rho = rho0

  private:
    /// With @p limited false: without the tension cutoff and the pressure
    /// floor (the form the granular sound speed is blended towards).
    void
    pressure_and_derivatives(const double rho,
                             const double E,
                             double      &P,
                             double      &P_rho,
                             double      &P_E,
                             bool         limited) const;

    void
    evaluate_point(const double rho, const double E, double &P, double &c) const
    {
      double P_rho, P_E;
      pressure_and_derivatives(rho, E, P, P_rho, P_E);
      const double c2_floor =
        sound_speed_floor_fraction * sound_speed_floor_fraction * A / rho0;
      double       c2  = P_rho + P / (rho * rho) * P_E;
      const double eta = rho / rho0;
      if (tension_cutoff_zero >= 1. && eta < 1. &&
          eta > 1. - granular_sound_speed_blend)
        {
          // Blend towards the uncut c^2, continuous at eta = 1.
          double       P_u, P_rho_u, P_E_u;
          const double s = (eta - (1. - granular_sound_speed_blend)) /
                           granular_sound_speed_blend;
          pressure_and_derivatives(rho, E, P_u, P_rho_u, P_E_u, false);
          const double c2_uncut = P_rho_u + P_u / (rho * rho) * P_E_u;
          c2                    = std::max(c2, c2_floor) +
               s * (std::max(c2_uncut, c2_floor) - std::max(c2, c2_floor));
        }
      c = std::sqrt(std::max(c2, c2_floor));
    }

    double
    internal_energy_point(const double rho, const double p) const;

    ReferenceIsentrope isentrope;
  };
} // namespace regolith::eos
