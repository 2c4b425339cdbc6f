// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <regolith/eos/equation_of_state.h>
#include <regolith/material/constitutive_model.h>
#include <regolith/material/melt_curves.h>
#include <regolith/material/thermal_model.h>

#include <memory>
#include <string>

namespace regolith::material
{
  /**
   * Declares, in the current subsection ("Material"), everything but the
   * equation of state (declared by eos::declare_parameters() in its own
   * subsection "Equation of state"): subsection "Thermal model" (with
   * "Melt curves") and subsection "Constitutive model" (Model = hydrodynamic
   * | von Mises | P-alpha | epsilon-alpha | breakage, one subsection each).
   */
  void
  declare_parameters(dealii::ParameterHandler &prm);

  /// Names of the constitutive models, in the order of the selection.
  std::string
  constitutive_model_names();

  /**
   * A material: solid EOS, thermal model, melt curves and the constitutive
   * model built on them. The constitutive model refers to the EOS, so a
   * Material is not copyable.
   */
  class Material
  {
  public:
    Material(std::unique_ptr<eos::EquationOfState> eos,
             const ThermalModel                   &thermal,
             const MeltCurves                     &melt);
    Material(const Material &) = delete;
    Material &
    operator=(const Material &) = delete;

    const eos::EquationOfState &
    equation_of_state() const
    {
      return *eos;
    }

    const ConstitutiveModel &
    constitutive_model() const
    {
      return *model;
    }

    const ThermalModel &
    thermal_model() const
    {
      return thermal;
    }

    const MeltCurves &
    melt_curves() const
    {
      return melt;
    }

    /// Solid (grain) reference density of the EOS, kg/m^3 (1 for gases).
    double
    solid_reference_density() const
    {
      return rho_s0;
    }

  private:
    friend std::unique_ptr<Material>
    create(dealii::ParameterHandler &prm, const std::string &path);

    std::unique_ptr<eos::EquationOfState> eos;
    std::unique_ptr<ConstitutiveModel>    model;
    ThermalModel                          thermal;
    MeltCurves                            melt;
    double                                rho_s0 = 1.;
  };

  /**
   * Builds the material described by the current subsection ("Material");
   * @p path names it in error messages. Throws InputError on bad input.
   */
  std::unique_ptr<Material>
  create(dealii::ParameterHandler &prm, const std::string &path);
} // namespace regolith::material
