// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// The initial state of a fast, dense material in a tenuous gas: a steel
// slab (Mie-Gruneisen, 7870 kg/m^3, u = -5000 m/s, |x - 2| < 0.672) in a
// gas at rest (ideal gas 5/3, 1e-3 kg/m^3), both at 1e5 Pa, on [-8, 8] with
// 128 cells, degree 1, the minimum volume fraction 1e-8; the line probe and
// statistics at t = 0 (the projected initial state).
// Every material is present everywhere at least at the floor: in the gas, a
// steel trace of 1e-8 holds 7.87e-5 kg/m^3, 7 % of the gas's mass. The
// traces take the velocity of the materials present (there is one
// velocity), so the gas starts at rest: checks |u| = 0 exactly at probe
// points more than one cell from the slab, u = -5000 exactly inside it, and
// the momentum -5000 m/s times the mass of the materials present (the
// statistics' steel mass less the traces') within 1e-8 (with the traces
// moving it would be 1.1e-7 larger).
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
end
subsection Shock capturing
  set Positivity limiter = true
end
subsection Time stepping
  set End time = 1e-7
end
subsection Output
  set Output directory = out
  set Screen output    = quiet
  set Write fields     = false
  subsection Line probe
    set Number of points = 321
    set Start point      = -8
    set End point        = 8
  end
end
subsection Multi-material
  set Number of materials     = 2
  set Minimum volume fraction = 1e-8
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
    end
    subsection Initial state
      set Density  = 7870
      set Velocity = -5000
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
  const int status = multimaterial_test::run(prm_text);
  std::cout << "run status " << status << '\n';
  const auto probe = multimaterial_test::read_csv("out/line_probe_0000.csv");
  // Cells of 0.125 m: the slab's mixed cells are those within 0.125 of
  // 2 +- 0.672.
  double gas_speed = 0., steel_error = 0.;
  for (std::size_t i = 0; i < probe.rows.size(); ++i)
    {
      const double x = probe.get("x", i), u = probe.get("velocity_x", i);
      const double d = std::abs(x - 2.) - 0.672;
      if (d > 0.125)
        gas_speed = std::max(gas_speed, std::abs(u));
      else if (d < -0.125)
        steel_error = std::max(steel_error, std::abs(u + 5000.));
    }
  std::cout << "max |u| in the gas: " << gas_speed << " m/s\n"
            << "max |u + 5000| in the steel: " << steel_error << " m/s\n";
  const auto   statistics = multimaterial_test::read_csv("out/statistics.csv");
  const double traces     = 1e-8 * 7870. * (16. - 2. * 0.672);
  const double present    = statistics.get("mass_steel", 0) - traces;
  const double momentum   = statistics.get("momentum_x", 0);
  std::cout << "|momentum / (-5000 m/s (steel mass less traces)) - 1|: "
            << (std::abs(momentum / (-5000. * present) - 1.) < 1e-8 ?
                  "below 1e-8" :
                  "above 1e-8")
            << '\n';
  const bool ok = status == 0 && gas_speed == 0. && steel_error < 1e-9 &&
                  std::abs(momentum / (-5000. * present) - 1.) < 1e-8;
  std::cout << (ok ? "OK" : "FAILED") << '\n';
  return ok ? 0 : 1;
}
