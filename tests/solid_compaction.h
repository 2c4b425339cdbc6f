// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// One model, two drivers for a porous material (solid_compaction_02, _03):
// a planar impact in the DG solver against the material-point driver's
// steady shock of the same model at the same particle velocity
// (material::solve_steady_shock(): the model driven along the Rayleigh line,
// since breakage depends on the path through the shock; for P-alpha it
// equals the single-step Hugoniot). The distension alpha = 1/(1 - phi) is
// compared, the state variable of the porous EOS (a relative error of phi
// itself is large where little porosity is left).
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <regolith/eos/library.h>
#include <regolith/material/hugoniot.h>
#include <regolith/material/material.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "multimaterial_common.h"

namespace solid_compaction_test
{
  /// The run: the material (its Equation of state and Constitutive model
  /// subsections) at bulk density rho_bulk and p = 0 moving at -u_piston
  /// onto a reflecting wall at x = 0, 1D, degree 1, cells on [0, length],
  /// until t_end.
  struct Case
  {
    std::string  material_text;
    double       rho_bulk, u_piston, t_end, length;
    unsigned int cells;
  };

  inline std::string
  prm_text(const Case &c)
  {
    return R"(set Dimension = 1
subsection Geometry
  set Global refinements = 0
  subsection Box
    set Lower corner = 0
    set Upper corner = )" +
           std::to_string(c.length) + R"(
    set Subdivisions = )" +
           std::to_string(c.cells) + R"(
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
  set End time       = )" +
           std::to_string(c.t_end) + R"(
end
subsection Output
  set Output directory = out
  set Screen output    = quiet
  set Write fields     = false
  subsection Line probe
    set Number of points = )" +
           std::to_string(2 * c.cells + 1) + R"(
    set Start point      = 0
    set End point        = )" +
           std::to_string(c.length) + R"(
  end
end
subsection Multi-material
  set Number of materials = 1
  subsection Material 1
    set Name   = regolith
    set Region = 1
)" + c.material_text +
           R"(    subsection Initial state
      set Density  = )" +
           std::to_string(c.rho_bulk) + R"(
      set Velocity = )" +
           std::to_string(-c.u_piston) + R"(
      set Pressure = 0
    end
  end
end
)";
  }

  /// The same material for the material-point driver.
  inline std::unique_ptr<regolith::material::Material>
  make_material(const std::string &material_text)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Material");
    prm.enter_subsection("Equation of state");
    regolith::eos::declare_parameters(prm);
    prm.leave_subsection();
    regolith::material::declare_parameters(prm);
    prm.leave_subsection();
    prm.parse_input_from_string("subsection Material\n" + material_text +
                                "end\n");
    prm.enter_subsection("Material");
    auto m = regolith::material::create(prm, "Material");
    prm.leave_subsection();
    return m;
  }

  /// Runs the case, compares the state (density, distension, velocity)
  /// within @p tolerance and the normal stress and the front within
  /// @p stress_tolerance with the steady shock, and prints the checks (the
  /// values with MULTIMATERIAL_VALUES set).
  inline void
  compare(const Case &c, const double tolerance, const double stress_tolerance)
  {
    const auto  material = make_material(c.material_text);
    const auto &model    = material->constitutive_model();
    // At rest as the DG run starts: the bulk density at p = 0 (the EOS at
    // the grain density rho/(1 - phi0)).
    regolith::material::PointState rest = model.initial_state(293., false);
    const double                   phi0 = rest.porosity;
    rest.density                        = c.rho_bulk;
    rest.internal_energy =
      material->equation_of_state().internal_energy(c.rho_bulk / (1. - phi0),
                                                    0.);
    const auto h =
      regolith::material::solve_steady_shock(model, rest, c.u_piston, 2000);
    const auto h_single =
      regolith::material::solve_hugoniot(model, rest, c.u_piston);

    std::string  log;
    const int    status  = multimaterial_test::run(prm_text(c), &log);
    const auto   probe   = multimaterial_test::last_line_probe();
    const double x_front = (h.shock_velocity - c.u_piston) * c.t_end;
    const auto   mean    = [&](const std::string &name, double a, double b) {
      double       sum = 0.;
      unsigned int n   = 0;
      for (std::size_t i = 0; i < probe.rows.size(); ++i)
        if (probe.get("x", i) > a && probe.get("x", i) < b)
          sum += probe.get(name, i), ++n;
      return sum / n;
    };
    // The middle of the plateau (10 cells from the wall and the front);
    // the normal stress -sigma_xx.
    const double gap   = 10. * c.length / c.cells;
    const double p_2   = -mean("stress_xx", gap, x_front - gap),
                 rho_2 = mean("density", gap, x_front - gap),
                 u_2   = mean("velocity_x", gap, x_front - gap),
                 phi_2 = mean("porosity_regolith", gap, x_front - gap);
    double front_at    = 0.;
    for (std::size_t i = 1; i < probe.rows.size(); ++i)
      if ((probe.get("stress_xx", i - 1) + 0.5 * p_2) *
            (probe.get("stress_xx", i) + 0.5 * p_2) <=
          0.)
        front_at = probe.get("x", i);

    const auto near = [&](const double a, const double b, const double tol) {
      return std::abs(a / b - 1.) < tol;
    };
    std::printf("exit status %d\n", status);
    std::printf(
      "DG plateau within %g %% of the material-point steady "
      "shock: density %s, distension %s, u %s\n",
      100. * tolerance,
      near(rho_2, h.state.density, tolerance) ? "yes" : "no",
      near(1. / (1. - phi_2), 1. / (1. - h.state.porosity), tolerance) ? "yes" :
                                                                         "no",
      std::abs(u_2) < tolerance * c.u_piston ? "yes" : "no");
    std::printf("normal stress and compaction front within %g %%: %s, %s\n",
                100. * stress_tolerance,
                near(p_2, h.normal_stress, stress_tolerance) ? "yes" : "no",
                near(front_at, x_front, stress_tolerance) ? "yes" : "no");
    if (std::getenv("MULTIMATERIAL_VALUES"))
      std::printf("steady shock: stress %.6g rho %.6g phi %.6g B %.4g U_s "
                  "%.6g\nsingle step: stress %.6g rho %.6g phi %.6g B %.4g "
                  "U_s %.6g\nDG: stress %.6g rho %.6g phi %.6g u %.4g, front "
                  "at %.5g (%.5g)\n%s\n",
                  h.normal_stress,
                  h.state.density,
                  h.state.porosity,
                  h.state.breakage,
                  h.shock_velocity,
                  h_single.normal_stress,
                  h_single.state.density,
                  h_single.state.porosity,
                  h_single.state.breakage,
                  h_single.shock_velocity,
                  p_2,
                  rho_2,
                  phi_2,
                  u_2,
                  front_at,
                  x_front,
                  log.c_str());
  }
} // namespace solid_compaction_test
