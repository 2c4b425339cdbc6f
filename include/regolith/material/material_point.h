// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/tensor.h>

#include <regolith/material/constitutive_model.h>

namespace regolith::material
{
  /**
   * One material point driven by a prescribed velocity gradient: the
   * kinematics fix the density (rho_new = rho/det F, F the Cayley step of
   * elastic_distortion.h), and the energy closes by the stress work
   * \f$\Delta e = \tfrac12(\sigma_n + \sigma_{n+1}) : D\Delta t\,
   * \tfrac12(v_n + v_{n+1})\f$, solved by fixed-point iteration to round-off
   * (for uniaxial strain this is the trapezoidal rule in v, the same as the
   * Rankine-Hugoniot energy jump). The accumulated work is kept so that the
   * energy balance can be checked.
   */
  class MaterialPoint
  {
  public:
    MaterialPoint(const ConstitutiveModel &model, const PointState &initial);

    /// Advance by one step of constant @p L (1/s) and length @p dt (s).
    void
    advance(const dealii::Tensor<2, 3> &L, double dt);

    const PointState &
    state() const
    {
      return current;
    }

    const PointResponse &
    response() const
    {
      return current_response;
    }

    /// Time since the start, s.
    double
    time() const
    {
      return t;
    }

    /// Stress work per unit mass since the start, J/kg.
    double
    work() const
    {
      return accumulated_work;
    }

    /// Largest number of fixed-point passes any step needed.
    unsigned int
    max_energy_iterations() const
    {
      return max_iterations;
    }

  private:
    const ConstitutiveModel *model;
    PointState               current;
    PointResponse            current_response;
    double                   t                = 0.;
    double                   accumulated_work = 0.;
    unsigned int             max_iterations   = 0;
  };
} // namespace regolith::material
