// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/adaptivity/shock_indicator_criterion.h>
#include <regolith/base/exceptions.h>

namespace regolith::adaptivity
{
  template <int dim>
  ShockIndicatorCriterion<dim>::ShockIndicatorCriterion(
    const dg::LimiterSettings &limiter,
    const unsigned int         degree)
    : alpha_max(limiter.alpha_max)
  {
    check_input(degree >= 1,
                "Mesh refinement/Criteria",
                "'shock indicator' needs Discretization/Polynomial degree "
                ">= 1 (degree 0 has no modal indicator)");
    check_input(limiter.shock_capturing && limiter.alpha_max > 0.,
                "Mesh refinement/Criteria",
                "'shock indicator' needs Shock capturing/Indicator blending "
                "= true and a Maximum blending factor > 0");
  }



  template <int dim>
  std::string
  ShockIndicatorCriterion<dim>::name() const
  {
    return "shock indicator";
  }



  template <int dim>
  void
  ShockIndicatorCriterion<dim>::compute(const AdaptationContext<dim> &context,
                                        dealii::Vector<float> &indicator) const
  {
    const dealii::Vector<float> &alpha = context.op.blending_factors();
    for (const auto &cell :
         context.dof_handler.get_triangulation().active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const unsigned int i = cell->active_cell_index();
          indicator[i] = static_cast<float>(std::min(1., alpha[i] / alpha_max));
        }
  }

  template class ShockIndicatorCriterion<1>;
  template class ShockIndicatorCriterion<2>;
  template class ShockIndicatorCriterion<3>;
} // namespace regolith::adaptivity
