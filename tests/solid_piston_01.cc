// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Elastic-plastic piston (PHYSICS_NOTES §8; Udaykumar et al. 2003,
// ExactPack ep_piston): aluminium (Mie-Gruneisen rho0 = 2790 kg/m^3,
// c0 = 5330 m/s, s = 1.34, Gamma0 = 2; von Mises G = 28.6 GPa, Y = 0.26 GPa)
// driven at 100 m/s. Here the material moves at -100 m/s onto a reflecting
// wall at x = 0 (the piston's frame), 1D, degree 1, 400 cells on [0, 1] m,
// t = 100 us. Two waves run into it: the elastic precursor to the Hugoniot
// elastic limit, and the plastic shock to rest.
//
// The exact states are computed here from the same EOS and the same
// neo-Hookean deviator G dev(B'e) (B'e = diag(l^4/3, l^-2/3, l^-2/3) in
// uniaxial strain l = rho0/rho, returned to the yield surface behind the
// plastic wave), by the Rankine-Hugoniot conditions in the piston's frame
// with the stored energy part of e. They agree with PHYSICS_NOTES §8's
// infinitesimal-hyperelastic numbers (elastic wave 6518.34 m/s, p_y =
// 0.365501 GPa, plastic wave 5505.60 m/s, p2 = 1.445539 GPa, rho2 =
// 2839.227, hypoelastic u_y = 29.572 m/s) within 0.1 %, printed below.
// Also run on 200 cells: the errors of p2 and of both fronts shrink.
// Checks: the DG plateaus (mean pressure, density, velocity over the middle
// of each) within 1 % of the exact states (u to 1 % of the piston speed),
// and both fronts (where u crosses the mean of its two sides) within 1 %
// of their exact positions; mass and total energy (kinetic + internal +
// stored elastic) kept to the flux through the open end and 1e-9; and the
// energy balance of statistics.csv: its kinetic and stored elastic energy
// within 1 % and 3 % of the exact profile's (the stored energy is
// quadratic in the deviator, whose precursor sits 0.5 % below Y; measured
// 2026-12-21: kinetic -0.7 %, stored -2.4 %).
#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include "multimaterial_common.h"
#include "solid_common.h"

namespace
{
  const char *const aluminium_eos = R"(      set Model = Mie-Gruneisen
      subsection Mie-Gruneisen
        set Reference density   = 2790
        set Bulk sound speed    = 5330
        set Hugoniot slope      = 1.34
        set Gruneisen parameter = 2
      end
)";

  std::string
  prm_text(const unsigned int cells)
  {
    return R"(set Dimension = 1
subsection Geometry
  set Global refinements = 0
  subsection Box
    set Lower corner = 0
    set Upper corner = 1
    set Subdivisions = )" +
           std::to_string(cells) + R"(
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
  set Report           = conservation
  subsection Line probe
    set Number of points = 2001
    set Start point      = 0
    set End point        = 1
  end
end
subsection Multi-material
  set Number of materials = 1
  subsection Material 1
    set Name   = aluminium
    set Region = 1
    subsection Equation of state
)" + aluminium_eos +
           R"(    end
    subsection Constitutive model
      set Model = von Mises
      subsection Von Mises
        set Shear modulus  = 28.6e9
        set Yield strength = 0.26e9
      end
    end
    subsection Initial state
      set Density  = 2790
      set Velocity = -100
      set Pressure = 0
    end
  end
