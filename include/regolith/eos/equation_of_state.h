// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/base/number_types.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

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

    /// The same at @p n batched densities (one virtual call per batch).
    virtual void
    minimum_internal_energy(unsigned int            n,
                            const VectorizedNumber *rho,
                            VectorizedNumber       *e_min) const = 0;

    /**
     * Raises the sound speeds @p c of @p n states to
     * \f$\max(c, |p| / (\rho\sqrt{2(e - e_{min}(\rho))}))\f$, a speed
     * \f$\lambda\f$ for which the Lax–Friedrichs states
     * \f$w \pm F(w)/\lambda\f$ keep \f$\rho e - \rho e_{min} \ge 0\f$ when
     * \f$\lambda \ge |u| +\f$ that speed: one line of algebra gives
     * \f$\rho' e' = (1 - u/\lambda)\rho e - p^2/(2\rho\lambda^2(1 -
     * u/\lambda))\f$ for any EOS (Zhang & Shu 2010, §2.3, there for an ideal
     * gas), exact for a constant \f$e_{min}\f$. For the ideal gas the sound
     * speed is always larger (\f$c^2 = \gamma(\gamma-1)e \ge
     * (\gamma-1)^2e/2\f$, so it does nothing here); for a stiffened gas only
     * while \f$p > -0.62\pi\f$ (\f$\gamma = 4.4\f$), and for solids not near
     * the cold curve, where p is large and e small.
     */
    virtual void
    positivity_wave_speed(unsigned int            n,
                          const VectorizedNumber *rho,
                          const VectorizedNumber *e,
                          const VectorizedNumber *p,
                          VectorizedNumber       *c) const = 0;
    virtual void
    positivity_wave_speed(unsigned int  n,
                          const double *rho,
                          const double *e,
                          const double *p,
                          double       *c) const = 0;

    /// Reference density (kg/m^3): a solid's rho0, where its cold energy is
    /// least (MaterialList::energy_floor()); 1 for gases.
    virtual double
    reference_density() const
    {
      return 1.;
    }

    /// Whether the material is condensed (a solid with a reference density
    /// rho0, reference_density()) rather than a gas.
    virtual bool
    is_condensed() const
    {
      return false;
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
   *   static constexpr bool sound_speed_bounds_positivity;
   *
   * (the last true if c >= |p| / (rho sqrt(2 (e - e_min))) holds for every
   * admissible state, see positivity_wave_speed()).
   */
  /// Whether a model has a reference density member rho0.
  template <typename Model, typename = void>
  struct has_reference_density : std::false_type
  {};
  template <typename Model>
  struct has_reference_density<Model, std::void_t<decltype(Model::rho0)>>
    : std::true_type
  {};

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

    /// rho0 for the models that have one (solids), else 1.
    double
    reference_density() const override
    {
      if constexpr (has_reference_density<Model>::value)
        return Model::rho0;
      else
        return 1.;
    }

    bool
    is_condensed() const override
    {
      return has_reference_density<Model>::value;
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

    void
    minimum_internal_energy(const unsigned int      n,
                            const VectorizedNumber *rho,
                            VectorizedNumber       *e_min) const override
    {
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int v = 0; v < VectorizedNumber::size(); ++v)
          e_min[i][v] = Model::minimum_internal_energy(rho[i][v]);
    }

    void
    positivity_wave_speed(const unsigned int      n,
                          const VectorizedNumber *rho,
                          const VectorizedNumber *e,
                          const VectorizedNumber *p,
                          VectorizedNumber       *c) const override
    {
      if constexpr (!Model::sound_speed_bounds_positivity)
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int v = 0; v < VectorizedNumber::size(); ++v)
            c[i][v] = raised_speed(rho[i][v], e[i][v], p[i][v], c[i][v]);
    }

    void
    positivity_wave_speed(const unsigned int n,
                          const double      *rho,
                          const double      *e,
                          const double      *p,
                          double            *c) const override
    {
      if constexpr (!Model::sound_speed_bounds_positivity)
        for (unsigned int i = 0; i < n; ++i)
          c[i] = raised_speed(rho[i], e[i], p[i], c[i]);
    }

    using EquationOfState::internal_energy;
    using EquationOfState::pressure;
    using EquationOfState::temperature;

  private:
    double
    raised_speed(const double rho,
                 const double e,
                 const double p,
                 const double c) const
    {
      const double margin = e - Model::minimum_internal_energy(rho);
      return margin > 0. ?
               std::max(c, std::abs(p) / (rho * std::sqrt(2. * margin))) :
               c;
    }
  };
} // namespace regolith::eos
