// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// A resting interface between granular CI/CM Tillotson regolith (x < 0.013,
// 2500 kg/m^3, no tension) and a background gas (ideal gas 5/3, 1e-3
// kg/m^3), both at 1e5 Pa, in a 1D column [-1, 1] m of 64 cells with walls,
// degree 2, HLLC, SSP RK3, Courant 0.3, positivity limiter, 1000 steps; the
// interface lies inside a cell (a mixed cell from the start).
// Checks: the run makes its 1000 steps; |u| <= 1e-8 of the regolith's sound
// speed (about 1500 m/s, so 1.5e-5 m/s) at 201 probe points; the mixture
// pressure and each material's own pressure where it fills more than half
// a point stay within 1e-8 of 1e5 Pa (the pressures are relaxed to a common
// value, and a state at rest with uniform pressure is the exact solution);
// mass to round-off.
#include "multimaterial_common.h"

namespace
{
  const std::string prm_text = R"(set Dimension = 1
subsection Geometry
  set Global refinements = 6
  subsection Box
    set Lower corner = -1
    set Upper corner = 1
  end
end
subsection Boundary conditions
  set Types = 0: reflective wall, 1: reflective wall
end
subsection Discretization
  set Polynomial degree = 2
  set Numerical flux    = HLLC
end
subsection Shock capturing
  set Positivity limiter = true
end
subsection Time stepping
  set Scheme                  = SSP RK3
  set Courant number          = 0.3
  set End time                = 1
  set Maximum number of steps = 1000
end
subsection Output
  set Output directory = out
  set Screen output    = quiet
  set Write fields     = false
  subsection Line probe
    set Number of points = 201
  end
end
subsection Multi-material
  set Number of materials = 2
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
    set Name   = regolith
    set Region = 0.013 - x
    subsection Equation of state
      set Model = Tillotson
      subsection Tillotson
        set Parameter set        = CI/CM chondrite
        set Minimum pressure     = 0
        set Tension cutoff start = 1
        set Tension cutoff zero  = 1
      end
    end
    subsection Initial state
      set Density  = 2500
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
  const int  status      = multimaterial_test::run(prm_text);
  const auto statistics  = multimaterial_test::read_csv("out/statistics.csv");
  const auto probe       = multimaterial_test::last_line_probe();
  const std::size_t last = statistics.rows.size() - 1;

  double u_max = 0., dp = 0.;
  for (std::size_t i = 0; i < probe.rows.size(); ++i)
    {
      u_max = std::max(u_max, std::abs(probe.get("velocity_x", i)));
      dp    = std::max(dp, std::abs(probe.get("pressure", i) / 1e5 - 1.));
      for (const std::string name : {"gas", "regolith"})
        if (probe.get("volume_fraction_" + name, i) > 0.5)
          dp =
            std::max(dp, std::abs(probe.get("pressure_" + name, i) / 1e5 - 1.));
    }
  const double mass0 = statistics.get("mass", 0);
  const double mass_change =
    std::abs(statistics.get("mass", last) - mass0) / mass0;

  std::cout << "exit status " << status << ", steps "
            << statistics.get("step", last) << std::endl
            << "|u| <= 1.5e-5 m/s: " << (u_max <= 1.5e-5 ? "yes" : "no")
            << std::endl
            << "pressures within 1e-8 of 1e5 Pa: "
            << (dp <= 1e-8 ? "yes" : "no") << std::endl
            << "|mass change| < 1e-12: " << (mass_change < 1e-12 ? "yes" : "no")
            << std::endl;
  if (std::getenv("MULTIMATERIAL_VALUES"))
    std::cout << "max |u| = " << u_max << ", max |p/p0 - 1| = " << dp
              << ", mass change " << mass_change << std::endl;
}
