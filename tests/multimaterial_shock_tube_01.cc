// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Water-air shock tube with two materials, as in
// parameter_files/water_air_shock_tube.prm: water (stiffened gas 4.4, 6e8
// Pa, 1000 kg/m^3, 1e9 Pa) for x < 0.7 | air (ideal gas 1.4, 50 kg/m^3,
// 1e5 Pa), 400 cells, degree 1, HLLC, SSP RK3, Courant 0.3, blending and
// positivity limiter, t = 240 us. Exact solution (PHYSICS_NOTES §8, from an
// exact solver): p* = 1.41905e7 Pa, u* = 482.610 m/s, contact at x = 0.7 +
// u* t = 0.8158, air shock at 0.7 + 583.93 t = 0.8401.
// Checks: the mean pressure and velocity of the star region on the water
// side (0.45 < x < 0.75, between the rarefaction tail at 0.376 and the
// contact) within 1 % of p* and u*; the contact (water volume fraction
// 1/2) and the air shock (air density halfway between 288.168 and 50)
// within 2 cells (0.005) of their exact positions; mass (total and per
// material) and energy kept to 1e-9 (no wave reaches the ends; the DG
// precursor of the rarefaction moves ~1e-10 of the water), and the momentum
// equal to the impulse (1e9 - 1e5) Pa * t of the end pressures to 1e-8.
#include <deal.II/base/mpi.h>

#include <cstdlib>

#include "multimaterial_common.h"

namespace
{
  const std::string prm_text = R"(set Dimension = 1
subsection Geometry
  set Global refinements = 0
  subsection Box
    set Subdivisions = 400
  end
end
subsection Boundary conditions
  set Types = 0: outflow, 1: outflow
end
subsection Discretization
  set Polynomial degree = 1
  set Numerical flux    = HLLC
end
subsection Shock capturing
  set Indicator blending = true
  set Positivity limiter = true
end
subsection Time stepping
  set Scheme         = SSP RK3
  set Courant number = 0.3
  set End time       = 240e-6
end
subsection Output
  set Output directory = out
  set Screen output    = quiet
  set Write fields     = false
  set Report           = conservation
  subsection Line probe
    set Number of points = 1001
  end
end
subsection Multi-material
  set Number of materials = 2
  subsection Material 1
    set Name   = water
    set Region = 1
    subsection Equation of state
      set Model = stiffened gas
      subsection Stiffened gas
        set Gamma              = 4.4
        set Reference pressure = 6e8
      end
    end
    subsection Initial state
      set Density  = 1000
      set Pressure = 1e9
    end
  end
  subsection Material 2
    set Name   = air
    set Region = x - 0.7
    subsection Equation of state
      set Model = ideal gas
    end
    subsection Initial state
      set Density  = 50
      set Pressure = 1e5
    end
  end
end
)";

} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::string                              log;
  const int  status = multimaterial_test::run(prm_text, &log);
  const auto probe  = multimaterial_test::last_line_probe();

  const double p_star = 1.41905e7, u_star = 482.610, t = 240e-6;
  const double contact = 0.7 + u_star * t, shock = 0.7 + 583.93 * t;
  double       p_sum = 0., u_sum = 0.;
  unsigned int n         = 0;
  double       x_contact = 0., x_shock = 0.;
  for (std::size_t i = 0; i < probe.rows.size(); ++i)
    {
      const double x = probe.get("x", i);
      if (x > 0.45 && x < 0.75)
        {
          p_sum += probe.get("pressure", i);
          u_sum += probe.get("velocity_x", i);
          ++n;
        }
      if (i > 0 && probe.get("volume_fraction_water", i - 1) >= 0.5 &&
          probe.get("volume_fraction_water", i) < 0.5 && x_contact == 0.)
        x_contact = x;
      if (i > 0 && x > 0.8 && probe.get("density_air", i - 1) >= 169.1 &&
          probe.get("density_air", i) < 169.1)
        x_shock = x;
    }
  const double p_mean = p_sum / n, u_mean = u_sum / n;
  // Conservation: no wave reaches the ends by t, so mass and energy stay
  // (up to the DG precursor of the rarefaction, ~1e-10 of them), and the
  // momentum is the impulse of the end pressures, (1e9 - 1e5) Pa * t.
  const auto        stats  = multimaterial_test::read_csv("out/statistics.csv");
  const std::size_t last   = stats.rows.size() - 1;
  auto              change = [&](const std::string &name) {
    return std::abs(stats.get(name, last) / stats.get(name, 0) - 1.);
  };
  const double impulse = (1e9 - 1e5) * t;
  const bool   momentum_ok =
    std::abs(stats.get("momentum_x", last) / impulse - 1.) < 1e-8;

  std::cout << "exit status " << status << std::endl
            << "star pressure within 1 % of " << p_star << ": "
            << (std::abs(p_mean / p_star - 1.) < 0.01 ? "yes" : "no")
            << std::endl
            << "star velocity within 1 % of " << u_star << ": "
            << (std::abs(u_mean / u_star - 1.) < 0.01 ? "yes" : "no")
            << std::endl
            << "contact within 0.005 of " << contact << ": "
            << (std::abs(x_contact - contact) < 0.005 ? "yes" : "no")
            << std::endl
            << "air shock within 0.005 of " << shock << ": "
            << (std::abs(x_shock - shock) < 0.005 ? "yes" : "no") << std::endl
            << "mass, water mass and energy kept to 1e-9: "
            << (change("mass") < 1e-9 && change("mass_water") < 1e-9 &&
                    change("mass_air") < 1e-9 && change("energy") < 1e-9 ?
                  "yes" :
                  "no")
            << std::endl
            << "momentum = impulse of the end pressures to 1e-8: "
            << (momentum_ok ? "yes" : "no") << std::endl;
  if (std::getenv("MULTIMATERIAL_VALUES"))
    std::cout << "p = " << p_mean << ", u = " << u_mean << ", contact at "
              << x_contact << ", shock at " << x_shock << "\n"
              << log << std::endl;
}
