// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// A P-alpha compaction wave in the DG solver (PHYSICS_NOTES §4 and §8; the
// test set of Jutzi, Benz & Michel 2008, sec. 5.1): porous aluminium
// (Tillotson "aluminum", Melosh 1989, rho_s0 = 2700 kg/m^3; alpha0 =
// 1.275, P_e = 0.08 GPa, P_s = 0.7 GPa, n = 2; no strength) driven at
// 100 m/s, so that it compacts only part of the way (alpha2 = 1.14; at
// Jutzi's 458 m/s it compacts fully and the crush curve is not tested).
// The material moves at -100 m/s onto a reflecting wall at x = 0, 1D,
// degree 1, 400 cells on [0, 0.6] m, t = 100 us. Two waves run into it: the
// elastic precursor at fixed alpha0 to P_e, and the compaction shock to rest
// with alpha2 = alpha_cr(p2) on the crush curve.
//
// The exact states come from the same EOS (P = P_s(alpha rho, e)/alpha,
// Carroll & Holt 1972) by the Rankine-Hugoniot conditions: the precursor
// from rest to P_e at alpha0, then the compaction shock from there to the
// piston speed with alpha2 = alpha_cr(p2) (PHYSICS_NOTES §8, a nested
// bisection in p2 and rho2). Checks, within 2 %: the compacted plateau
// (mean pressure, bulk density, porosity over its middle; velocity to 2 %
// of the piston speed), the precursor's pressure, and both fronts (where
// the pressure crosses the mean of its two sides); the porosity never above
// phi0 and within 1e-5 of it ahead of the compaction front; mass and total
// energy kept to the flux through the open end and 1e-9.
#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include "multimaterial_common.h"

namespace
{
  const char *const aluminium_eos = R"(      set Model = Tillotson
      subsection Tillotson
        set Reference density = 2700
        set A   = 75.2e9
        set B   = 65e9
        set a   = 0.5
        set b   = 1.63
        set E0  = 5e6
        set Eiv = 2.7e6
        set Ecv = 14.1e6
      end
)";

  constexpr double alpha0 = 1.275, P_e = 0.08e9, P_s = 0.7e9, exponent = 2.,
                   rho_s0 = 2700., u_piston = 100., t = 1e-4;

  /// @p x with all its digits (so that the run starts at exactly phi0 and
  /// rho_s0/alpha0).
  std::string
  exact_text(const double x)
  {
    char text[32];
    std::snprintf(text, sizeof(text), "%.17g", x);
    return text;
  }

  std::string
  prm_text()
  {
    return R"(set Dimension = 1
subsection Geometry
  set Global refinements = 0
  subsection Box
    set Lower corner = 0
    set Upper corner = 0.6
    set Subdivisions = 400
  end
end
subsection Boundary conditions
  set Types = 0: reflective wall, 1: outflow
end
subsection Discretization
  set Polynomial degree = 1
  set Numerical flux    = local Lax-Friedrichs
end
subsection Shock capturing
  set Indicator blending = true
  set Positivity limiter = true
end
subsection Time stepping
  set Scheme         = SSP RK3
  set Courant number = 0.3
  set End time       = 1e-4
end
subsection Output
  set Output directory = out
  set Screen output    = quiet
  set Write fields     = false
  subsection Line probe
    set Number of points = 1201
    set Start point      = 0
    set End point        = 0.6
  end
end
subsection Multi-material
  set Number of materials = 1
  subsection Material 1
    set Name   = aluminium
    set Region = 1
    subsection Equation of state
)" + std::string(aluminium_eos) +
           R"(    end
    subsection Constitutive model
      set Model = P-alpha
      subsection P-alpha
        set Initial porosity         = )" +
           exact_text(1. - 1. / alpha0) + R"(
        set Elastic limit pressure   = 0.08e9
        set Full compaction pressure = 0.7e9
        set Crush curve exponent     = 2
      end
    end
    subsection Initial state
      set Density  = )" +
           exact_text(rho_s0 / alpha0) + R"(
      set Velocity = -100
      set Pressure = 0
    end
  end
