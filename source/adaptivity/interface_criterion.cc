// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/geometry_info.h>

#include <deal.II/grid/tria.h>

#include <regolith/adaptivity/interface_criterion.h>

#include <algorithm>

namespace regolith::adaptivity
{
  template <int dim>
  void
  InterfaceCriterion<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Interface");
    prm.declare_entry("Volume fraction jump",
                      "0.01",
                      dealii::Patterns::Double(0., 0.5),
                      "In [0, 0.5]: a cell is refined where a material's "
                      "mean volume fraction lies between this and 1 minus "
                      "this, or differs from a face neighbour's by more.");
    prm.leave_subsection();
  }



  template <int dim>
  InterfaceCriterion<dim>::InterfaceCriterion(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Interface");
    threshold = prm.get_double("Volume fraction jump");
    prm.leave_subsection();
  }



  template <int dim>
  std::string
  InterfaceCriterion<dim>::name() const
  {
    return "interface";
  }



  template <int dim>
  void
  InterfaceCriterion<dim>::compute(const AdaptationContext<dim> &context,
                                   dealii::Vector<float> &indicator) const
  {
    using namespace dealii;
    const unsigned int n_materials = context.n_materials;
    const auto        &fractions   = context.volume_fraction_means;
    for (const auto &cell :
         context.dof_handler.get_triangulation().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const auto &own   = fractions[cell->active_cell_index()];
          bool        flag  = false;
          auto        check = [&](const auto &other) {
            for (unsigned int m = 0; m < n_materials; ++m)
              flag = flag || std::abs(other[m] - own[m]) > threshold;
          };
          for (unsigned int m = 0; m < n_materials; ++m)
            flag = flag || (own[m] > threshold && own[m] < 1. - threshold);
          for (const unsigned int f : cell->face_indices())
            {
              const bool periodic = cell->has_periodic_neighbor(f);
              if (cell->at_boundary(f) && !periodic)
                continue;
              const auto neighbor =
                periodic ? cell->periodic_neighbor(f) : cell->neighbor(f);
              if (!neighbor->has_children())
                {
                  check(fractions[neighbor->active_cell_index()]);
                  continue;
                }
              // A finer neighbour (one level: the mesh is 2:1 balanced).
              const unsigned int face = periodic ?
                                          cell->periodic_neighbor_face_no(f) :
                                          cell->neighbor_face_no(f);
              for (unsigned int s = 0;
                   s < GeometryInfo<dim>::max_children_per_face;
                   ++s)
                {
                  const auto child =
                    neighbor->child(GeometryInfo<dim>::child_cell_on_face(
                      RefinementCase<dim>::isotropic_refinement,
                      face,
                      s));
                  if (child->is_active())
                    check(fractions[child->active_cell_index()]);
                }
            }
          indicator[cell->active_cell_index()] = flag ? 1.f : 0.f;
        }
  }

  template class InterfaceCriterion<1>;
  template class InterfaceCriterion<2>;
  template class InterfaceCriterion<3>;
} // namespace regolith::adaptivity
