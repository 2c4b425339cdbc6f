// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/adaptivity/refinement_criterion.h>

namespace regolith::adaptivity
{
  /**
   * Löhner's (1987) normalised second-difference indicator of density or
   * pressure, on the cell means of a cell and its face neighbours. In
   * direction d, with means u_L, u_C, u_R and centre distances h_L, h_R
   * (half the sum of the cells' extents, so hanging and periodic
   * neighbours are handled alike; a finer neighbour contributes the
   * volume-weighted mean of its children on the face),
   * \f[
   *   E_d = \frac{|g_R - g_L|}{|g_R| + |g_L| + \epsilon
   *         (|u_R| + 2|u_C| + |u_L|)/(h_L + h_R)},
   *   \quad g_R = \frac{u_R - u_C}{h_R},\; g_L = \frac{u_C - u_L}{h_L},
   * \f]
   * which is Löhner's 1D formula divided by h on a uniform mesh. The
   * indicator is max_d E_d in [0, 1]: near 1 at a jump or kink, near 0
   * where u is smooth (the second difference is small against the first)
   * or nearly constant (the noise filter epsilon). Directions in which the
   * cell touches a non-periodic boundary are skipped, since there is no
   * neighbour value to difference against. The pressure is that of the
   * mean state. Using the cell means (not the nodal values) makes the
   * indicator the same for every degree and works for degree 0 and 1.
   */
  template <int dim>
  class GradientCriterion : public RefinementCriterion<dim>
  {
  public:
    enum class Variable
    {
      density,
      pressure
    };

    /// Declares the subsection @p subsection ("Density gradient", ...).
    static void
    declare_parameters(dealii::ParameterHandler &prm,
                       const std::string        &subsection);

    GradientCriterion(Variable                  variable,
                      dealii::ParameterHandler &prm,
                      const std::string        &subsection);

    std::string
    name() const override;

    void
    compute(const AdaptationContext<dim> &context,
            dealii::Vector<float>        &indicator) const override;

  private:
    Variable variable;
    double   noise_filter;
  };
} // namespace regolith::adaptivity
