// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/postprocess/error_norms.h>

#include <optional>
#include <vector>

namespace regolith::drivers
{
  /// What a run measured, for summary.json and refinement studies.
  struct RunResult
  {
    unsigned long long n_cells = 0, n_dofs = 0;
    unsigned int       n_steps = 0, n_rk_stages = 0;
    /// Steps repeated with half the step size (Time stepping/Step retries).
    unsigned int n_step_retries = 0;
    /// Cell means whose trace materials the limiter repaired
    /// (MultiMaterialSystem::repair_mean()), retried attempts included.
    unsigned long n_repaired_means = 0;
    /// Total energy removed at energy ceilings (multi-material relax()) by
    /// the accepted steps of this run (J; J/m in 2D, J/m^2 in 1D).
    double removed_energy = 0.;
    /// Energy the Energy deposition source put in at t = 0, J.
    double deposited_energy = 0.;
    /// Time integral of the numerical flux out through the boundary, per
    /// solution component (mass, momentum, energy first), of the accepted
    /// steps: mass + its outflow stays at the initial mass, momentum + its
    /// outflow (the wall forces' impulse) at the initial momentum.
    std::vector<double> boundary_fluxes;
    double final_time = 0., wall_time = 0., time_stepping_time = 0.;
    double throughput  = 0.;
    double mass_change = 0., momentum_change = 0., energy_change = 0.;
    /// The same changes after what left through the boundary (and, for the
    /// energy, what was removed at energy ceilings) is added back: the
    /// discrete balances, round-off for a conservative scheme.
    double mass_balance = 0., momentum_balance = 0., energy_balance = 0.;
    /// Extrema of the final state over the quadrature points.
    double min_density = 0., max_density = 0., min_pressure = 0.,
           max_pressure = 0.;
    std::optional<postprocess::ErrorNorms> errors;
  };
} // namespace regolith::drivers
