// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Wilkins-type flyer plate (PHYSICS_NOTES §8; Wilkins 1964): a 5 mm
// aluminium plate at 800 m/s hits a 10.5 mm aluminium plate at rest, both
// with free surfaces against a tenuous gas (ideal gas 5/3, 1e-3 kg/m^3,
// 1e5 Pa), 1D, degree 1, 25 um cells, THINC interfaces, to t = 1.5 us.
// Aluminium: Mie-Gruneisen rho0 = 2785, c0 = 5328 m/s, s = 1e-3 (the
// closed form's linear EOS), Gamma0 = 2, no tension; von Mises G = 27.6
// GPa, Y = 0.3 GPa. The closed form of PHYSICS_NOTES §8 (small strain):
// sigma_HEL = 0.6297 GPa and the plateau sigma_x = 6.045 GPa.
//
// Checks, in the target at the end:
// - the elastic precursor's stress (mean over the middle half between the
//   exact fronts) and the plateau's (between the release and the plastic
//   front) within 2 % of the closed form;
// - the same within 1 % of the exact states of this model (the piston
//   problem at 400 m/s, tests/solid_common.h);
// - the release from the flyer's free back, where it has reached: the
//   elastic precursor reflects there at t_e = d/D_e as an elastic
//   release, which runs at c_L + u through the precursor, meets the
//   flyer's plastic shock and then runs at c_L2 + u2 through the plateau
//   (c_L^2 = c^2 + 4G/(3 rho) of each state). Its front (the last point
//   where |sigma_x| is sigma_HEL/2 below the plateau: a quarter of the
//   2 sigma_HEL of an elastic release from the yield surface, within the
//   part the plastic shock transmits) within 2 % of the distance it has
//   run from the meeting point.
// Measured 2026-12-21: HEL 0.62900 GPa (exact 0.62929), plateau 6.0638 GPa
// (6.0601), release front 0.38 mm (0.350 mm, run 4.2 mm). Mass is not
// checked: the no-tension flyer's back sprays a trace of aluminium
// (2.5e-4 of its mass per m^2 by 1.5 us) out through the open end.
#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "multimaterial_common.h"
#include "solid_common.h"

namespace
{
  const char *const aluminium_eos = R"(      set Model = Mie-Gruneisen
      subsection Mie-Gruneisen
        set Reference density    = 2785
        set Bulk sound speed     = 5328
        set Hugoniot slope       = 1e-3
        set Gruneisen parameter  = 2
        set Minimum pressure     = 0
        set Tension cutoff start = 1
        set Tension cutoff zero  = 1
      end
)";

  const double flyer = 0.005, target = 0.0105, speed = 800., t_end = 1.5e-6;

  std::string
  prm_text()
  {
    return R"(set Dimension = 1
subsection Geometry
  subsection Box
    set Lower corner = -0.0055
    set Upper corner = 0.0105
    set Subdivisions = 640
  end
end
subsection Boundary conditions
  set Types = 0: outflow, 1: outflow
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
  set End time       = 1.5e-6
end
subsection Output
  set Output directory = out
  set Screen output    = quiet
  set Write fields     = false
  subsection Line probe
    set Number of points = 3201
    set Start point      = -0.0055
    set End point        = 0.0105
  end
end
subsection Multi-material
  set Number of materials     = 2
  set Minimum volume fraction = 1e-12
  set Relaxation              = equilibrium
  set Interface sharpening    = THINC
  subsection Material 1
    set Name   = gas
    set Region = 1
    subsection Equation of state
      set Model = ideal gas
      subsection Ideal gas
        set Gamma = 1.6666666666666667
      end
    end
    set Maximum specific internal energy = 3e8
    subsection Initial state
      set Density  = 1e-3
      set Pressure = 1e5
    end
  end
  subsection Material 2
    set Name   = aluminium
    set Region = min(x + 0.005, 0.0105 - x)
    subsection Equation of state
)" + std::string(aluminium_eos) +
           R"(    end
    subsection Constitutive model
      set Model = von Mises
      subsection Von Mises
        set Shear modulus  = 27.6e9
        set Yield strength = 0.3e9
      end
    end
    subsection Initial state
      set Density  = 2785
      set Velocity = 800*(x < 0)
      set Pressure = 1e5
    end
  end
