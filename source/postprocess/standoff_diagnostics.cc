// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/vector.h>

#include <regolith/base/exceptions.h>
#include <regolith/base/parameter_tools.h>
#include <regolith/postprocess/derived_quantities.h>
#include <regolith/postprocess/point_values.h>
#include <regolith/postprocess/standoff_diagnostics.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace regolith::postprocess
{
  template <int dim>
  void
  StandoffDiagnostics<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii;
    prm.enter_subsection("Standoff diagnostics");
    prm.declare_entry("Enable",
                      "false",
                      Patterns::Bool(),
                      "true: crushed and heated depths along the burst axis, "
                      "ablated mass and momentum and the body's momentum as "
                      "statistics.csv columns (doc/standoff.md); needs "
                      "Energy deposition/Model = point burst.");
    prm.declare_entry("Target",
                      "regolith",
                      Patterns::Anything(),
                      "Name of the body's material (a Multi-material/"
                      "Material N/Name).");
    prm.declare_entry("Body centre",
                      "0",
                      Patterns::Anything(),
                      "A point inside the target's initial region, m: the "
                      "axis runs from the burst through it (dim "
                      "comma-separated coordinates, or one for all; in r-z "
                      "on the axis: 0, z).");
    prm.declare_entry("Crush threshold",
                      "0.01",
                      Patterns::Double(0., 1.),
                      "Loss of porosity phi0 - phi that counts as crushed, "
                      "in (0, 1).");
    prm.declare_entry("Sample spacing",
                      "0.5",
                      Patterns::Double(0.),
                      "Distance between the samples along the axis, m, > 0 "
                      "(about the finest cell or below).");
    prm.leave_subsection();
  }


  template <int dim>
  void
  StandoffDiagnostics<dim>::parse_parameters(
    dealii::ParameterHandler                   &prm,
    const problem::MaterialRegions<dim>        &material_regions,
    const sources::EnergyDeposition<dim>       &deposition,
    std::shared_ptr<const eos::EquationOfState> equation_of_state,
    const bool                                  rz)
  {
    const std::string section = "Standoff diagnostics/";
    prm.enter_subsection("Standoff diagnostics");
    enable                        = prm.get_bool("Enable");
    target                        = prm.get("Target");
    const std::string centre_text = prm.get("Body centre");
    threshold                     = prm.get_double("Crush threshold");
    spacing                       = prm.get_double("Sample spacing");
    prm.leave_subsection();
    if (!enable)
      return;
    axisymmetric = rz;
    regions      = &material_regions;
    // The axis starts at the burst (EnergyDeposition checks that it lies
    // on the axis in r-z and outside the absorbers).
    check_input(deposition.enabled(),
                section + "Enable",
                "needs Energy deposition/Model = point burst (the burst "
                "point is where the axis starts)");
    const auto &names = material_regions.material_list().names;
    const auto  it    = std::find(names.begin(), names.end(), target);
    check_input(it != names.end(),
                section + "Target",
                "'" + target +
                  "' is not the name of a material (Multi-material/"
                  "Material N/Name)");
    target_index = it - names.begin();
    check_input(threshold > 0. && threshold < 1.,
                section + "Crush threshold",
                "must be in (0, 1)");
    check_input(spacing > 0., section + "Sample spacing", "must be > 0 m");
    const auto c =
      parse_per_direction<dim>(centre_text, section + "Body centre");
    for (unsigned int d = 0; d < dim; ++d)
      centre[d] = c[d];
    std::ostringstream where;
    where << "(" << centre << ")";
    check_input(!rz || centre[0] == 0.,
                section + "Body centre",
                "in r-z it must lie on the axis r = 0; got " + where.str());
    check_input(material_regions.material_at(centre) == target_index,
                section + "Body centre",
                where.str() + " is not inside the initial region of '" +
                  target + "'");
    const dealii::Point<dim> burst = deposition.burst();
    check_input(material_regions.material_at(burst) != target_index,
                "Energy deposition/Burst position",
                "the burst lies inside the target '" + target + "'");
    const double length = burst.distance(centre);
    direction           = (centre - burst) / length;

    // The surface: the first step from the burst toward the centre that
    // lies in the target (steps of a quarter sample), then bisection.
    const auto in_target = [&](const double s) {
      return material_regions.material_at(burst + s * direction) ==
             target_index;
    };
    const unsigned int n = static_cast<unsigned int>(
      std::min(1e7, std::ceil(length / (0.25 * spacing))));
    unsigned int i = 1;
    while (i < n && !in_target(i * length / n))
      ++i;
    double outside = (i - 1) * length / n, inside = i * length / n;
    for (unsigned int k = 0; k < 60; ++k)
      {
        const double middle                    = 0.5 * (outside + inside);
        (in_target(middle) ? inside : outside) = middle;
      }
    surface = burst + inside * direction;
    materials =
      std::make_shared<physics::MaterialList>(material_regions.material_list());
    eos = equation_of_state;
  }


  template <int dim>
  std::vector<std::string>
  StandoffDiagnostics<dim>::column_names() const
  {
    if (!enable)
      return {};
    return {"crushed_depth",
            "heated_depth",
            "ablated_mass",
            "ablated_momentum",
            "body_momentum"};
  }


  template <int dim>
  std::vector<double>
  StandoffDiagnostics<dim>::compute(const dealii::Mapping<dim>    &mapping,
                                    const dealii::DoFHandler<dim> &dof_handler,
                                    const dg::VectorType &solution) const
  {
    using namespace dealii;
    if (!enable)
      return {};
    const unsigned int m    = target_index;
    const double       phi0 = m < materials->initial_porosities.size() ?
                                materials->initial_porosities[m] :
                                0.;
    // The derived fields by name (the output's DerivedQuantities: the
    // porosity and the constitutive model's melt fraction).
    const DerivedQuantities<dim>   derived(eos, materials);
    const std::vector<std::string> names = derived.get_names();
    const auto                     index = [&](const std::string &name) {
      const auto at = std::find(names.begin(), names.end(), name);
      return at == names.end() ? numbers::invalid_unsigned_int :
                                                     static_cast<unsigned int>(at - names.begin());
    };
    const unsigned int i_u        = index("velocity");
    const unsigned int i_fraction = index("volume_fraction_" + target);
    const unsigned int i_density  = index("density_" + target);
    // Without strength the system has neither (nothing crushes or melts).
    const unsigned int i_porosity   = index("porosity_" + target);
    const unsigned int i_melt       = index("melt_fraction_" + target);
    const unsigned int n_components = dof_handler.get_fe().n_components();
    solution.update_ghost_values();

    // The samples along the axis, all in one collective evaluation.
    const double depth_max = surface.distance(centre);
    const auto   n_samples =
      static_cast<unsigned int>(std::floor(depth_max / spacing + 1e-9)) + 1;
    std::vector<Point<dim>> points;
    for (unsigned int k = 0; k < n_samples; ++k)
      points.push_back(surface + k * spacing * direction);
    const auto states = point_values(mapping, dof_handler, solution, points);
    DataPostprocessorInputs::Vector<dim> inputs;
    std::vector<double>                  depths;
    for (unsigned int k = 0; k < n_samples; ++k)
      if (!states[k].empty()) // outside the mesh: skipped
        {
          inputs.solution_values.emplace_back(states[k].begin(),
                                              states[k].end());
          inputs.evaluation_points.push_back(points[k]);
          depths.push_back(k * spacing);
        }
    std::vector<Vector<double>> fields(depths.size(),
                                       Vector<double>(names.size()));
    if (!depths.empty())
      derived.evaluate_vector_field(inputs, fields);
    double crushed = 0., heated = 0.;
    for (unsigned int k = 0; k < depths.size(); ++k)
      if (fields[k][i_fraction] > 0.5)
        {
          if (i_porosity != numbers::invalid_unsigned_int && phi0 > 0. &&
              phi0 - fields[k][i_porosity] > threshold)
            crushed = std::max(crushed, depths[k]);
          if (i_melt != numbers::invalid_unsigned_int && fields[k][i_melt] > 0.)
            heated = std::max(heated, depths[k]);
        }

    // Mass and momentum of the target outside and inside its initial
    // region, at the Gauss points.
    const QGauss<dim>  quadrature(dof_handler.get_fe().degree + 1);
    FEValues<dim>      values(mapping,
                         dof_handler.get_fe(),
                         quadrature,
                         update_values | update_quadrature_points |
                           update_JxW_values);
    const unsigned int n_q = quadrature.size();
    inputs.solution_values.assign(n_q, Vector<double>(n_components));
    fields.assign(n_q, Vector<double>(names.size()));
    double sums[3] = {0., 0., 0.}; // ablated mass, its momentum, the body's
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values.get_function_values(solution, inputs.solution_values);
          inputs.evaluation_points = values.get_quadrature_points();
          derived.evaluate_vector_field(inputs, fields);
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const double fraction = fields[q][i_fraction];
              if (!(fraction >= materials->present_fraction()))
                continue;
              const Point<dim> &x = values.quadrature_point(q);
              const double      weight =
                values.JxW(q) * (axisymmetric ? 2. * numbers::PI * x[0] : 1.);
              const double partial = weight * fraction * fields[q][i_density];
              double       u_n     = 0.;
              for (unsigned int d = 0; d < dim; ++d)
                u_n += fields[q][i_u + d] * direction[d];
              if (!std::isfinite(partial) || !std::isfinite(u_n))
                continue;
              if (regions->material_at(x) != m)
                {
                  sums[0] += partial;
                  sums[1] += partial * u_n;
                }
              else
                sums[2] += partial * u_n;
            }
        }
    Utilities::MPI::sum(ArrayView<const double>(sums, 3),
                        dof_handler.get_communicator(),
                        ArrayView<double>(sums, 3));
    return {crushed, heated, sums[0], sums[1], sums[2]};
  }

  template class StandoffDiagnostics<1>;
  template class StandoffDiagnostics<2>;
  template class StandoffDiagnostics<3>;
} // namespace regolith::postprocess
