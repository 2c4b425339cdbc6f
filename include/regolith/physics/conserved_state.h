// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/tensor.h>

namespace regolith::physics
{
  /**
   * Layout of the conserved state vector, the same in every solver:
   *
   *   w = (rho, rho u_1, ..., rho u_dim, rho E, rho q_1, ..., rho q_m)
   *
   * with E = e + |u|^2/2 the specific total energy. The components past the
   * energy are quantities carried with the material (later: volume fractions,
   * partial densities and energies, porosity, breakage, elastic distortion);
   * the transport part of the equations treats them as conserved densities
   * advected with u, and constitutive models update them at quadrature
   * points. With m = 0 these are the compressible Euler equations.
   */
  template <int dim, int n_components_ = dim + 2>
  struct ConservedState
  {
    static_assert(n_components_ >= dim + 2, "need at least rho, rho u, rho E");

    static constexpr unsigned int n_components      = n_components_;
    static constexpr unsigned int density           = 0;
    static constexpr unsigned int first_momentum    = 1;
    static constexpr unsigned int energy            = dim + 1;
    static constexpr unsigned int first_transported = dim + 2;
  };


  /// Velocity u = (rho u)/rho.
  template <int dim, int n_comp, typename Number>
  inline dealii::Tensor<1, dim, Number>
  velocity(const dealii::Tensor<1, n_comp, Number> &w)
  {
    const Number                   inverse_density = Number(1.) / w[0];
    dealii::Tensor<1, dim, Number> u;
    for (unsigned int d = 0; d < dim; ++d)
      u[d] = w[1 + d] * inverse_density;
    return u;
  }


  /// Specific internal energy e = E/rho - |u|^2/2.
  template <int dim, int n_comp, typename Number>
  inline Number
  specific_internal_energy(const dealii::Tensor<1, n_comp, Number> &w)
  {
    const Number inverse_density = Number(1.) / w[0];
    Number       kinetic         = Number();
    for (unsigned int d = 0; d < dim; ++d)
      kinetic += w[1 + d] * w[1 + d];
    return (w[dim + 1] - Number(0.5) * kinetic * inverse_density) *
           inverse_density;
  }

  /// The same at one point stored as double[n_components] (the one place
  /// the pointwise internal energy of the diagnostics is computed).
  template <int dim>
  inline double
  specific_internal_energy(const double *w)
  {
    double kinetic = 0.;
    for (unsigned int d = 0; d < dim; ++d)
      kinetic += w[1 + d] * w[1 + d];
    return (w[dim + 1] - 0.5 * kinetic / w[0]) / w[0];
  }


  /**
   * Physical flux F(w) of the Euler equations with transported quantities:
   * F = (rho u, rho u u^T + p I, (rho E + p) u, rho q u).
   */
  template <int dim, int n_comp, typename Number>
  inline dealii::Tensor<1, n_comp, dealii::Tensor<1, dim, Number>>
  euler_flux(const dealii::Tensor<1, n_comp, Number> &w,
             const dealii::Tensor<1, dim, Number>    &u,
             const Number                            &p)
  {
    dealii::Tensor<1, n_comp, dealii::Tensor<1, dim, Number>> flux;
    for (unsigned int d = 0; d < dim; ++d)
      {
        flux[0][d] = w[1 + d];
        for (unsigned int e = 0; e < dim; ++e)
          flux[1 + e][d] = w[1 + e] * u[d];
        flux[1 + d][d] += p;
        flux[dim + 1][d] = u[d] * (w[dim + 1] + p);
        for (unsigned int k = dim + 2; k < n_comp; ++k)
          flux[k][d] = w[k] * u[d];
      }
    return flux;
  }


  /// The same with the velocity computed from @p w.
  template <int dim, int n_comp, typename Number>
  inline dealii::Tensor<1, n_comp, dealii::Tensor<1, dim, Number>>
  euler_flux(const dealii::Tensor<1, n_comp, Number> &w, const Number &p)
  {
    return euler_flux<dim>(w, velocity<dim>(w), p);
  }


  /// Normal flux F(w) n.
  template <int dim, int n_comp, typename Number>
  inline dealii::Tensor<1, n_comp, Number>
  euler_normal_flux(const dealii::Tensor<1, n_comp, Number> &w,
                    const Number                            &p,
                    const dealii::Tensor<1, dim, Number>    &normal)
  {
    const Number u_n = (velocity<dim>(w)) * normal;

    dealii::Tensor<1, n_comp, Number> flux;
    flux[0] = w[0] * u_n;
    for (unsigned int d = 0; d < dim; ++d)
      flux[1 + d] = w[1 + d] * u_n + p * normal[d];
    flux[dim + 1] = (w[dim + 1] + p) * u_n;
    for (unsigned int k = dim + 2; k < n_comp; ++k)
      flux[k] = w[k] * u_n;
    return flux;
  }
} // namespace regolith::physics