end
)";
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const auto   eos = multimaterial_test::make_eos(aluminium_eos);
  const double G = 27.6e9, Y = 0.3e9, rho0 = 2785.;
  // The symmetric impact is the piston problem at half the speed.
  const solid_test::Exact x =
    solid_test::piston_solution(*eos, rho0, G, Y, 0.5 * speed);
  const double hel = -x.yield.sigma, plateau = -x.plastic.sigma;

  // Where the release from the flyer's back is at t_end (lab frame).
  const auto c_l = [&](const solid_test::UniaxialState &s) {
    const double c = eos->sound_speed(s.rho, s.e);
    return std::sqrt(c * c + 4. * G / (3. * s.rho));
  };
  const double t_e = flyer / x.elastic_speed, x_e = -flyer + speed * t_e;
  const double v_r = speed - x.u_y + c_l(x.yield);
  const double v_s = speed - x.plastic_speed;
  const double t_m = (x_e - v_r * t_e) / (v_s - v_r), x_m = v_s * t_m;
  const double x_release = x_m + (0.5 * speed + c_l(x.plastic)) * (t_end - t_m);
  const double x_elastic = x.elastic_speed * t_end,
               x_plastic = x.plastic_speed * t_end;

  const int status = multimaterial_test::run(prm_text());
  std::printf("exit status %d\n", status);
  const auto probe = multimaterial_test::last_line_probe();
  const auto mean  = [&](const std::string &name, double a, double b) {
    double       sum = 0.;
    unsigned int n   = 0;
    for (std::size_t i = 0; i < probe.rows.size(); ++i)
      if (probe.get("x", i) > a && probe.get("x", i) < b)
        sum += probe.get(name, i), ++n;
    return sum / n;
  };
  const double gap = 10 * 0.016 / 640, mid = 0.5 * (x_plastic + x_elastic),
               half   = 0.25 * (x_elastic - x_plastic);
  const double hel_dg = -mean("stress_xx", mid - half, mid + half);
  const double plateau_dg =
    -mean("stress_xx", x_release + gap, x_plastic - gap);
  // The release's front: the last point left of the plastic front where
  // -sigma_x is below the plateau less sigma_HEL / 2.
  double release_dg = 0.;
  for (std::size_t i = 0; i < probe.rows.size(); ++i)
    if (probe.get("x", i) < x_plastic - gap &&
        -probe.get("stress_xx", i) < plateau - 0.5 * hel)
      release_dg = probe.get("x", i);

  const auto near = [](const double a, const double b, const double tol) {
    return std::abs(a / b - 1.) < tol;
  };
  std::printf("closed form within 1 %% of the model's exact states: HEL %s, "
              "plateau %s\n",
              near(hel, 0.6297e9, 0.01) ? "yes" : "no",
              near(plateau, 6.045e9, 0.01) ? "yes" : "no");
  std::printf("DG within 2 %% of the closed form: HEL %s, plateau %s\n",
              near(hel_dg, 0.6297e9, 0.02) ? "yes" : "no",
              near(plateau_dg, 6.045e9, 0.02) ? "yes" : "no");
  std::printf("DG within 1 %% of the exact states: HEL %s, plateau %s\n",
              near(hel_dg, hel, 0.01) ? "yes" : "no",
              near(plateau_dg, plateau, 0.01) ? "yes" : "no");
  std::printf("release from the free back within 2 %% of its run: %s\n",
              std::abs(release_dg - x_release) < 0.02 * (x_release - x_m) ?
                "yes" :
                "no");
  if (std::getenv("MULTIMATERIAL_VALUES"))
    std::printf("exact: HEL %.6g plateau %.6g D_e %.6g D_p %.6g u_y %.5g "
                "c_L %.6g c_L2 %.6g t_e %.5g t_m %.5g x_m %.5g release at "
                "%.5g\nDG: HEL %.6g plateau %.6g release at %.5g\n",
                hel,
                plateau,
                x.elastic_speed,
                x.plastic_speed,
                x.u_y,
                c_l(x.yield),
                c_l(x.plastic),
                t_e,
                t_m,
                x_m,
                x_release,
                hel_dg,
                plateau_dg,
                release_dg);
  return status;
}
