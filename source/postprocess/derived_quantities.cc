// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/postprocess/derived_quantities.h>

#include <cmath>

namespace regolith::postprocess
{
  template <int dim>
  DerivedQuantities<dim>::DerivedQuantities(
    std::shared_ptr<const eos::EquationOfState> eos)
    : eos(eos)
  {}


  template <int dim>
  void
  DerivedQuantities<dim>::evaluate_vector_field(
    const dealii::DataPostprocessorInputs::Vector<dim> &inputs,
    std::vector<dealii::Vector<double>>                &computed) const
  {
    const unsigned int  n = inputs.solution_values.size();
    std::vector<double> rho(n), e(n), p(n), c(n), T(n);
    for (unsigned int q = 0; q < n; ++q)
      {
        const auto &w = inputs.solution_values[q];
        rho[q]        = w[0];
        double m2     = 0.;
        for (unsigned int d = 0; d < dim; ++d)
          m2 += w[1 + d] * w[1 + d];
        e[q] = (w[dim + 1] - 0.5 * m2 / rho[q]) / rho[q];
      }
    eos->pressure_and_sound_speed(n, rho.data(), e.data(), p.data(), c.data());
    eos->temperature(n, rho.data(), e.data(), T.data());
    for (unsigned int q = 0; q < n; ++q)
      {
        const auto &w     = inputs.solution_values[q];
        auto       &out   = computed[q];
        double      speed = 0.;
        out[0]            = rho[q];
        for (unsigned int d = 0; d < dim; ++d)
          {
            out[1 + d] = w[1 + d] / rho[q];
            speed += out[1 + d] * out[1 + d];
          }
        out[dim + 1] = p[q];
        out[dim + 2] = e[q];
        out[dim + 3] = c[q];
        out[dim + 4] = std::sqrt(speed) / c[q];
        out[dim + 5] = T[q];
      }
  }


  template <int dim>
  std::vector<std::string>
  DerivedQuantities<dim>::get_names() const
  {
    std::vector<std::string> names = {"density"};
    for (unsigned int d = 0; d < dim; ++d)
      names.emplace_back("velocity");
    for (const char *name : {"pressure",
                             "specific_internal_energy",
                             "sound_speed",
                             "mach_number",
                             "temperature"})
      names.emplace_back(name);
    return names;
  }


  template <int dim>
  std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation>
  DerivedQuantities<dim>::get_data_component_interpretation() const
  {
    using namespace dealii::DataComponentInterpretation;
    std::vector<DataComponentInterpretation> kinds = {component_is_scalar};
    for (unsigned int d = 0; d < dim; ++d)
      kinds.push_back(component_is_part_of_vector);
    for (unsigned int i = 0; i < 5; ++i)
      kinds.push_back(component_is_scalar);
    return kinds;
  }


  template <int dim>
  dealii::UpdateFlags
  DerivedQuantities<dim>::get_needed_update_flags() const
  {
    return dealii::update_values;
  }

  template class DerivedQuantities<1>;
  template class DerivedQuantities<2>;
  template class DerivedQuantities<3>;
} // namespace regolith::postprocess
