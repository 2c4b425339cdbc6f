// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/base/number_types.h>

#include <cmath>
#include <string>

namespace regolith::eos
{
  /**
   * Interface of an equation of state p(rho, e) in terms of the density
   * rho (kg/m^3) and the specific internal energy e (J/kg).
   *
   * Every function works on a batch of @p n points: the DG operator calls it
   * once per cell or face batch with VectorizedNumber arrays, the finite
   * volume solver, the material-point driver and the tests with double
   * arrays. There is no virtual call per point. Concrete models are written
   * once as inline kernels and wrapped by EquationOfStateAdapter below, so
   * one formula serves every solver.
   */
  class EquationOfState
  {
  public:
    virtual ~EquationOfState() = default;

    /// Name under which the model is selected in the parameter file.
    virtual std::string
    name() const = 0;

    /// Pressure p (Pa) and sound speed c (m/s) from rho and e.
    virtual void
    pressure_and_sound_speed(unsigned int  n,
                             const double *rho,
                             const double *e,
                             double       *p,
                             double       *c) const = 0;
    virtual void
    pressure_and_sound_speed(unsigned int            n,
                             const VectorizedNumber *rho,
                             const VectorizedNumber *e,
                             VectorizedNumber       *p,
                             VectorizedNumber       *c) const = 0;

    /// Pressure p (Pa) alone, for the cell integrals of the DG operator,
    /// which need no wave speed.
    virtual void
    pressure(unsigned int            n,
             const VectorizedNumber *rho,
             const VectorizedNumber *e,
             VectorizedNumber       *p) const = 0;

    /// Specific internal energy e (J/kg) from rho and p: the inverse of p(rho,
    /// e).
    virtual void
    internal_energy(unsigned int  n,
                    const double *rho,
                    const double *p,
                    double       *e) const = 0;
    virtual void
    internal_energy(unsigned int            n,
                    const VectorizedNumber *rho,
                    const VectorizedNumber *p,
                    VectorizedNumber       *e) const = 0;

    /// Temperature (K) from rho and e; NaN where the model defines none.
    virtual void
    temperature(unsigned int  n,
                const double *rho,
                const double *e,
                double       *T) const = 0;

    /**
     * Smallest admissible specific internal energy at density rho: a state
     * is admissible when rho > 0 and e > minimum_internal_energy(rho). This is
     * what positivity limiters and the unphysical-state guard test, so that
     * models with tension are not forced to p > 0.
     */
    virtual double
    minimum_internal_energy(double rho) const = 0;

    /// Reference density (kg/m^3) used to scale tolerances; 1 for gases.
    virtual double
    reference_density() const
    {
      return 1.;
    }

    /// Convenience scalar calls.
    double
    pressure(const double rho, const double e) const
    {
      double p, c;
      pressure_and_sound_speed(1, &rho, &e, &p, &c);
      return p;
    }

    double
    sound_speed(const double rho, const double e) const
    {
      double p, c;
      pressure_and_sound_speed(1, &rho, &e, &p, &c);
      return c;
    }

    double
    internal_energy(const double rho, const double p) const
    {
      double e;
      internal_energy(1, &rho, &p, &e);
      return e;
    }

    double
    temperature(const double rho, const double e) const
    {
      double T;
      temperature(1, &rho, &e, &T);
      return T;
    }

    bool
    is_admissible(const double rho, const double e) const
    {
      return rho > 0. && std::isfinite(e) && e > minimum_internal_energy(rho);
    }
  };


  /**
   * Turns a model written as inline kernels into an EquationOfState. Model
   * provides, for Number = double and Number = VectorizedNumber,
   *
   *   template <typename Number>
   *   void evaluate(const Number &rho, const Number &e,
   *                 Number &p, Number &c) const;
   *   template <typename Number>
   *   Number internal_energy(const Number &rho, const Number &p) const;
   *
   * and for doubles
   *
   *   double temperature(double rho, double e) const;
   *   double minimum_internal_energy(double rho) const;
   *   static std::string name();
   */
  template <typename Model>
  class EquationOfStateAdapter : public EquationOfState, public Model
  {
  public:
    template <typename... Args>
    explicit EquationOfStateAdapter(Args &&...args)
      : Model(std::forward<Args>(args)...)
    {}

    std::string
    name() const override
    {
      return Model::name();
    }

    void
    pressure_and_sound_speed(const unsigned int n,
                             const double      *rho,
                             const double      *e,
                             double            *p,
                             double            *c) const override
    {
      for (unsigned int i = 0; i < n; ++i)
        Model::evaluate(rho[i], e[i], p[i], c[i]);
    }

    void
    pressure_and_sound_speed(const unsigned int      n,
                             const VectorizedNumber *rho,
                             const VectorizedNumber *e,
                             VectorizedNumber       *p,
                             VectorizedNumber       *c) const override
    {
      for (unsigned int i = 0; i < n; ++i)
        Model::evaluate(rho[i], e[i], p[i], c[i]);
    }

    void
    pressure(const unsigned int      n,
             const VectorizedNumber *rho,
             const VectorizedNumber *e,
             VectorizedNumber       *p) const override
    {
      // The sound speed is dead code here and compiled away (vectorized
      // sqrt and division have no side effects).
      for (unsigned int i = 0; i < n; ++i)
        {
          VectorizedNumber c;
          Model::evaluate(rho[i], e[i], p[i], c);
        }
    }

    void
    internal_energy(const unsigned int n,
                    const double      *rho,
                    const double      *p,
                    double            *e) const override
    {
      for (unsigned int i = 0; i < n; ++i)
        e[i] = Model::internal_energy(rho[i], p[i]);
    }

    void
    internal_energy(const unsigned int      n,
                    const VectorizedNumber *rho,
                    const VectorizedNumber *p,
                    VectorizedNumber       *e) const override
    {
      for (unsigned int i = 0; i < n; ++i)
        e[i] = Model::internal_energy(rho[i], p[i]);
    }

    void
    temperature(const unsigned int n,
                const double      *rho,
                const double      *e,
                double            *T) const override
    {
      for (unsigned int i = 0; i < n; ++i)
        T[i] = Model::temperature(rho[i], e[i]);
    }

    double
    minimum_internal_energy(const double rho) const override
    {
      return Model::minimum_internal_energy(rho);
    }

    using EquationOfState::internal_energy;
    using EquationOfState::pressure;
    using EquationOfState::temperature;
  };
} // namespace regolith::eos
