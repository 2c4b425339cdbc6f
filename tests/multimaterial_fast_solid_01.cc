// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// A fast, dense solid through a tenuous gas, in 1D: a steel slab
// (Mie-Gruneisen, 7870 kg/m^3, no tension, |x - 2| < 0.672 m) at -5 km/s in
// a gas at rest (ideal gas 5/3, 1e-3 kg/m^3, 1e5 Pa, sound speed 12 910
// m/s), on [-8, 8] with 128 cells, degree 1, HLLC, SSP RK3, Courant 0.3,
// THINC, Relaxation = equilibrium, minimum volume fraction 1e-12, to
// t = 2e-4 s. The slab is a piston (its deceleration by 1e5 Pa over 2e-4
// s is 2e-3 m/s):
//  - ahead of it the gas is shocked to p2 = p1 (1 + g(g+1)/4 M^2 + g M
//    sqrt(1 + ((g+1)/4)^2 M^2)) = 1.8333e5 Pa (M = 5000/12910; the shock
//    is at x = -2.0 at the end, the slab's front at 0.328);
//  - behind it the gas expands to p1 (1 - (g-1)/2 M)^(2g/(g-1)) =
//    5.010e4 Pa (between the rear at 1.672 and the rarefaction's tail at
//    3.92).
// Checks: the run ends; the mean probe pressure over x in [-1.4, -0.6]
// and over [2.2, 3.6] within 3 % of those (measured: -2.0 % and +0.1 %;
// the gas ahead moves at -4830 m/s, not -5000, as steel at trace volume
// fractions spreads 0.5 m ahead of the front and the contact is smeared); the
// steel's velocity at its middle -5000 m/s within 1 m/s; the steel's mass to
// 1e-12 and its volume to 1e-3. (Until 2026-12-20 this stopped before t
// = 1.5e-4 s: Known limits in doc/multimaterial.md.)
#include <iomanip>

#include "multimaterial_common.h"

namespace
{
  const std::string prm_text = R"(set Dimension = 1
subsection Geometry
  subsection Box
    set Lower corner = -8
    set Upper corner = 8
    set Subdivisions = 128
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
  set End time       = 2e-4
end
subsection Output
  set Output directory = out
  set Screen output    = quiet
  set Write fields     = false
  set Output interval  = 5e-5
  subsection Line probe
    set Number of points = 641
    set Start point      = -8
    set End point        = 8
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
    subsection Initial state
      set Density  = 1e-3
      set Pressure = 1e5
    end
  end
  subsection Material 2
    set Name   = steel
    set Region = 0.672 - abs(x - 2)
    subsection Equation of state
      set Model = Mie-Gruneisen
      subsection Mie-Gruneisen
        set Minimum pressure     = 0
        set Tension cutoff start = 1
        set Tension cutoff zero  = 1
      end
    end
    subsection Initial state
      set Density  = 7870
      set Velocity = -5000
      set Pressure = 1e5
    end
  end
end
)";

  double
  mean_pressure(const multimaterial_test::Table &probe,
                const double                     from,
                const double                     to)
  {
    double sum = 0.;
    int    n   = 0;
    for (std::size_t i = 0; i < probe.rows.size(); ++i)
      if (probe.get("x", i) >= from && probe.get("x", i) <= to)
        sum += probe.get("pressure", i), ++n;
    return n > 0 ? sum / n : 0.;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const int  status      = multimaterial_test::run(prm_text);
  const auto statistics  = multimaterial_test::read_csv("out/statistics.csv");
  const auto probe       = multimaterial_test::last_line_probe();
  const std::size_t last = statistics.rows.size() - 1;

  const double g = 5. / 3., c1 = std::sqrt(g * 1e5 / 1e-3), M = 5000. / c1;
  const double shocked =
    1e5 * (1. + g * (g + 1.) / 4. * M * M +
           g * M * std::sqrt(1. + std::pow((g + 1.) / 4. * M, 2)));
  const double expanded =
    1e5 * std::pow(1. - (g - 1.) / 2. * M, 2. * g / (g - 1.));
  const double p_ahead  = mean_pressure(probe, -1.4, -0.6);
  const double p_behind = mean_pressure(probe, 2.2, 3.6);
  double       u_steel  = 0.;
  for (std::size_t i = 0; i < probe.rows.size(); ++i)
    if (std::abs(probe.get("x", i) - 1.0) < 1e-9)
      u_steel = probe.get("velocity_x", i);
  const double mass_error = std::abs(
    statistics.get("mass_steel", last) / statistics.get("mass_steel", 0) - 1.);
  const double volume_error = std::abs(statistics.get("volume_steel", last) /
                                         statistics.get("volume_steel", 0) -
                                       1.);

  std::cout << "exit status " << status
            << ", t = " << statistics.get("time", last) << '\n'
            << std::setprecision(4) << "gas ahead: " << p_ahead
            << " Pa (piston shock " << shocked << ")\n"
            << "gas behind: " << p_behind << " Pa (rarefaction " << expanded
            << ")\n"
            << "steel velocity at x = 1: " << std::setprecision(7) << u_steel
            << " m/s\n"
            << "steel mass kept to 1e-12: "
            << (mass_error < 1e-12 ? "yes" : "no")
            << ", volume to 1e-3: " << (volume_error < 1e-3 ? "yes" : "no")
            << '\n';
  const bool ok = status == 0 && std::abs(p_ahead / shocked - 1.) < 0.03 &&
                  std::abs(p_behind / expanded - 1.) < 0.03 &&
                  std::abs(u_steel + 5000.) < 1. && mass_error < 1e-12 &&
                  volume_error < 1e-3;
  std::cout << (ok ? "OK" : "FAILED") << '\n';
  return ok ? 0 : 1;
}
