// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/adaptivity/refinement_criterion.h>

namespace regolith::adaptivity
{
  /**
   * Refinement at material interfaces (multi-material runs): 1 in a cell
   * where some material's mean volume fraction is mixed (between the
   * threshold and 1 minus it) or differs from that of a face neighbour by
   * more than the threshold, else 0. With AMR this keeps the finest level
   * on a band of about one cell on each side of every interface, the
   * material boundaries of the paper's impact and standoff runs.
   */
  template <int dim>
  class InterfaceCriterion : public RefinementCriterion<dim>
  {
  public:
    /// Declares the subsection "Interface" of "Mesh refinement".
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    explicit InterfaceCriterion(dealii::ParameterHandler &prm);

    std::string
    name() const override;

    void
    compute(const AdaptationContext<dim> &context,
            dealii::Vector<float>        &indicator) const override;

  private:
    double threshold;
  };
} // namespace regolith::adaptivity
