// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/material/material.h>
#include <regolith/physics/conserved_state.h>
#include <regolith/postprocess/derived_quantities.h>

#include <cmath>

namespace regolith::postprocess
{
  template <int dim>
  DerivedQuantities<dim>::DerivedQuantities(
    std::shared_ptr<const eos::EquationOfState>  eos,
    std::shared_ptr<const physics::MaterialList> materials)
    : eos(eos)
    , materials(materials)
  {}


  template <int dim>
  void
  DerivedQuantities<dim>::evaluate_vector_field(
    const dealii::DataPostprocessorInputs::Vector<dim> &inputs,
    std::vector<dealii::Vector<double>>                &computed) const
  {
    if (materials)
      {
        evaluate_materials(inputs, computed);
        return;
      }
    const unsigned int  n = inputs.solution_values.size();
    std::vector<double> rho(n), e(n), p(n), c(n), T(n);
    for (unsigned int q = 0; q < n; ++q)
      {
        const auto &w = inputs.solution_values[q];
        rho[q]        = w[0];
        e[q]          = physics::specific_internal_energy<dim>(w.begin());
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
  void
  DerivedQuantities<dim>::evaluate_materials(
    const dealii::DataPostprocessorInputs::Vector<dim> &inputs,
    std::vector<dealii::Vector<double>>                &computed) const
  {
    const unsigned int                 n_materials = materials->size();
    const physics::MultiMaterialLayout layout{dim,
                                              n_materials,
                                              materials->has_strength()};
    for (unsigned int q = 0; q < inputs.solution_values.size(); ++q)
      {
        const double *w     = inputs.solution_values[q].begin();
        auto         &out   = computed[q];
        const double  rho   = w[0];
        double        speed = 0., p = 0., a = 0., c2 = 0.;
        out[0] = rho;
        for (unsigned int d = 0; d < dim; ++d)
          {
            out[1 + d] = w[1 + d] / rho;
            speed += out[1 + d] * out[1 + d];
          }
        for (unsigned int m = 0; m < n_materials; ++m)
          {
            const auto s   = physics::material_state(*materials, layout, m, w);
            double     p_m = 0., c_m = 0., T_m = std::nan("");
            if (s.density > 0.)
              {
                // At the grain density of a porous material
                // (MaterialList::pressure()).
                const double rho_s = materials->is_porous(m) ?
                                       s.distension * s.density :
                                       s.density;
                const double alpha = s.distension;
                materials->pressure_and_sound_speed(m,
                                                    1,
                                                    &s.density,
                                                    &s.internal_energy,
                                                    &p_m,
                                                    &c_m,
                                                    &alpha);
                materials->eos[m]->temperature(1,
                                               &rho_s,
                                               &s.internal_energy,
                                               &T_m);
              }
            // The mixture as the solver sees it: traces take no part
            // (MultiMaterialSystem::present_fraction()).
            if (s.density > 0. &&
                s.volume_fraction >= materials->present_fraction())
              {
                p += s.volume_fraction * p_m;
                a += s.volume_fraction;
                c2 += w[layout.partial_density(m)] / rho * c_m * c_m;
              }
            const unsigned int first = dim + 6 + 4 * m;
            out[first]               = s.volume_fraction;
            out[first + 1]           = s.density;
            out[first + 2]           = p_m;
            out[first + 3]           = T_m;
            // With strength: von Mises stress, plastic strain, porosity,
            // breakage, melt fraction.
            if (layout.strength)
              {
                double             deviator[3][3];
                const double       mass = w[layout.partial_density(m)];
                const unsigned int at   = dim + 6 + 4 * n_materials + 5 * m;
                out[at]                 = physics::material_deviator(*materials,
                                                     layout,
                                                     m,
                                                     w,
                                                     deviator);
                out[at + 1] = mass > 0. && materials->shear_modulus(m) > 0. ?
                                w[layout.plastic_strain(m)] / mass :
                                0.;
                out[at + 2] = physics::porosity(*materials, layout, m, w);
                out[at + 3] = mass > 0. && materials->is_porous(m) ?
                                w[layout.breakage(m)] / mass :
                                0.;
                // A material with a constitutive model: its thermal model's
                // temperature (Cv(T) = a + bT + c/T^2) and melt fraction at
                // the thermodynamic energy (the stored energy apart).
                out[at + 4] = 0.;
                if (s.density > 0. && m < materials->solids.size() &&
                    materials->solids[m])
                  {
                    material::PointState state;
                    state.density         = s.density;
                    state.internal_energy = s.internal_energy;
                    state.porosity        = out[at + 2];
                    state.breakage        = out[at + 3];
                    const auto response =
                      materials->solids[m]->constitutive_model().response(
                        state);
                    out[first + 3] = response.temperature;
                    out[at + 4]    = response.melt_fraction;
                  }
              }
          }
        out[dim + 1] = a > 0. ? p / a : 0.;
        out[dim + 2] = physics::specific_internal_energy<dim>(&w[0]);
        out[dim + 3] = std::sqrt(c2);
        out[dim + 4] = std::sqrt(speed) / out[dim + 3];
        out[dim + 5] = std::nan("");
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
    if (materials)
      for (const auto &material : materials->names)
        for (const std::string quantity :
             {"volume_fraction_", "density_", "pressure_", "temperature_"})
          names.push_back(quantity + material);
    if (materials && materials->has_strength())
      for (const auto &material : materials->names)
        for (const std::string quantity : {"equivalent_stress_",
                                           "plastic_strain_",
                                           "porosity_",
                                           "breakage_",
                                           "melt_fraction_"})
          names.push_back(quantity + material);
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
    const unsigned int n_scalars =
      5 +
      (materials ? (materials->has_strength() ? 9 : 4) * materials->size() : 0);
    for (unsigned int i = 0; i < n_scalars; ++i)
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
