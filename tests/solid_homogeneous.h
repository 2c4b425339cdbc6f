// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Shared by solid_homogeneous_*: a homogeneous motion x = (I + L t) X (each
// particle at constant velocity, so u = L (I + L t)^-1 x and a uniform
// stress: an exact solution of the equations with strength) run by the DG
// solver, and the same deformation run by the material-point driver on the
// same material. Away from the open boundaries (whose far field is the
// initial state) the DG solution stays homogeneous and must follow the
// driver's stress path.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "multimaterial_common.h"

namespace solid_homogeneous
{
  /// Aluminium (PHYSICS_NOTES §8 flyer set, Mie-Gruneisen with s = 1.34) and
  /// von Mises strength, as the text inside a Material subsection.
  inline const char *const aluminium = R"(    subsection Equation of state
      set Model = Mie-Gruneisen
      subsection Mie-Gruneisen
        set Reference density   = 2785
        set Bulk sound speed    = 5328
        set Hugoniot slope      = 1.34
        set Gruneisen parameter = 2
      end
    end
    subsection Constitutive model
      set Model = von Mises
      subsection Von Mises
        set Shear modulus  = 27.6e9
        set Yield strength = 0.3e9
      end
    end
)";

  /// The state both drivers report.
  struct State
  {
    double density, pressure, equivalent_stress, plastic_strain;
  };

  /// The material-point driver's last row on @p path ("uniaxial strain" or
  /// "simple shear") at rate @p rate to @p strain in @p steps steps.
  inline State
  material_point(const std::string &path,
                 const double       rate,
                 const double       strain,
                 const unsigned int steps)
  {
    const std::string text =
      "set Driver = material point\nset Dimension = 1\nsubsection Material\n" +
      std::string(aluminium) +
      "end\nsubsection Material point\n  set Path = " + path +
      "\n  set Strain rate = " + std::to_string(rate) +
      "\n  set Maximum strain = " + std::to_string(strain) +
      "\n  set Confining strain = 0\n  set Number of steps = " +
      std::to_string(steps) +
      "\n  set Output file name = path\nend\nsubsection Output\n  set "
      "Output directory = out\nend\n";
    if (multimaterial_test::run(text) != 0)
      return {std::nan(""), std::nan(""), std::nan(""), std::nan("")};
    const auto        rows = multimaterial_test::read_csv("out/path.csv");
    const std::size_t i    = rows.rows.size() - 1;
    const double      p    = rows.get("pressure", i);
    double            s[3][3];
    const char       *names[3][3] = {{"stress_xx", "stress_xy", "stress_zx"},
                                     {"stress_xy", "stress_yy", "stress_yz"},
                                     {"stress_zx", "stress_yz", "stress_zz"}};
    double            J2          = 0.;
    for (unsigned int a = 0; a < 3; ++a)
      for (unsigned int b = 0; b < 3; ++b)
        {
          s[a][b] = rows.get(names[a][b], i) + (a == b ? p : 0.);
          J2 += 0.5 * s[a][b] * s[a][b];
        }
    return {rows.get("density", i),
            p,
            std::sqrt(3. * J2),
            rows.get("plastic_strain", i)};
  }

  /// Mean and spread (max - min) of a probe column over |coordinate| < r.
  struct Sample
  {
    double mean, spread;
  };

  inline Sample
  sample(const multimaterial_test::Table &probe,
         const std::string               &coordinate,
         const std::string               &name,
         const double                     r)
  {
    double       sum = 0., lo = 1e300, hi = -1e300;
    unsigned int n = 0;
    for (std::size_t i = 0; i < probe.rows.size(); ++i)
      if (std::abs(probe.get(coordinate, i)) < r)
        {
          const double v = probe.get(name, i);
          sum += v, ++n;
          lo = std::min(lo, v), hi = std::max(hi, v);
        }
    return {sum / n, hi - lo};
  }

  /// Prints the comparison: each DG quantity's mean within @p tolerance
  /// (relative to @p scale of that quantity) of the driver's value and
  /// uniform to the same tolerance.
  inline void
  compare(const char  *name,
          const Sample dg,
          const double driver,
          const double scale,
          const double tolerance)
  {
    const bool same    = std::abs(dg.mean - driver) < tolerance * scale;
    const bool uniform = dg.spread < tolerance * scale;
    std::printf("%s: as the material-point driver %s, uniform %s\n",
                name,
                same ? "yes" : "no",
                uniform ? "yes" : "no");
    if (std::getenv("MULTIMATERIAL_VALUES"))
      std::printf("  DG %.8g (spread %.3g), driver %.8g, scale %.3g\n",
                  dg.mean,
                  dg.spread,
                  driver,
                  scale);
  }
} // namespace solid_homogeneous
