// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/geometry_info.h>

#include <deal.II/grid/tria.h>

#include <regolith/adaptivity/gradient_criterion.h>
#include <regolith/base/exceptions.h>
#include <regolith/physics/conserved_state.h>

#include <cmath>
#include <functional>

namespace regolith::adaptivity
{
  template <int dim>
  void
  GradientCriterion<dim>::declare_parameters(dealii::ParameterHandler &prm,
                                             const std::string &subsection)
  {
    prm.enter_subsection(subsection);
    prm.declare_entry("Noise filter",
                      "0.01",
                      dealii::Patterns::Double(0.),
                      "epsilon in Loehner's indicator, >= 0: differences "
                      "below about epsilon times the local value count as "
                      "smooth (Loehner 1987 and FLASH use 0.01).");
    prm.leave_subsection();
  }



  template <int dim>
  GradientCriterion<dim>::GradientCriterion(const Variable            variable,
                                            dealii::ParameterHandler &prm,
                                            const std::string &subsection)
    : variable(variable)
  {
    prm.enter_subsection(subsection);
    noise_filter = prm.get_double("Noise filter");
    prm.leave_subsection();
  }



  template <int dim>
  std::string
  GradientCriterion<dim>::name() const
  {
    return variable == Variable::density ? "density gradient" :
                                           "pressure gradient";
  }



  template <int dim>
  void
  GradientCriterion<dim>::compute(const AdaptationContext<dim> &context,
                                  dealii::Vector<float>        &indicator) const
  {
    using namespace dealii;
    using cell_iterator = typename Triangulation<dim>::cell_iterator;

    auto value = [&](const cell_iterator &cell) {
      const auto &w = context.cell_means[cell->active_cell_index()];
      if (variable == Variable::density)
        return w[0];
      return context.eos.pressure(w[0],
                                  physics::specific_internal_energy<dim>(
                                    &w[0]));
    };

    // The mean and extent in direction d of the cells across face f of
    // cell, seen from the face: a finer neighbour gives the
    // volume-weighted mean of its active descendants on the face.
    struct Side
    {
      double u = 0., h = 0.;
    };
    std::function<void(const cell_iterator &,
                       unsigned int,
                       unsigned int,
                       double &,
                       double &,
                       double &)>
      accumulate = [&](const cell_iterator &cell,
                       const unsigned int   face,
                       const unsigned int   d,
                       double              &sum_u,
                       double              &sum_h,
                       double              &sum_v) {
        if (!cell->has_children())
          {
            const double v = cell->measure();
            sum_u += v * value(cell);
            sum_h += v * cell->extent_in_direction(d);
            sum_v += v;
            return;
          }
        for (unsigned int s = 0; s < GeometryInfo<dim>::max_children_per_face;
             ++s)
          accumulate(cell->child(GeometryInfo<dim>::child_cell_on_face(
                       RefinementCase<dim>::isotropic_refinement,
                       face,
                       s)),
                     face,
                     d,
                     sum_u,
                     sum_h,
                     sum_v);
      };
    auto side = [&](const cell_iterator &cell,
                    const unsigned int   f,
                    const unsigned int   d,
                    Side                &result) {
      const bool periodic = cell->has_periodic_neighbor(f);
      if (cell->at_boundary(f) && !periodic)
        return false;
      const cell_iterator neighbor =
        periodic ? cell->periodic_neighbor(f) : cell->neighbor(f);
      const unsigned int neighbor_face = periodic ?
                                           cell->periodic_neighbor_face_no(f) :
                                           cell->neighbor_face_no(f);
      double             sum_u = 0., sum_h = 0., sum_v = 0.;
      accumulate(neighbor, neighbor_face, d, sum_u, sum_h, sum_v);
      result.u = sum_u / sum_v;
      result.h = 0.5 * (cell->extent_in_direction(d) + sum_h / sum_v);
      return true;
    };

    for (const auto &cell :
         context.dof_handler.get_triangulation().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const double u_c = value(cell);
          double       e   = 0.;
          for (unsigned int d = 0; d < dim; ++d)
            {
              Side left, right;
              if (!side(cell, 2 * d, d, left) ||
                  !side(cell, 2 * d + 1, d, right))
                continue;
              const double g_l = (u_c - left.u) / left.h;
              const double g_r = (right.u - u_c) / right.h;
              const double denominator =
                std::abs(g_r) + std::abs(g_l) +
                noise_filter *
                  (std::abs(right.u) + 2. * std::abs(u_c) + std::abs(left.u)) /
                  (left.h + right.h);
              if (denominator > 0.)
                e = std::max(e, std::abs(g_r - g_l) / denominator);
            }
          indicator[cell->active_cell_index()] = static_cast<float>(e);
        }
  }

  template class GradientCriterion<1>;
  template class GradientCriterion<2>;
  template class GradientCriterion<3>;
} // namespace regolith::adaptivity
