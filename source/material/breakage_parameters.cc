// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/material/breakage_parameters.h>

#include <sstream>

namespace regolith::material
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
    struct Entry
    {
      const char *name;
      const char *default_value;
      const char *documentation;
      double BreakageParameters::*member;
    };

    // Defaults: the paper's Table 2; the last five close the model
    // (PHYSICS_NOTES §3, doc/materials.md).
    const Entry entries[] = {
      {"k0",
       "800e9",
       "Table 2 k_0 in Pa, > 0; declared for completeness, "
       "not used by the closure (the solid EOS gives the bulk response).",
       &BreakageParameters::k0},
      {"g0",
       "500e9",
       "Table 2 g_0 = g of eq. (13) in Pa, > 0.",
       &BreakageParameters::g0},
      {"g0s",
       "0",
       "Table 2 g_0s, high-pressure shear modulus of eq. (13) in "
       "Pa, >= 0.",
       &BreakageParameters::g0s},
      {"zeta",
       "0.9",
       "Table 2 zeta, grading index of eqs. (9), (13), "
       "dimensionless, [0, 1) (the table's unit GPa is a slip).",
       &BreakageParameters::zeta},
      {"Ys0",
       "2e9",
       "Table 2 Y_s0, yield scale of eq. (11) in Pa, > 0.",
       &BreakageParameters::Ys0},
      {"m1",
       "10",
       "Table 2 m_1 of eq. (12), dimensionless, >= 0.",
       &BreakageParameters::m1},
      {"eps_vH",
       "0.4",
       "Table 2 eps_vH of eq. (12): solid volumetric strain "
       "of the transition to the high-pressure state, dimensionless, > 0.",
       &BreakageParameters::eps_vH},
      {"eps_vc",
       "0.004",
       "Table 2 eps_vc: inelastic strain at the onset of "
       "comminution, dimensionless, >= 0.",
       &BreakageParameters::eps_vc},
      {"My",
       "0",
       "Table 2 M_y of eq. (11), treated as dimensionless "
       "(Lundborg slope), >= 0.",
       &BreakageParameters::My},
      {"Myhi",
       "50",
       "Table 2 M_yhi of eq. (11), treated as dimensionless "
       "(x2 = Myhi P/Ys0), >= 0.",
       &BreakageParameters::Myhi},
      {"phi_b",
       "0.4",
       "Table 2 phi_b: critical-state porosity at B = 0, "
       "(phi_min, phi_max].",
       &BreakageParameters::phi_b},
      {"phi_min",
       "0.05",
       "Table 2 phi_min, densest granular packing (the granular cap is "
       "infinite there; pore collapse acts below), [0, phi_max).",
       &BreakageParameters::phi_min},
      {"phi_max",
       "0.41",
       "Table 2 phi_max, largest porosity, (phi_min, 1).",
       &BreakageParameters::phi_max},
      {"B0",
       "0",
       "Table 2 B_0, initial breakage, [0, b].",
       &BreakageParameters::B0},
      {"beta_B",
       "13",
       "Table 2 beta_B, breakage rate per unit inelastic "
       "strain, dimensionless, >= 0.",
       &BreakageParameters::beta_B},
      {"b",
       "0.99",
       "Table 2 b, breakage limit, (0, 1].",
       &BreakageParameters::b},
      {"m",
       "0.5",
       "Table 2 m, exponent of the cap and the critical-state "
       "line, dimensionless, > 0.",
       &BreakageParameters::m},
      {"Initial porosity",
       "0.4",
       "phi0, dimensionless, [phi_min, phi_max].",
       &BreakageParameters::initial_porosity},
      {"Friction coefficient",
       "0.6",
       "Granular friction mu_g added to M_y in "
       "eq. (11), dimensionless, >= 0 (closure).",
       &BreakageParameters::friction},
      {"Dilatancy bound",
       "0.5",
       "k_d: bulking rate -A_phi <= k_d Y/P_s, "
       "dimensionless, (0, 1] (closure; keeps dissipation >= 0).",
       &BreakageParameters::dilatancy_bound},
      {"Minimum shear modulus fraction",
       "1e-6",
       "Floor of G as a fraction "
       "of g0, dimensionless, (0, 1] (closure).",
       &BreakageParameters::minimum_shear_modulus},
      {"Pore collapse yield stress",
       "0.5e9",
       "Y_m of the hollow-sphere pore-collapse cap "
       "P = (2/3) Y_m ln(1/phi) (Carroll & Holt 1972) in Pa, > 0 (closure; "
       "phi < 1e-3 above 4.6 Y_m).",
       &BreakageParameters::pore_collapse_yield}};
  } // namespace


  void
  BreakageParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    for (const auto &entry : entries)
      prm.declare_entry(entry.name,
                        entry.default_value,
                        dealii::Patterns::Double(),
                        entry.documentation);
  }


  void
  BreakageParameters::parse_parameters(dealii::ParameterHandler &prm,
                                       const std::string        &path)
  {
    for (const auto &entry : entries)
      this->*entry.member = prm.get_double(entry.name);
    const auto where = [&](const std::string &name) {
      return path + "/" + name;
    };
    check_input(k0 > 0., where("k0"), "must be > 0 Pa");
    check_input(g0 > 0., where("g0"), "must be > 0 Pa");
    check_input(g0s >= 0., where("g0s"), "must be >= 0 Pa");
    check_input(zeta >= 0. && zeta < 1., where("zeta"), "must be in [0, 1)");
    check_input(Ys0 > 0., where("Ys0"), "must be > 0 Pa");
    check_input(m1 >= 0. && eps_vH > 0.,
                where("m1"),
                "m1 must be >= 0 and eps_vH > 0");
    check_input(eps_vc >= 0., where("eps_vc"), "must be >= 0");
    check_input(My >= 0. && Myhi >= 0.,
                where("My"),
                "My and Myhi must be >= 0");
    check_input(phi_min >= 0. && phi_min < phi_max && phi_max < 1.,
                where("phi_max"),
                "need 0 <= phi_min < phi_max < 1");
    check_input(phi_b > phi_min && phi_b <= phi_max,
                where("phi_b"),
                "must be in (phi_min, phi_max]");
    check_input(b > 0. && b <= 1., where("b"), "must be in (0, 1]");
    check_input(B0 >= 0. && B0 <= b, where("B0"), "must be in [0, b]");
    check_input(beta_B >= 0., where("beta_B"), "must be >= 0");
    check_input(m > 0., where("m"), "must be > 0");
    check_input(initial_porosity >= phi_min && initial_porosity <= phi_max,
                where("Initial porosity"),
                "must be in [phi_min, phi_max] = [" + format_number(phi_min) +
                  ", " + format_number(phi_max) + "] (got " +
                  format_number(initial_porosity) + ")");
    check_input(friction >= 0., where("Friction coefficient"), "must be >= 0");
    check_input(dilatancy_bound > 0. && dilatancy_bound <= 1.,
                where("Dilatancy bound"),
                "must be in (0, 1]");
    check_input(minimum_shear_modulus > 0. && minimum_shear_modulus <= 1.,
                where("Minimum shear modulus fraction"),
                "must be in (0, 1]");
    check_input(pore_collapse_yield > 0.,
                where("Pore collapse yield stress"),
                "must be > 0 Pa");
  }
} // namespace regolith::material
