// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/dg/limiter_settings.h>

namespace regolith::dg
{
  void
  LimiterSettings::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii;
    prm.enter_subsection("Shock capturing");
    prm.declare_entry("Indicator blending",
                      "false",
                      Patterns::Bool(),
                      "Pull cells flagged by the modal-energy indicator of "
                      "Hennemann et al. (2021) towards their mean (degree "
                      ">= 1).");
    prm.declare_entry("Maximum blending factor",
                      "0.05",
                      Patterns::Double(0., 1.),
                      "alpha_max in [0, 1]: the largest weight of the cell "
                      "mean, applied after every stage (so 0.05 already "
                      "damps a flagged cell strongly within a few steps).");
    prm.declare_entry("Minimum blending factor",
                      "0.001",
                      Patterns::Double(0., 1.),
                      "alpha below this is set to 0, in [0, 1].");
    prm.declare_entry("Positivity limiter",
                      "false",
                      Patterns::Bool(),
                      "Zhang-Shu scaling towards the cell mean so that "
                      "density and internal energy stay admissible at the "
                      "points the guard checks; with SSP RK3 and the local "
                      "Lax-Friedrichs flux the cell means then stay "
                      "admissible (the time step also obeys the Zhang-Shu "
                      "condition), see doc/user_guide.md.");
    prm.declare_entry("Local density bounds",
                      "false",
                      Patterns::Bool(),
                      "Keep the density at those points within the smallest "
                      "and largest mean density of the cell and its face "
                      "neighbours (a local maximum principle): no new "
                      "density extrema at discontinuities. Stiff solids need "
                      "it at free surfaces, where an overshoot of 1e-3 in "
                      "density is a pressure of 1e-3 times the bulk modulus. "
                      "It clips smooth extrema to first order: leave it off "
                      "for smooth flows.");
    prm.leave_subsection();
  }


  void
  LimiterSettings::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Shock capturing");
    shock_capturing = prm.get_bool("Indicator blending");
    alpha_max       = prm.get_double("Maximum blending factor");
    alpha_min       = prm.get_double("Minimum blending factor");
    positivity      = prm.get_bool("Positivity limiter");
    density_bounds  = prm.get_bool("Local density bounds");
    prm.leave_subsection();
    check_input(alpha_min <= alpha_max,
                "Shock capturing/Minimum blending factor",
                "must not exceed the Maximum blending factor");
  }
} // namespace regolith::dg