end
)";
  }



  /// What the DG run on @p cells cells gives.
  struct Measured
  {
    int         status;
    double      p2, rho2, u2, p_y, u_y, elastic_at, plastic_at;
    std::string log;
  };

  Measured
  measure(const unsigned int       cells,
          const solid_test::Exact &x,
          const double             u_piston,
          const double             t)
  {
    Measured r;
    r.status         = multimaterial_test::run(prm_text(cells), &r.log);
    const auto probe = multimaterial_test::last_line_probe();
    // In the wall's frame: fronts at (D - u_piston) t, velocities u - u_p.
    const double x_elastic = (x.elastic_speed - u_piston) * t;
    const double x_plastic = (x.plastic_speed - u_piston) * t;
    const auto   mean      = [&](const std::string &name, double a, double b) {
      double       sum = 0.;
      unsigned int n   = 0;
      for (std::size_t i = 0; i < probe.rows.size(); ++i)
        if (probe.get("x", i) > a && probe.get("x", i) < b)
          sum += probe.get(name, i), ++n;
      return sum / n;
    };
    // The middle of each plateau (10 cells of the finer mesh from the
    // fronts; the precursor's middle half).
    const double gap = 10. / 400, mid = 0.5 * (x_plastic + x_elastic),
                 half = 0.25 * (x_elastic - x_plastic);
    r.p2              = mean("pressure", gap, x_plastic - gap);
    r.rho2            = mean("density", gap, x_plastic - gap);
    r.u2              = mean("velocity_x", gap, x_plastic - gap);
    r.p_y             = mean("pressure", mid - half, mid + half);
    r.u_y             = mean("velocity_x", mid - half, mid + half);
    // Fronts: last crossing of the mean velocity of each wave's two sides.
    const auto front = [&](const double level) {
      double at = 0.;
      for (std::size_t i = 1; i < probe.rows.size(); ++i)
        if ((probe.get("velocity_x", i - 1) - level) *
              (probe.get("velocity_x", i) - level) <=
            0.)
          at = probe.get("x", i);
      return at;
    };
    r.elastic_at = front(0.5 * (-u_piston + x.u_y - u_piston));
    r.plastic_at = front(0.5 * (x.u_y - u_piston));
    return r;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const auto              eos = multimaterial_test::make_eos(aluminium_eos);
  const double            u_piston = 100., t = 1e-4;
  const solid_test::Exact x =
    solid_test::piston_solution(*eos, 2790., 28.6e9, 0.26e9, u_piston);

  const auto near = [](const double a, const double b, const double tol) {
    return std::abs(a / b - 1.) < tol;
  };
  std::printf("exact states within 0.1 %% of PHYSICS_NOTES §8: elastic wave "
              "%s, p_y (within 0.5 %% of its hyper- and hypoelastic values) "
              "%s, u_y %s, plastic wave %s, p2 %s, rho2 %s\n",
              near(x.elastic_speed, 6518.34, 1e-3) ? "yes" : "no",
              near(x.yield.p, 0.365501e9, 5e-3) &&
                  near(x.yield.p, 0.364661e9, 5e-3) ?
                "yes" :
                "no",
              near(x.u_y, 29.572, 1e-3) ? "yes" : "no",
              near(x.plastic_speed, 5505.60, 1e-3) ? "yes" : "no",
              near(x.plastic.p, 1.445539e9, 1e-3) ? "yes" : "no",
              near(x.plastic.rho, 2839.227, 1e-3) ? "yes" : "no");

  const Measured coarse    = measure(200, x, u_piston, t);
  const Measured fine      = measure(400, x, u_piston, t);
  const int      status    = fine.status;
  const double   x_elastic = (x.elastic_speed - u_piston) * t,
               x_plastic   = (x.plastic_speed - u_piston) * t;
  const double p2 = fine.p2, rho2 = fine.rho2, u2 = fine.u2, p_y = fine.p_y,
               u_y = fine.u_y, elastic_at = fine.elastic_at,
               plastic_at = fine.plastic_at;
  const std::string &log  = fine.log;
  // Errors that shrink with the cells: both fronts and the plastic
  // plateau. (p_y does not: the precursor ends 0.5 % below Y, where the
  // overshoot in the smeared elastic shock yielded, at any resolution.)
  const auto errors_shrink = [&]() {
    return std::abs(fine.p2 / x.plastic.p - 1.) <
             std::abs(coarse.p2 / x.plastic.p - 1.) &&
           std::abs(fine.elastic_at - x_elastic) <
             std::abs(coarse.elastic_at - x_elastic) &&
           std::abs(fine.plastic_at - x_plastic) <
             std::abs(coarse.plastic_at - x_plastic);
  };
  const auto        stats = multimaterial_test::read_csv("out/statistics.csv");
  const std::size_t last  = stats.rows.size() - 1;
  // Through the open end x = 1 (undisturbed): mass flux rho0 u, energy
  // flux (rho E + p) u with p = 0, rho E = rho0 u^2/2 (e = 0 at p = 0).
  const double mass_in   = 2790. * u_piston * t,
               energy_in = 0.5 * 2790. * u_piston * u_piston * u_piston * t;
  const bool mass_ok = std::abs(stats.get("mass", last) - stats.get("mass", 0) -
                                mass_in) < 1e-9 * stats.get("mass", 0);
  const bool energy_ok =
    std::abs(stats.get("energy", last) - stats.get("energy", 0) - energy_in) <
    1e-9 * stats.get("energy", 0);

  std::cout << "exit status " << status << std::endl;
  std::printf("plastic plateau within 1 %%: p %s, rho %s, u %s\n",
              near(p2, x.plastic.p, 0.01) ? "yes" : "no",
              near(rho2, x.plastic.rho, 0.01) ? "yes" : "no",
              std::abs(u2) < 0.01 * u_piston ? "yes" : "no");
  std::printf("elastic precursor within 1 %%: p_y %s, u_y %s\n",
              near(p_y, x.yield.p, 0.01) ? "yes" : "no",
              std::abs(u_y - (x.u_y - u_piston)) < 0.01 * u_piston ? "yes" :
                                                                     "no");
  std::printf("fronts within 1 %%: elastic %s, plastic %s\n",
              near(elastic_at, x_elastic, 0.01) ? "yes" : "no",
              near(plastic_at, x_plastic, 0.01) ? "yes" : "no");
  std::printf("mass and energy kept to the inflow and 1e-9: %s\n",
              mass_ok && energy_ok ? "yes" : "no");
  std::printf("errors of p2 and of both fronts smaller on 400 cells than on "
              "200: %s\n",
              errors_shrink() ? "yes" : "no");
  // The energy balance of statistics.csv against the exact profile (wall
  // frame): plastic state at rest on [0, x_p], the precursor at u_y - u_p
  // on [x_p, x_e], the undisturbed material at -u_p on [x_e, 1].
  const double kinetic_exact =
    0.5 * x.yield.rho * std::pow(x.u_y - u_piston, 2) *
      (x_elastic - x_plastic) +
    0.5 * 2790. * u_piston * u_piston * (1. - x_elastic);
  const double stored_exact =
    x.plastic.W * x_plastic + x.yield.W * (x_elastic - x_plastic);
  const double kinetic = stats.get("kinetic_energy", last),
               stored  = stats.get("stored_elastic_energy", last);
  std::printf("energy balance: kinetic within 1 %% %s, stored elastic "
              "within 3 %% %s\n",
              near(kinetic, kinetic_exact, 0.01) ? "yes" : "no",
              near(stored, stored_exact, 0.03) ? "yes" : "no");
  if (std::getenv("MULTIMATERIAL_VALUES"))
    std::printf("kinetic %.6g (exact %.6g), stored %.6g (exact %.6g)\n",
                kinetic,
                kinetic_exact,
                stored,
                stored_exact);
  if (std::getenv("MULTIMATERIAL_VALUES"))
    std::printf(
      "exact: D_e %.6g p_y %.6g u_y %.6g rho_y %.7g D_p %.6g p2 "
      "%.6g rho2 %.7g e2 %.6g\nDG: p_y %.6g u_y %.6g p2 %.6g rho2 "
      "%.7g u2 %.4g elastic at %.5g (%.5g) plastic at %.5g "
      "(%.5g)\nmass %.10g -> %.10g (+%.10g), energy %.10g -> %.10g "
      "(+%.10g)\n200 cells: p_y %.6g p2 %.6g rho2 %.7g elastic at %.5g plastic at %.5g\n%s\n",
      x.elastic_speed,
      x.yield.p,
      x.u_y,
      x.yield.rho,
      x.plastic_speed,
      x.plastic.p,
      x.plastic.rho,
      x.plastic.e,
      p_y,
      u_y,
      p2,
      rho2,
      u2,
      elastic_at,
      x_elastic,
      plastic_at,
      x_plastic,
      stats.get("mass", 0),
      stats.get("mass", last),
      mass_in,
      stats.get("energy", 0),
      stats.get("energy", last),
      energy_in,
      coarse.p_y,
      coarse.p2,
      coarse.rho2,
      coarse.elastic_at,
      coarse.plastic_at,
      log.c_str());
}
