// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

namespace regolith::material
{
  /**
   * Everything a constitutive model carries at one point (quadrature point or
   * material point). The history variables move with the material; in the DG
   * solver they become advected fields. SI units.
   */
  struct PointState
  {
    /// Bulk density rho = (1 - phi) rho_s (paper eq. 6), kg/m^3.
    double density = 0.;
    /// Specific internal energy incl. stored elastic energy, J/kg.
    double internal_energy = 0.;
    /// Porosity phi (paper eq. 3), [0, 1).
    double porosity = 0.;
    /// Breakage B (paper eq. 10a), [0, b].
    double breakage = 0.;
    /// Equivalent plastic (distortional) strain, integral of Gamma dt.
    double plastic_strain = 0.;
    /// Accumulated compaction strain, integral of -dphi/(1 - phi).
    double compaction_strain = 0.;
    /// Bulk volumetric strain ln(V/V0) (< 0 in compression; epsilon-alpha).
    double volumetric_strain = 0.;
    /// Unimodular elastic distortion B'_e (paper eqs. 7-8), det = 1.
    dealii::SymmetricTensor<2, 3> distortion =
      dealii::unit_symmetric_tensor<3>();
    /// Accumulated dissipation, J/kg.
    double dissipation = 0.;
  };

  /// The prescribed motion over one step.
  struct Kinematics
  {
    /// Velocity gradient L = grad v, 1/s (constant over the step).
    dealii::Tensor<2, 3> velocity_gradient;
    /// Step length, s.
    double time_step = 0.;
  };

  /// What a model returns at the end of a step (nothing here is history).
  struct PointResponse
  {
    /// Cauchy stress, Pa, tension positive: sigma = -P I + T'.
    dealii::SymmetricTensor<2, 3> stress;
    /// Pressure P = -tr(sigma)/3, Pa.
    double pressure = 0.;
    /// Solid (grain) pressure P_s, Pa.
    double solid_pressure = 0.;
    /// Solid density rho_s = rho/(1 - phi), kg/m^3.
    double solid_density = 0.;
    /// Longitudinal wave-speed bound sqrt(c_s^2 + 4G/(3 rho)), m/s.
    double sound_speed = 0.;
    /// Current shear modulus, Pa.
    double shear_modulus = 0.;
    /// Current yield stress, Pa.
    double yield_stress = 0.;
    /// Temperature, K.
    double temperature = 0.;
    /// Melt indicator in [0, 1].
    double melt_fraction = 0.;
    /// Stored elastic (distortional) energy per unit mass, J/kg.
    double stored_energy = 0.;
    /// Dissipation of this step, J/kg (>= 0 by construction).
    double dissipation_increment = 0.;
  };
} // namespace regolith::material
