// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/adaptivity/gradient_criterion.h>
#include <regolith/adaptivity/interface_criterion.h>
#include <regolith/adaptivity/refinement_criterion.h>
#include <regolith/adaptivity/shock_indicator_criterion.h>
#include <regolith/base/exceptions.h>

namespace regolith::adaptivity
{
  std::string
  refinement_criterion_names()
  {
    return "density gradient|pressure gradient|shock indicator|interface";
  }



  template <int dim>
  void
  declare_refinement_criteria_parameters(dealii::ParameterHandler &prm)
  {
    GradientCriterion<dim>::declare_parameters(prm, "Density gradient");
    GradientCriterion<dim>::declare_parameters(prm, "Pressure gradient");
    InterfaceCriterion<dim>::declare_parameters(prm);
  }



  template <int dim>
  std::unique_ptr<RefinementCriterion<dim>>
  create_refinement_criterion(const std::string         &name,
                              dealii::ParameterHandler  &prm,
                              const dg::LimiterSettings &limiter,
                              const unsigned int         degree)
  {
    using Gradient = GradientCriterion<dim>;
    if (name == "density gradient")
      return std::make_unique<Gradient>(Gradient::Variable::density,
                                        prm,
                                        "Density gradient");
    if (name == "pressure gradient")
      return std::make_unique<Gradient>(Gradient::Variable::pressure,
                                        prm,
                                        "Pressure gradient");
    if (name == "interface")
      return std::make_unique<InterfaceCriterion<dim>>(prm);
    if (name == "shock indicator")
      return std::make_unique<ShockIndicatorCriterion<dim>>(limiter, degree);
    check_input(false,
                "Mesh refinement/Criteria",
                "unknown criterion '" + name + "'; expected one of " +
                  refinement_criterion_names());
    return nullptr;
  }

#define REGOLITH_INSTANTIATE(dim)                               \
  template void declare_refinement_criteria_parameters<dim>(    \
    dealii::ParameterHandler &);                                \
  template std::unique_ptr<RefinementCriterion<dim>>            \
  create_refinement_criterion<dim>(const std::string &,         \
                                   dealii::ParameterHandler &,  \
                                   const dg::LimiterSettings &, \
                                   unsigned int);
  REGOLITH_INSTANTIATE(1)
  REGOLITH_INSTANTIATE(2)
  REGOLITH_INSTANTIATE(3)
#undef REGOLITH_INSTANTIATE
} // namespace regolith::adaptivity
