// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

// The cell-centric Runge-Kutta stage of DGOperator
// (DGOperatorBase::apply_cell_centric_stage()): one MatrixFree::
// loop_cell_centric over the cells, each integrating its own faces.

#include <regolith/dg/dg_operator.templates.h>

namespace regolith::dg
{
  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::apply_cell_centric_stage(
    const double      time,
    const double      a_dt,
    const double      b_dt,
    const bool        first_stage,
    const bool        last_stage,
    const VectorType &input,
    VectorType       &next,
    VectorType       &solution) const
  {
    Assert(cell_centric, dealii::ExcInternalError());
    Assert(&input != &next && &input != &solution, dealii::ExcInternalError());
    evaluation_time = time;
    std::fill(rate_boundary_flux.begin(), rate_boundary_flux.end(), 0.);
    matrix_free.template loop_cell_centric<VectorType, VectorType>(
      [&](const MatrixFreeType &,
          VectorType       &dst,
          const VectorType &src,
          const CellRange  &cells) {
        local_apply_cell_centric_stage(dst,
                                       src,
                                       solution,
                                       a_dt,
                                       b_dt,
                                       first_stage,
                                       last_stage,
                                       cells);
      },
      next,
      input,
      false,
      MatrixFreeType::DataAccessOnFaces::values);
  }



  template <int dim, int k, typename System>
  void
  DGOperator<dim, k, System>::local_apply_cell_centric_stage(
    VectorType       &next,
    const VectorType &src,
    VectorType       &solution,
    const double      a_dt,
    const double      b_dt,
    const bool        first_stage,
    const bool        last_stage,
    const CellRange  &cell_range) const
  {
    CellEvaluation phi(matrix_free);
    FaceEvaluation phi_m(matrix_free, true);
    FaceEvaluation phi_p(matrix_free, false);
    MassEvaluation phi_w(matrix_free, 0, 1);
    dealii::MatrixFreeOperators::
      CellwiseInverseMassMatrix<dim, k, n_components, double, Number>
                           inverse(phi_w);
    constexpr unsigned int n_dofs = CellEvaluation::static_dofs_per_cell;
    Number *const          rate   = cell_rate.data();
    const Number           a(a_dt), b(b_dt);
    const auto             submit_m =
      [&](const unsigned int q, const StateTensor &f, const StateTensor &) {
        phi_m.submit_value(-f, q);
      };

    for (unsigned int cell = cell_range.first; cell < cell_range.second; ++cell)
      {
        // R: the faces of the cell (numerical flux out of it), then the
        // cell integral summed into them. phi keeps the cell's DoF values.
        phi.reinit(cell);
        phi.gather_evaluate(src, cell_evaluation_flags);
        for (unsigned int f = 0; f < 2 * dim; ++f)
          {
            const dealii::types::boundary_id id =
              matrix_free.get_faces_by_cells_boundary_id(cell, f)[0];
            phi_m.reinit(cell, f);
            phi_m.gather_evaluate(src, dealii::EvaluationFlags::values);
            if (id == dealii::numbers::internal_face_boundary_id)
              {
                phi_p.reinit(cell, f);
                phi_p.gather_evaluate(src, dealii::EvaluationFlags::values);
                interior_face_fluxes(phi_m, phi_p, submit_m);
              }
            else
              boundary_face_fluxes(phi_m,
                                   id,
                                   far_field_of_cell_face[cell * 2 * dim + f],
                                   matrix_free.n_active_entries_per_cell_batch(
                                     cell),
                                   submit_m);
            phi_m.integrate(dealii::EvaluationFlags::values);
            const Number *face_rate = phi_m.begin_dof_values();
            if (f == 0)
              for (unsigned int i = 0; i < n_dofs; ++i)
                rate[i] = face_rate[i];
            else
              for (unsigned int i = 0; i < n_dofs; ++i)
                rate[i] += face_rate[i];
          }
        submit_cell_flux(phi);
        phi.integrate(integration_flags(), rate, true);

        // k = M^{-1} R, then the two-register update of the cell's DoFs.
        phi_w.reinit(cell);
        apply_inverse_mass(phi_w, inverse, rate);
        if (!first_stage)
          phi_w.read_dof_values(solution);
        const Number *w =
          first_stage ? phi.begin_dof_values() : phi_w.begin_dof_values();
        Number *const w_new  = phi_w.begin_dof_values();
        Number *const r_next = phi.begin_dof_values();
        for (unsigned int i = 0; i < n_dofs; ++i)
          {
            const Number w_i = w[i], k_i = rate[i];
            w_new[i]  = w_i + b * k_i;
            r_next[i] = w_i + a * k_i;
          }
        phi_w.set_dof_values(solution);
        if (!last_stage)
          phi.set_dof_values(next);
      }
  }
} // namespace regolith::dg
