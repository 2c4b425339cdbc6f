// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/mpi.h>

#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>

#include <regolith/eos/equation_of_state.h>
#include <regolith/problem/primitive_solution.h>

#include <functional>
#include <string>

namespace regolith::problem
{
  /**
   * Checks the initial condition as the user gave it, before it is projected:
   * at the Gauss points (degree + 2 per direction, those of the operator) and
   * the Gauss–Lobatto nodes of every locally owned cell, the density must be
   * finite and > 0, the velocity and pressure finite, and the specific
   * internal energy e(rho, p) admissible for @p eos. Collective: on a bad
   * point every rank throws the same InputError, which names the parameter
   * @p entry_of("Density"), ("Velocity") or ("Pressure") and the point.
   */
  template <int dim>
  void
  check_initial_state(
    const PrimitiveSolution<dim>                          &solution,
    const eos::EquationOfState                            &eos,
    const dealii::Mapping<dim>                            &mapping,
    const dealii::Triangulation<dim>                      &tria,
    unsigned int                                           degree,
    const std::function<std::string(const std::string &)> &entry_of,
    MPI_Comm                                               comm);
} // namespace regolith::problem
