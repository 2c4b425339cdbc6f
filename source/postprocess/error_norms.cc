// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>

#include <regolith/postprocess/error_norms.h>

#include <cmath>

namespace regolith::postprocess
{
  template <int dim>
  ErrorNorms
  compute_error_norms(const dealii::Mapping<dim>            &mapping,
                      const dealii::DoFHandler<dim>         &dof_handler,
                      const dg::VectorType                  &solution,
                      const problem::PrimitiveSolution<dim> &exact,
                      const eos::EquationOfState            &eos,
                      const double                           time)
  {
    using namespace dealii;
    const unsigned int          degree = dof_handler.get_fe().degree;
    const QGauss<dim>           quadrature(degree + 2);
    FEValues<dim>               fe_values(mapping,
                            dof_handler.get_fe(),
                            quadrature,
                            update_values | update_JxW_values |
                              update_quadrature_points);
    std::vector<Vector<double>> w(quadrature.size(), Vector<double>(dim + 2));

    double l1[3] = {}, l2[3] = {}, linf[3] = {};
    solution.update_ghost_values();
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values.get_function_values(solution, w);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              const auto   s = exact.value(fe_values.quadrature_point(q), time);
              const double rho = w[q][0];
              Tensor<1, dim> u;
              for (unsigned int d = 0; d < dim; ++d)
                u[d] = w[q][1 + d] / rho;
              const double e = w[q][dim + 1] / rho - 0.5 * u.norm_square();
              const double error[3] = {std::abs(rho - s.density),
                                       (u - s.velocity).norm(),
                                       std::abs(eos.pressure(rho, e) -
                                                s.pressure)};
              for (unsigned int v = 0; v < 3; ++v)
                {
                  l1[v] += error[v] * fe_values.JxW(q);
                  l2[v] += error[v] * error[v] * fe_values.JxW(q);
                  linf[v] = std::max(linf[v], error[v]);
                }
            }
        }
    const MPI_Comm comm = dof_handler.get_communicator();
    ErrorNorms     norms;
    for (unsigned int v = 0; v < 3; ++v)
      {
        norms.values[v][0] = Utilities::MPI::sum(l1[v], comm);
        norms.values[v][1] = std::sqrt(Utilities::MPI::sum(l2[v], comm));
        norms.values[v][2] = Utilities::MPI::max(linf[v], comm);
      }
    return norms;
  }

  template ErrorNorms
  compute_error_norms(const dealii::Mapping<1> &,
                      const dealii::DoFHandler<1> &,
                      const dg::VectorType &,
                      const problem::PrimitiveSolution<1> &,
                      const eos::EquationOfState &,
                      double);
  template ErrorNorms
  compute_error_norms(const dealii::Mapping<2> &,
                      const dealii::DoFHandler<2> &,
                      const dg::VectorType &,
                      const problem::PrimitiveSolution<2> &,
                      const eos::EquationOfState &,
                      double);
  template ErrorNorms
  compute_error_norms(const dealii::Mapping<3> &,
                      const dealii::DoFHandler<3> &,
                      const dg::VectorType &,
                      const problem::PrimitiveSolution<3> &,
                      const eos::EquationOfState &,
                      double);
} // namespace regolith::postprocess
