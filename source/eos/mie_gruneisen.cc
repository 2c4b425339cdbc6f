// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/eos/coefficient_entry.h>
#include <regolith/eos/mie_gruneisen.h>

#include <map>

namespace regolith::eos
{
  namespace
  {
    /// Steinberg (1996) values as commonly quoted (PHYSICS_NOTES §2, [A]).
    const std::map<std::string, MieGruneisenCoefficients> &
    sets()
    {
      static const std::map<std::string, MieGruneisenCoefficients> s = {
        {"steel 4340", {7830., 4578., 1.33, 1.67}},
        {"steel 304", {7900., 4570., 1.49, 2.17}}};
      return s;
    }
  } // namespace


  MieGruneisen::MieGruneisen()
  {
    set_coefficients(sets().at("steel 4340"));
  }


  std::string
  MieGruneisen::parameter_set_names()
  {
    std::string names;
    for (const auto &s : sets())
      names += (names.empty() ? "" : "|") + s.first;
    return names;
  }


  MieGruneisenCoefficients
  MieGruneisen::parameter_set(const std::string &set_name)
  {
    const auto it = sets().find(set_name);
    if (it == sets().end())
      throw InputError("unknown Mie-Gruneisen parameter set '" + set_name +
                       "'");
    return it->second;
  }


  void
  MieGruneisen::set_coefficients(const MieGruneisenCoefficients &c)
  {
    static_cast<MieGruneisenCoefficients &>(*this) = c;
    isentrope.initialize(
      [this](const double rho, const double e) {
        double P, P_rho, P_e;
        pressure_and_derivatives(rho, e, P, P_rho, P_e);
        return P;
      },
      rho0,
      0.,
      0.5,
      // To 1 - s eta = 0.1 short of the Hugoniot's singularity; a weak
      // slope (s < 1.08, e.g. a linear Us = c0 material) has it beyond
      // 6 rho0.
      s > 1.08 ? 1. / (1. - 0.9 / s) : 6.);
  }


  void
  MieGruneisen::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Parameter set",
                      "steel 4340",
                      dealii::Patterns::Selection(parameter_set_names()),
                      "Named coefficient set (Steinberg 1996 as quoted in "
                      "PHYSICS_NOTES §2); each coefficient below may "
                      "override it.");
    declare_coefficient_entry(prm, "Reference density", "kg/m^3, > 0");
    declare_coefficient_entry(prm, "Bulk sound speed", "c0 in m/s, > 0");
    declare_coefficient_entry(prm, "Hugoniot slope", "s, dimensionless, > 0");
    declare_coefficient_entry(prm,
                              "Gruneisen parameter",
                              "Gamma0, dimensionless, > 0");
    prm.declare_entry("Specific heat",
                      "449",
                      dealii::Patterns::Double(0.),
                      "Constant c_v in J/(kg K), > 0, for the EOS's own "
                      "temperature (iron: 449).");
    prm.declare_entry("Tension cutoff start",
                      "0.85",
                      dealii::Patterns::Double(0., 1.),
                      "eta_cut = rho/rho0 below which the reference curve's "
                      "tension is ramped linearly to zero, dimensionless, "
                      "[0, 1]; 0 disables the cutoff; start = zero = 1: no "
                      "tension at all (a fluid-like free surface).");
    prm.declare_entry("Tension cutoff zero",
                      "0.8",
                      dealii::Patterns::Double(0., 1.),
                      "eta_zero < eta_cut at which the ramped tension "
                      "reaches zero, dimensionless, or 1 with eta_cut = 1.");
    prm.declare_entry("Minimum pressure",
                      "-1e300",
                      dealii::Patterns::Double(),
                      "Pressure floor P_min in Pa (minus the spall "
                      "strength); -1e300 disables.");
  }


  void
  MieGruneisen::parse_parameters(dealii::ParameterHandler &prm,
                                 const std::string        &path)
  {
    MieGruneisenCoefficients c = parameter_set(prm.get("Parameter set"));
    c.rho0 = get_coefficient_entry(prm, "Reference density", path, c.rho0);
    c.c0   = get_coefficient_entry(prm, "Bulk sound speed", path, c.c0);
    c.s    = get_coefficient_entry(prm, "Hugoniot slope", path, c.s);
    c.gamma0 =
      get_coefficient_entry(prm, "Gruneisen parameter", path, c.gamma0);
    check_input(c.rho0 > 0., path + "/Reference density", "must be > 0 kg/m^3");
    check_input(c.c0 > 0., path + "/Bulk sound speed", "must be > 0 m/s");
    check_input(c.s > 0., path + "/Hugoniot slope", "must be > 0");
    check_input(c.gamma0 > 0., path + "/Gruneisen parameter", "must be > 0");
    specific_heat = prm.get_double("Specific heat");
    check_input(specific_heat > 0., path + "/Specific heat", "must be > 0");
    tension_cutoff_start = prm.get_double("Tension cutoff start");
    tension_cutoff_zero  = prm.get_double("Tension cutoff zero");
    minimum_pressure     = prm.get_double("Minimum pressure");
    check_input(tension_cutoff_start == 0. ||
                  tension_cutoff_zero < tension_cutoff_start ||
                  (tension_cutoff_zero == 1. && tension_cutoff_start == 1.),
                path + "/Tension cutoff zero",
                "must be < Tension cutoff start, or both 1 (no tension)");
    set_coefficients(c);
  }
} // namespace regolith::eos
