// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/eos/coefficient_entry.h>
#include <regolith/eos/tillotson.h>

#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace regolith::eos
{
  namespace
  {
    /// A number in error messages, 6 significant digits.
    std::string
    format_number(const double v)
    {
      std::ostringstream s;
      s << v;
      return s.str();
    }
  } // namespace

  namespace
  {
    /// PHYSICS_NOTES §1 table, SI. CI/CM: paper Table 1 with basalt E0, Eiv,
    /// Ecv (not given in the paper; an assumption, see doc/materials.md).
    const std::map<std::string, TillotsonCoefficients> &
    sets()
    {
      static const std::map<std::string, TillotsonCoefficients> s = {
        {"CI/CM chondrite",
         {2500., 24.2e9, 60.e9, 0.5, 0.47, 5., 5., 487.e6, 4.72e6, 18.2e6}},
        {"basalt",
         {2700., 26.7e9, 26.7e9, 0.5, 1.5, 5., 5., 487.e6, 4.72e6, 18.2e6}},
        {"granite",
         {2680., 18.e9, 18.e9, 0.5, 1.3, 5., 5., 16.e6, 3.5e6, 18.e6}},
        {"iron",
         {7800., 128.e9, 105.e9, 0.5, 1.5, 5., 5., 9.5e6, 2.4e6, 8.67e6}},
        {"water",
         {998., 2.18e9, 13.25e9, 0.7, 0.15, 10., 5., 7.e6, 0.419e6, 2.69e6}}};
      return s;
    }

    /// Entry name, unit, member pointer of each coefficient.
    struct CoefficientInfo
    {
      const char *entry;
      const char *unit;
      double TillotsonCoefficients::*member;
    };
    const CoefficientInfo coefficient_info[] = {
      {"Reference density", "kg/m^3, > 0", &TillotsonCoefficients::rho0},
      {"A", "Pa, > 0", &TillotsonCoefficients::A},
      {"B", "Pa, >= 0", &TillotsonCoefficients::B},
      {"a", "dimensionless, >= 0", &TillotsonCoefficients::a},
      {"b", "dimensionless, >= 0", &TillotsonCoefficients::b},
      {"alpha", "dimensionless, >= 0", &TillotsonCoefficients::alpha},
      {"beta", "dimensionless, >= 0", &TillotsonCoefficients::beta},
      {"E0", "J/kg, > 0", &TillotsonCoefficients::E0},
      {"Eiv", "J/kg, 0 < Eiv < Ecv", &TillotsonCoefficients::Eiv},
      {"Ecv", "J/kg, > Eiv", &TillotsonCoefficients::Ecv}};
  } // namespace


  Tillotson::Tillotson()
  {
    set_coefficients(sets().at("CI/CM chondrite"));
  }


  std::string
  Tillotson::parameter_set_names()
  {
    std::string names;
    for (const auto &s : sets())
      names += (names.empty() ? "" : "|") + s.first;
    return names;
  }


  TillotsonCoefficients
  Tillotson::parameter_set(const std::string &set_name)
  {
    const auto it = sets().find(set_name);
    if (it == sets().end())
      throw InputError("unknown Tillotson parameter set '" + set_name + "'");
    return it->second;
  }


  void
  Tillotson::set_coefficients(const TillotsonCoefficients &c)
  {
    static_cast<TillotsonCoefficients &>(*this) = c;
    isentrope.initialize(
      [this](const double rho, const double E) {
        double P, P_rho, P_E;
        pressure_and_derivatives(rho, E, P, P_rho, P_E);
        return P;
      },
      rho0);
  }


  void
  Tillotson::pressure_and_derivatives(const double rho,
                                      const double E,
                                      double      &P,
                                      double      &P_rho,
                                      double      &P_E,
                                      const bool   limited) const
  {
    const double eta = rho / rho0;
    const double mu  = eta - 1.;
    // omega >= 1/2 keeps the form regular (it is singular at omega = 0);
    // below, omega is held at 1/2, so that every state above the minimum
    // internal energy (-c_v T_ref in expansion) has a finite pressure.
    const double omega_raw = 1. + E / (E0 * eta * eta);
    const bool   clamped   = omega_raw < 0.5;
    const double omega     = clamped ? 0.5 : omega_raw;
    // d omega/dE = 1/(E0 eta^2), d omega/d rho = -2 (omega - 1)/rho (0 if
    // clamped), folded into the derivatives below.
    const double d_omega = clamped ? 0. : 1.;

    // Compressed/cold form and its derivatives (PHYSICS_NOTES §1).
    double Pc = (a + b / omega) * rho * E + A * mu + B * mu * mu;
    double Pc_E =
      rho * (a + b / omega - d_omega * b * (omega - 1.) / (omega * omega));
    double Pc_rho = (a + b / omega) * E +
                    d_omega * 2. * b * E * (omega - 1.) / (omega * omega) +
                    (A + 2. * B * mu) / rho0;

    // Tension cutoff: ramp the cold terms A mu + B mu^2 of Pc (used in
    // regions 2, 3) linearly to 0 between eta_cut and eta_zero; the
    // thermal part (a + b/omega) rho E is kept.
    if (limited && tension_cutoff_start > 0. && eta < tension_cutoff_start)
      {
        const double width = tension_cutoff_start - tension_cutoff_zero;
        const bool   zero  = eta <= tension_cutoff_zero;
        const double r     = zero ? 0. : (eta - tension_cutoff_zero) / width;
        const double dr    = zero ? 0. : 1. / (rho0 * width);
        const double cold  = A * mu + B * mu * mu;
        Pc += (r - 1.) * cold;
        Pc_rho += (r - 1.) * (A + 2. * B * mu) / rho0 + cold * dr;
      }

    if (eta >= 1. || E <= Eiv)
      {
        P     = Pc;
        P_rho = Pc_rho;
        P_E   = Pc_E;
      }
    else
      {
        // Expanded/hot form.
        const double z  = 1. / eta - 1.;
        const double X  = std::exp(-alpha * z * z);
        const double Y  = std::exp(-beta * z);
        const double Pe = a * rho * E + (b * rho * E / omega + A * mu * Y) * X;
        const double Pe_E =
          a * rho +
          X * b * rho * (1. / omega - d_omega * (omega - 1.) / (omega * omega));
        const double Pe_rho =
          a * E +
          X * (b * E *
                 (1. / omega + d_omega * 2. * (omega - 1.) / (omega * omega)) +
               A * Y * (1. / rho0 + mu * beta / (eta * rho))) +
          (b * rho * E / omega + A * mu * Y) * X * 2. * alpha * z / (eta * rho);
        if (E >= Ecv)
          {
            P     = Pe;
            P_rho = Pe_rho;
            P_E   = Pe_E;
          }
        else
          {
            // Hybrid: linear blend in E, true derivative incl. dw/dE.
            const double w = (E - Eiv) / (Ecv - Eiv);
            P              = w * Pe + (1. - w) * Pc;
            P_rho          = w * Pe_rho + (1. - w) * Pc_rho;
            P_E = w * Pe_E + (1. - w) * Pc_E + (Pe - Pc) / (Ecv - Eiv);
          }
      }

    if (limited && P < minimum_pressure)
      {
        P     = minimum_pressure;
        P_rho = 0.;
        P_E   = 0.;
      }
  }


  double
  Tillotson::internal_energy_point(const double rho, const double p) const
  {
    // Bracketed secant/bisection (Illinois); P is continuous in E.
    const auto f = [&](const double E) {
      double P, P_rho, P_E;
      pressure_and_derivatives(rho, E, P, P_rho, P_E);
      return P - p;
    };
    double lo = 0.999 * minimum_internal_energy(rho), hi = std::max(1e3, Ecv);
    double f_lo = f(lo), f_hi = f(hi);
    for (unsigned int k = 0; k < 200 && f_hi < 0.; ++k)
      {
        lo   = hi;
        f_lo = f_hi;
        hi *= 2.;
        f_hi = f(hi);
      }
    if (f_lo > 0. || f_hi < 0.)
      return std::numeric_limits<double>::quiet_NaN();
    int side = 0;
    for (unsigned int k = 0; k < 200; ++k)
      {
        const double E  = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        const double fE = f(E);
        if (std::abs(fE) <= 1e-13 * (std::abs(p) + A) ||
            hi - lo < 1e-14 * std::abs(hi))
          return E;
        if ((fE > 0.) == (f_hi > 0.))
          {
            hi   = E;
            f_hi = fE;
            if (side == -1)
              f_lo *= 0.5;
            side = -1;
          }
        else
          {
            lo   = E;
            f_lo = fE;
            if (side == +1)
              f_hi *= 0.5;
            side = +1;
          }
      }
    return 0.5 * (lo + hi);
  }


  void
  Tillotson::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Parameter set",
                      "CI/CM chondrite",
                      dealii::Patterns::Selection(parameter_set_names()),
                      "Named coefficient set (PHYSICS_NOTES §1). CI/CM "
                      "chondrite is the paper's Table 1 with the basalt E0, "
                      "Eiv, Ecv (487, 4.72, 18.2 MJ/kg), which the paper does "
                      "not give. Each coefficient below may override it.");
    for (const auto &info : coefficient_info)
      declare_coefficient_entry(prm, info.entry, info.unit);
    prm.declare_entry("Sound speed floor fraction",
                      "0.5",
                      dealii::Patterns::Double(0., 1.),
                      "f_c in c >= f_c sqrt(A/rho0), dimensionless, [0, 1] "
                      "(0.5 as in sphlatch; 1 as in SWIFT; 0 disables).");
    prm.declare_entry("Tension cutoff start",
                      "0.85",
                      dealii::Patterns::Double(0., 1.),
                      "eta_cut = rho/rho0 below which the cold pressure in "
                      "the expanded regions is ramped linearly to zero, "
                      "dimensionless, [0, 1]; 0 disables the cutoff. Start = "
                      "zero = 1: no tensile cold pressure at all, the model "
                      "for a granular aggregate (with Minimum pressure = 0): "
                      "expanded states keep their thermal pressure.");
    prm.declare_entry("Tension cutoff zero",
                      "0.8",
                      dealii::Patterns::Double(0., 1.),
                      "eta_zero < eta_cut at which the ramped cold pressure "
                      "reaches zero, dimensionless, [0, eta_cut), or 1 with "
                      "eta_cut = 1.");
    prm.declare_entry("Minimum pressure",
                      "-1e300",
                      dealii::Patterns::Double(),
                      "Pressure floor P_min in Pa (e.g. minus the spall "
                      "strength, or 0 for granular material); -1e300 "
                      "disables.");
    prm.declare_entry("Specific heat",
                      "800",
                      dealii::Patterns::Double(0.),
                      "Constant c_v in J/(kg K), > 0, used only by the EOS's "
                      "own rough temperature; materials use the thermal "
                      "model instead.");
  }


  void
  Tillotson::parse_parameters(dealii::ParameterHandler &prm,
                              const std::string        &path)
  {
    TillotsonCoefficients c = parameter_set(prm.get("Parameter set"));
    for (const auto &info : coefficient_info)
      c.*info.member =
        get_coefficient_entry(prm, info.entry, path, c.*info.member);
    check_input(c.rho0 > 0., path + "/Reference density", "must be > 0 kg/m^3");
    check_input(c.A > 0., path + "/A", "must be > 0 Pa");
    check_input(c.B >= 0., path + "/B", "must be >= 0 Pa");
    check_input(c.a >= 0., path + "/a", "must be >= 0");
    check_input(c.b >= 0., path + "/b", "must be >= 0");
    check_input(c.alpha >= 0., path + "/alpha", "must be >= 0");
    check_input(c.beta >= 0., path + "/beta", "must be >= 0");
    check_input(c.E0 > 0., path + "/E0", "must be > 0 J/kg");
    check_input(c.Eiv > 0., path + "/Eiv", "must be > 0 J/kg");
    check_input(c.Eiv < c.Ecv,
                path + "/Eiv",
                "must be < Ecv (got Eiv = " + format_number(c.Eiv) +
                  ", Ecv = " + format_number(c.Ecv) + " J/kg)");
    sound_speed_floor_fraction = prm.get_double("Sound speed floor fraction");
    tension_cutoff_start       = prm.get_double("Tension cutoff start");
    tension_cutoff_zero        = prm.get_double("Tension cutoff zero");
    minimum_pressure           = prm.get_double("Minimum pressure");
    specific_heat              = prm.get_double("Specific heat");
    check_input(tension_cutoff_start == 0. ||
                  tension_cutoff_zero < tension_cutoff_start ||
                  (tension_cutoff_zero == 1. && tension_cutoff_start == 1.),
                path + "/Tension cutoff zero",
                "must be < Tension cutoff start, or both 1 (no tensile cold "
                "pressure at all)");
    check_input(specific_heat > 0., path + "/Specific heat", "must be > 0");
    set_coefficients(c);
  }
} // namespace regolith::eos
