// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/material/point_state.h>

#include <string>

namespace regolith::material
{
  /**
   * Interface of a pointwise constitutive update: state in, kinematics and
   * the end-of-step density and energy in, state and Cauchy stress out.
   *
   * The caller owns the conservation laws: it supplies the density and the
   * specific internal energy at the end of the step (the DG solver from its
   * solution, the material-point driver from the prescribed path and the
   * stress work). Like the EOS, the interface is batched: one virtual call
   * per batch of points; the models are inline kernels wrapped by
   * ConstitutiveModelAdapter, and they neither allocate nor call virtual
   * functions per point.
   */
  class ConstitutiveModel
  {
  public:
    virtual ~ConstitutiveModel() = default;

    /// Name under which the model is selected in the parameter file.
    virtual std::string
    name() const = 0;

    /**
     * Initial state at temperature @p T (K) with the model's initial
     * porosity. With @p stress_free the solid density is chosen such that
     * the solid pressure vanishes (thermal expansion), otherwise it is the
     * EOS reference density.
     */
    virtual PointState
    initial_state(double T, bool stress_free) const = 0;

    /// Advance @p n points by one step.
    virtual void
    update(unsigned int      n,
           const Kinematics *kinematics,
           const double     *density,
           const double     *internal_energy,
           PointState       *state,
           PointResponse    *response) const = 0;

    /// Response of a state without changing it (zero step).
    PointResponse
    response(const PointState &state) const
    {
      PointState    copy = state;
      PointResponse r;
      Kinematics    k;
      update(1, &k, &state.density, &state.internal_energy, &copy, &r);
      return r;
    }

    /// Scalar convenience call.
    void
    update(const Kinematics &kinematics,
           const double      density,
           const double      internal_energy,
           PointState       &state,
           PointResponse    &response) const
    {
      update(1, &kinematics, &density, &internal_energy, &state, &response);
    }
  };


  /**
   * Turns a model written as inline kernels into a ConstitutiveModel. Model
   * provides static name(), initial_state(T, stress_free) and
   *   void update_point(const Kinematics &, double rho, double e,
   *                     PointState &, PointResponse &) const;
   */
  template <typename Model>
  class ConstitutiveModelAdapter : public ConstitutiveModel, public Model
  {
  public:
    template <typename... Args>
    explicit ConstitutiveModelAdapter(Args &&...args)
      : Model(std::forward<Args>(args)...)
    {}

    std::string
    name() const override
    {
      return Model::name();
    }

    PointState
    initial_state(const double T, const bool stress_free) const override
    {
      return Model::initial_state(T, stress_free);
    }

    void
    update(const unsigned int n,
           const Kinematics  *kinematics,
           const double      *density,
           const double      *internal_energy,
           PointState        *state,
           PointResponse     *response) const override
    {
      for (unsigned int i = 0; i < n; ++i)
        Model::update_point(kinematics[i],
                            density[i],
                            internal_energy[i],
                            state[i],
                            response[i]);
    }

    using ConstitutiveModel::update;
  };
} // namespace regolith::material