end
)";
  }

  /// Root of the increasing function f in [lo, hi] by bisection.
  double
  bisect(const std::function<double(double)> &f, double lo, double hi)
  {
    for (unsigned int it = 0; it < 200; ++it)
      {
        const double mid        = 0.5 * (lo + hi);
        (f(mid) > 0. ? hi : lo) = mid;
      }
    return 0.5 * (lo + hi);
  }

  double
  crush_curve(const double p)
  {
    if (p >= P_s)
      return 1.;
    return 1. + (alpha0 - 1.) *
                  std::pow((P_s - std::max(p, P_e)) / (P_s - P_e), exponent);
  }

  /// A state behind a shock, in the frame of the material ahead at rest.
  struct Shocked
  {
    double rho, p, e, u, speed, alpha;
  };

  /// The shock from (rho0, p0, e0, u0) to pressure p at distension alpha:
  /// the density on the Hugoniot p = P_s(alpha rho, e)/alpha, e = e0 + (p0
  /// + p)(1/rho0 - 1/rho)/2, then u and the shock speed.
  Shocked
  shock(const regolith::eos::EquationOfState &eos,
        const double                          rho0,
        const double                          p0,
        const double                          e0,
        const double                          u0,
        const double                          p,
        const double                          alpha)
  {
    Shocked s;
    s.p     = p;
    s.alpha = alpha;
    s.rho   = bisect(
      [&](const double rho) {
        const double e = e0 + 0.5 * (p0 + p) * (1. / rho0 - 1. / rho);
        return eos.pressure(alpha * rho, e) / alpha - p;
      },
      rho0,
      3. * rho0);
    s.e             = e0 + 0.5 * (p0 + p) * (1. / rho0 - 1. / s.rho);
    const double dv = 1. / rho0 - 1. / s.rho;
    s.u             = u0 + std::sqrt((p - p0) * dv);
    s.speed         = u0 + std::sqrt((p - p0) / dv) / rho0;
    return s;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const auto eos = multimaterial_test::make_eos(aluminium_eos);

  // Rest: the bulk density rho_s0/alpha0 at p = 0.
  const double rho0 = rho_s0 / alpha0;
  const double e0   = eos->internal_energy(alpha0 * rho0, 0.);
  // The precursor: to P_e at alpha0.
  const Shocked s1 = shock(*eos, rho0, 0., e0, 0., P_e, alpha0);
  // The compaction shock: p2 such that u2 is the piston speed.
  const double p2 = bisect(
    [&](const double p) {
      return shock(*eos, s1.rho, s1.p, s1.e, s1.u, p, crush_curve(p)).u -
             u_piston;
    },
    P_e * (1. + 1e-9),
    20. * P_s);
  const Shocked s2 = shock(*eos, s1.rho, s1.p, s1.e, s1.u, p2, crush_curve(p2));

  std::string  log;
  const int    status       = multimaterial_test::run(prm_text(), &log);
  const auto   probe        = multimaterial_test::last_line_probe();
  const double x_precursor  = (s1.speed - u_piston) * t,
               x_compaction = (s2.speed - u_piston) * t;
  const auto mean           = [&](const std::string &name, double a, double b) {
    double       sum = 0.;
    unsigned int n   = 0;
    for (std::size_t i = 0; i < probe.rows.size(); ++i)
      if (probe.get("x", i) > a && probe.get("x", i) < b)
        sum += probe.get(name, i), ++n;
    return sum / n;
  };
  // The middle of each plateau (10 cells from the wall and the fronts).
  const double gap   = 10. * 0.6 / 400;
  const double p_2   = mean("pressure", gap, x_compaction - gap),
               rho_2 = mean("density", gap, x_compaction - gap),
               u_2   = mean("velocity_x", gap, x_compaction - gap),
               phi_2 = mean("porosity_aluminium", gap, x_compaction - gap),
               p_1   = mean("pressure",
                          x_compaction + 0.25 * (x_precursor - x_compaction),
                          x_precursor - 0.25 * (x_precursor - x_compaction));
  // Fronts: last crossing of the mean pressure of each wave's two sides;
  // the porosity ahead of the compaction front.
  const auto front = [&](const double level) {
    double at = 0.;
    for (std::size_t i = 1; i < probe.rows.size(); ++i)
      if ((probe.get("pressure", i - 1) - level) *
            (probe.get("pressure", i) - level) <=
          0.)
        at = probe.get("x", i);
    return at;
  };
  const double precursor_at  = front(0.5 * P_e);
  const double compaction_at = front(0.5 * (P_e + p2));
  // The porosity never rises above phi0; ahead of the compaction front it
  // stays within 1e-5 of phi0 (the precursor's overshoot above P_e
  // compacts it by (dalpha/dP) dp there, 5e-7 measured).
  double phi_ahead = 0., phi_rise = 0.;
  for (std::size_t i = 0; i < probe.rows.size(); ++i)
    {
      const double dphi =
        probe.get("porosity_aluminium", i) - (1. - 1. / alpha0);
      phi_rise = std::max(phi_rise, dphi);
      if (probe.get("x", i) > x_compaction + gap)
        phi_ahead = std::max(phi_ahead, std::abs(dphi));
    }
  // Through the open end (undisturbed): mass flux rho0 u; energy flux
  // (rho E + p) u with p = 0, rho E = rho0 (e0 + u^2/2).
  const auto        stats = multimaterial_test::read_csv("out/statistics.csv");
  const std::size_t last  = stats.rows.size() - 1;
  const double      mass_error =
    (stats.get("mass", last) - stats.get("mass", 0) - rho0 * u_piston * t) /
    stats.get("mass", 0);
  const double energy_error =
    (stats.get("energy", last) - stats.get("energy", 0) -
     rho0 * (e0 + 0.5 * u_piston * u_piston) * u_piston * t) /
    stats.get("energy", 0);

  const auto near = [](const double a, const double b, const double tol) {
    return std::abs(a / b - 1.) < tol;
  };
  std::printf("exit status %d\n", status);
  std::printf("partial compaction: 1 < alpha2 < alpha0: %s\n",
              s2.alpha > 1.05 && s2.alpha < alpha0 - 0.05 ? "yes" : "no");
  std::printf("compacted plateau within 2 %%: p %s, rho %s, phi %s, u %s\n",
              near(p_2, s2.p, 0.02) ? "yes" : "no",
              near(rho_2, s2.rho, 0.02) ? "yes" : "no",
              near(phi_2, 1. - 1. / s2.alpha, 0.02) ? "yes" : "no",
              std::abs(u_2) < 0.02 * u_piston ? "yes" : "no");
  std::printf("precursor pressure P_e within 2 %%: %s\n",
              near(p_1, P_e, 0.02) ? "yes" : "no");
  std::printf("fronts within 2 %%: precursor %s, compaction %s\n",
              near(precursor_at, x_precursor, 0.02) ? "yes" : "no",
              near(compaction_at, x_compaction, 0.02) ? "yes" : "no");
  std::printf("porosity never above phi0 (1e-12): %s; ahead of the "
              "compaction front within 1e-5 of phi0: %s\n",
              phi_rise < 1e-12 ? "yes" : "no",
              phi_ahead < 1e-5 ? "yes" : "no");
  std::printf("mass and energy kept to the inflow and 1e-9: %s\n",
              std::abs(mass_error) < 1e-9 && std::abs(energy_error) < 1e-9 ?
                "yes" :
                "no");
  if (std::getenv("MULTIMATERIAL_VALUES"))
    std::printf(
      "exact: rho1 %.6g p1 %.6g u1 %.6g D1 %.6g; p2 %.6g rho2 "
      "%.6g alpha2 %.6g phi2 %.6g D2 %.6g\nDG: p2 %.6g rho2 %.6g "
      "phi2 %.6g u2 %.4g p1 %.6g; precursor at %.5g (%.5g), "
      "compaction at %.5g (%.5g); |phi - phi0| ahead %.3g, rise %.3g; mass, "
      "energy errors %.3g %.3g\n%s\n",
      s1.rho,
      s1.p,
      s1.u,
      s1.speed,
      s2.p,
      s2.rho,
      s2.alpha,
      1. - 1. / s2.alpha,
      s2.speed,
      p_2,
      rho_2,
      phi_2,
      u_2,
      p_1,
      precursor_at,
      x_precursor,
      compaction_at,
      x_compaction,
      phi_ahead,
      phi_rise,
      mass_error,
      energy_error,
      log.c_str());
}
