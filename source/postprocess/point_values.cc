// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/bounding_box.h>
#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature.h>

#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <regolith/postprocess/point_values.h>

namespace regolith::postprocess
{
  template <int dim, typename VectorType>
  std::vector<std::vector<double>>
  point_values(const dealii::Mapping<dim>            &mapping,
               const dealii::DoFHandler<dim>         &dofs,
               const VectorType                      &vector,
               const std::vector<dealii::Point<dim>> &points)
  {
    using namespace dealii;
    const unsigned int n = dofs.get_fe().n_components();
    // Per point: the sums of the components over the cells holding it,
    // then the number of those cells.
    std::vector<double>       sums(points.size() * (n + 1), 0.);
    std::vector<Point<dim>>   unit;
    std::vector<unsigned int> which;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          // A tolerance of 1e-10 cell sizes: a point on a face belongs to
          // the cells on both sides despite round-off.
          BoundingBox<dim> box = cell->bounding_box();
          const double     eps = 1e-10 * cell->diameter();
          box.extend(eps);
          unit.clear();
          which.clear();
          for (unsigned int i = 0; i < points.size(); ++i)
            if (box.point_inside(points[i]))
              {
                Point<dim> p;
                try
                  {
                    p = mapping.transform_real_to_unit_cell(cell, points[i]);
                  }
                catch (const typename Mapping<dim>::ExcTransformationFailed &)
                  {
                    continue;
                  }
                if (GeometryInfo<dim>::is_inside_unit_cell(p, 1e-10))
                  {
                    unit.push_back(GeometryInfo<dim>::project_to_unit_cell(p));
                    which.push_back(i);
                  }
              }
          if (unit.empty())
            continue;
          FEValues<dim> values(mapping,
                               dofs.get_fe(),
                               Quadrature<dim>(unit),
                               update_values);
          values.reinit(cell);
          std::vector<Vector<double>> at(unit.size(), Vector<double>(n));
          values.get_function_values(vector, at);
          for (unsigned int k = 0; k < unit.size(); ++k)
            {
              double *sum = &sums[which[k] * (n + 1)];
              for (unsigned int c = 0; c < n; ++c)
                sum[c] += at[k][c];
              sum[n] += 1.;
            }
        }
    Utilities::MPI::sum(ArrayView<const double>(sums),
                        dofs.get_communicator(),
                        ArrayView<double>(sums));
    std::vector<std::vector<double>> result(points.size());
    for (unsigned int i = 0; i < points.size(); ++i)
      {
        const double *sum   = &sums[i * (n + 1)];
        const double  count = sum[n];
        if (count > 0.)
          for (unsigned int c = 0; c < n; ++c)
            result[i].push_back(sum[c] / count);
      }
    return result;
  }

#define REGOLITH_INSTANTIATE(dim)                               \
  template std::vector<std::vector<double>> point_values(       \
    const dealii::Mapping<dim> &,                               \
    const dealii::DoFHandler<dim> &,                            \
    const dealii::LinearAlgebra::distributed::Vector<double> &, \
    const std::vector<dealii::Point<dim>> &);                   \
  template std::vector<std::vector<double>> point_values(       \
    const dealii::Mapping<dim> &,                               \
    const dealii::DoFHandler<dim> &,                            \
    const dealii::TrilinosWrappers::MPI::Vector &,              \
    const std::vector<dealii::Point<dim>> &);
  REGOLITH_INSTANTIATE(1)
  REGOLITH_INSTANTIATE(2)
  REGOLITH_INSTANTIATE(3)
#undef REGOLITH_INSTANTIATE
} // namespace regolith::postprocess
