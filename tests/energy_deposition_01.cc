// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Energy deposition of a point burst (issue 15) in r-z, degree 1, against
// the analytic surface integral of the fluence cos(theta) / (4 pi r^2):
// - a sphere of radius 1 (Tillotson CI/CM, 1260 kg/m^3) in a tenuous gas,
//   burst on the axis at distance D = 3 from its centre, device yield 1e-6
//   kt: the body absorbs the fraction (1 - sqrt(1 - (R/D)^2)) / 2 =
//   0.0285955 of the burst's output; the e-fold depth (0.1 g/cm^2: 0.8 mm)
//   is far below the cells (0.125 m): within 0.1 %;
// - the energy balance: the state's total energy at t = 0 exceeds that of
//   the same run without the burst by the deposited energy, within 1e-9;
// - "Energy is = deposited", the burst placed by Standoff distance 2 from
//   the centre along +z (at z = 3): the body gets exactly the prescribed
//   energy, within 1e-12;
// - a half-space (z < 0, the domain 0 < r < 1), burst at height 0.5: the
//   disc r < 1 receives (1 - 0.5 / sqrt(0.5^2 + 1)) / 2 = 0.276393 of the
//   output, within 0.1 % (rays that enter within a few e-fold depths of
//   the edge r = 1 leave through the side: -4e-4);
// - bad input, exit status 1: a burst inside the body, Energy = 0, a Body
//   centre outside the body, a burst off the axis.
#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>

#include "multimaterial_common.h"

namespace
{
  std::string
  case_text(const std::string &body_region,
            const std::string &lower,
            const std::string &upper,
            const std::string &subdivisions,
            const std::string &deposition)
  {
    return R"(set Dimension = 2
subsection Geometry
  set Coordinate system = axisymmetric
  subsection Box
    set Lower corner = )" +
           lower + "\n    set Upper corner = " + upper +
           "\n    set Subdivisions = " + subdivisions + R"(
  end
end
subsection Boundary conditions
  set Types = 0: reflective wall, 1: outflow, 2: outflow, 3: outflow
end
subsection Discretization
  set Polynomial degree = 1
end
subsection Shock capturing
  set Positivity limiter = true
end
subsection Time stepping
  set Scheme   = SSP RK3
  set End time = 1e-9
end
subsection Output
  set Output directory = out
  set Screen output    = quiet
  set Write fields     = false
end
subsection Multi-material
  set Number of materials = 2
)" +
           multimaterial_test::material_section(
             1,
             "gas",
             "1",
             multimaterial_test::monatomic_gas,
             "1e-3",
             "0; 0",
             "100") +
           multimaterial_test::material_section(
             2,
             "body",
             body_region,
             "set Model = Tillotson\nsubsection Tillotson\n"
             "  set Parameter set = CI/CM chondrite\n"
             "  set Reference density = 1260\nend\n",
             "1260",
             "0; 0",
             "100") +
           "end\nsubsection Energy deposition\n" + deposition + "end\n";
  }

  const char *
  near(const double a, const double b, const double tolerance)
  {
    return std::abs(a - b) <= tolerance * std::abs(b) ? "yes" : "no";
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const double                             kt = 4.184e12;
  const double      sphere      = (1. - std::sqrt(1. - 1. / 9.)) / 2.;
  const std::string burst       = "  set Model = point burst\n"
                                  "  set Energy = 1e-6\n"
                                  "  set Profile = custom\n"
                                  "  set Attenuation length = 0.1\n"
                                  "  set Ray step = 0.01\n";
  const auto        sphere_case = [&](const std::string &deposition) {
    return case_text("1 - sqrt(x^2 + y^2)",
                     "0, -2",
                     "2, 2",
                     "16, 32",
                     deposition);
  };

  // The sphere, device yield.
  std::string log;
  int         status =
    multimaterial_test::run(sphere_case(burst +
                                        "  set Burst position = 0, 3\n"
                                        "  set Energy is = device yield\n"),
                            &log);
  const double deposited =
    multimaterial_test::summary_value("deposited_energy");
  const double with_burst =
    multimaterial_test::read_csv("out/statistics.csv").get("energy", 0);
  std::printf("sphere: status %d, absorbed fraction %.5f, analytic %.5f "
              "within 0.1 %%: %s\n",
              status,
              deposited / (1e-6 * kt),
              sphere,
              near(deposited, 1e-6 * kt * sphere, 1e-3));
  std::printf("  the log says the layer is unresolved: %s\n",
              log.find("the heated layer is unresolved") != std::string::npos ?
                "yes" :
                "no");
  status = multimaterial_test::run(sphere_case("  set Model = none\n"));
  const double without =
    multimaterial_test::read_csv("out/statistics.csv").get("energy", 0);
  std::printf("  energy balance: total energy - without the burst = the "
              "deposit within 1e-9: %s\n",
              near(with_burst - without, deposited, 1e-9));

  // Deposited mode, burst from the standoff distance.
  status =
    multimaterial_test::run(sphere_case(burst + "  set Standoff distance = 2\n"
                                                "  set Burst direction = 0, 1\n"
                                                "  set Body centre = 0, 0\n"),
                            &log);
  std::printf("deposited mode: status %d, burst at (0, 3): %s, energy %.6e J "
              "= 1e-6 kt within 1e-12: %s\n",
              status,
              log.find("from the burst at (0, 3)") != std::string::npos ?
                "yes" :
                "no",
              multimaterial_test::summary_value("deposited_energy"),
              near(multimaterial_test::summary_value("deposited_energy"),
                   1e-6 * kt,
                   1e-12));

  // The half-space.
  status = multimaterial_test::run(
    case_text("-y",
              "0, -1",
              "1, 1",
              "8, 16",
              burst + "  set Burst position = 0, 0.5\n"
                      "  set Energy is = device yield\n"));
  const double disc = (1. - 0.5 / std::sqrt(1.25)) / 2.;
  std::printf("half-space: status %d, absorbed fraction %.5f, analytic %.5f "
              "within 0.1 %%: %s\n",
              status,
              multimaterial_test::summary_value("deposited_energy") /
                (1e-6 * kt),
              disc,
              near(multimaterial_test::summary_value("deposited_energy"),
                   1e-6 * kt * disc,
                   1e-3));

  // Bad input.
  const std::pair<const char *, std::string> bad[] = {
    {"burst inside the body", burst + "  set Burst position = 0, 0.5\n"},
    {"Energy = 0", burst + "  set Burst position = 0, 3\n  set Energy = 0\n"},
    {"Body centre outside the body",
     burst + "  set Standoff distance = 2\n  set Burst direction = 0, 1\n"
             "  set Body centre = 0, 1.5\n"},
    {"burst off the axis", burst + "  set Burst position = 0.5, 3\n"}};
  for (const auto &[what, text] : bad)
    std::printf("%s: exit status %d\n",
                what,
                multimaterial_test::run(sphere_case(text)));
}
