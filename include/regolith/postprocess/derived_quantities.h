// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/numerics/data_postprocessor.h>

#include <regolith/eos/equation_of_state.h>
#include <regolith/physics/multimaterial_layout.h>

#include <memory>

namespace regolith::postprocess
{
  /**
   * Fields derived from the conserved state for visualization: density,
   * velocity, pressure, specific internal energy, sound speed, Mach number
   * and temperature (NaN where the EOS defines none), one EOS call per
   * patch. With several materials: the mixture's density, velocity,
   * pressure, internal energy, frozen sound speed and Mach number (its
   * temperature is NaN), then per material its volume fraction, density,
   * pressure and temperature (its thermal model's for a material with a
   * constitutive model); with strength then per material the von Mises
   * stress, plastic strain, porosity, breakage and melt fraction.
   */
  template <int dim>
  class DerivedQuantities : public dealii::DataPostprocessor<dim>
  {
  public:
    explicit DerivedQuantities(
      std::shared_ptr<const eos::EquationOfState>  eos,
      std::shared_ptr<const physics::MaterialList> materials = nullptr);

    void
    evaluate_vector_field(
      const dealii::DataPostprocessorInputs::Vector<dim> &inputs,
      std::vector<dealii::Vector<double>> &computed_quantities) const override;

    std::vector<std::string>
    get_names() const override;

    std::vector<
      dealii::DataComponentInterpretation::DataComponentInterpretation>
    get_data_component_interpretation() const override;

    dealii::UpdateFlags
    get_needed_update_flags() const override;

  private:
    std::shared_ptr<const eos::EquationOfState>  eos;
    std::shared_ptr<const physics::MaterialList> materials;

    void
    evaluate_materials(
      const dealii::DataPostprocessorInputs::Vector<dim> &inputs,
      std::vector<dealii::Vector<double>>                &computed) const;
  };
} // namespace regolith::postprocess
