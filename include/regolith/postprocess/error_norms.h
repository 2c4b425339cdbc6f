// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>

#include <regolith/dg/dg_operator.h>
#include <regolith/problem/primitive_solution.h>

#include <array>

namespace regolith::postprocess
{
  /// L1, L2 and Linf norms of the error of density, velocity and pressure.
  struct ErrorNorms
  {
    static constexpr unsigned int n_variables        = 3;
    static constexpr const char  *names[n_variables] = {"density",
                                                        "velocity",
                                                        "pressure"};
    /// [variable][0: L1, 1: L2, 2: Linf]
    std::array<std::array<double, 3>, n_variables> values{};
  };

  /**
   * Errors against an exact solution at @p time, integrated with
   * degree + 2 Gauss points per direction on every cell; Linf is the
   * maximum over those points. The velocity error is |u_h - u|.
   */
  template <int dim>
  ErrorNorms
  compute_error_norms(const dealii::Mapping<dim>            &mapping,
                      const dealii::DoFHandler<dim>         &dof_handler,
                      const dg::VectorType                  &solution,
                      const problem::PrimitiveSolution<dim> &exact,
                      const eos::EquationOfState            &eos,
                      double                                 time);
} // namespace regolith::postprocess
