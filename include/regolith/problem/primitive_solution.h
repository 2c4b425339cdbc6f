// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/function.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/lac/vector.h>

#include <regolith/eos/equation_of_state.h>

#include <memory>

namespace regolith::problem
{
  /// Density (kg/m^3), velocity (m/s) and pressure (Pa) at a point.
  template <int dim>
  struct PrimitiveState
  {
    double                 density = 0.;
    dealii::Tensor<1, dim> velocity;
    double                 pressure = 0.;
  };


  /**
   * A flow field given in primitive variables as a function of position and
   * time: initial conditions, inflow states and exact solutions.
   */
  template <int dim>
  class PrimitiveSolution
  {
  public:
    virtual ~PrimitiveSolution() = default;

    virtual PrimitiveState<dim>
    value(const dealii::Point<dim> &x, double time) const = 0;

    /// True if value() solves the equations for all times (an exact solution).
    virtual bool
    is_exact() const
    {
      return false;
    }
  };


  /**
   * The conserved state (rho, rho u, rho E) of a PrimitiveSolution as a
   * deal.II Function with dim + 2 components, converting with the EOS:
   * E = e(rho, p) + |u|^2/2. The Function's time is the solution's time.
   */
  template <int dim>
  class ConservedStateFunction : public dealii::Function<dim>
  {
  public:
    ConservedStateFunction(
      std::shared_ptr<const PrimitiveSolution<dim>> primitive,
      std::shared_ptr<const eos::EquationOfState>   eos,
      double                                        time = 0.)
      : dealii::Function<dim>(dim + 2, time)
      , primitive(primitive)
      , eos(eos)
    {}

    double
    value(const dealii::Point<dim> &x,
          const unsigned int        component) const override
    {
      dealii::Vector<double> w(dim + 2);
      vector_value(x, w);
      return w[component];
    }

    void
    vector_value(const dealii::Point<dim> &x,
                 dealii::Vector<double>   &w) const override
    {
      const PrimitiveState<dim> s = primitive->value(x, this->get_time());
      const double              e = eos->internal_energy(s.density, s.pressure);
      w[0]                        = s.density;
      for (unsigned int d = 0; d < dim; ++d)
        w[1 + d] = s.density * s.velocity[d];
      w[dim + 1] = s.density * (e + 0.5 * s.velocity.norm_square());
    }

  private:
    std::shared_ptr<const PrimitiveSolution<dim>> primitive;
    std::shared_ptr<const eos::EquationOfState>   eos;
  };
} // namespace regolith::problem
