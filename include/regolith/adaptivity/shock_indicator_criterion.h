// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/adaptivity/refinement_criterion.h>

namespace regolith::adaptivity
{
  /**
   * The shock-capturing indicator as a refinement criterion: the blending
   * factor alpha of the last limit() (Hennemann et al. 2021, the modal
   * energy of rho p), divided by its maximum alpha_max, so a fully blended
   * cell gets 1 and a smooth one 0. Needs `Shock capturing/Indicator
   * blending = true` and degree >= 2: at degree 1 the second term of
   * Hennemann's eq. 36 (the energy of the modes of degree k - 1 = 0 over
   * that of the modes up to k - 1) is 1 in every cell, so every cell is
   * fully blended and would be refined.
   */
  template <int dim>
  class ShockIndicatorCriterion : public RefinementCriterion<dim>
  {
  public:
    ShockIndicatorCriterion(const dg::LimiterSettings &limiter,
                            unsigned int               degree);

    std::string
    name() const override;

    void
    compute(const AdaptationContext<dim> &context,
            dealii::Vector<float>        &indicator) const override;

  private:
    double alpha_max;
  };
} // namespace regolith::adaptivity
