// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/vector.h>

#include <regolith/base/exceptions.h>
#include <regolith/postprocess/derived_quantities.h>
#include <regolith/postprocess/impact_diagnostics.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace regolith::postprocess
{
  template <int dim>
  void
  ImpactDiagnostics<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii;
    prm.enter_subsection("Impact diagnostics");
    prm.declare_entry("Target",
                      "",
                      Patterns::Anything(),
                      "Name of the target material (a Multi-material/"
                      "Material N/Name); empty: no impact diagnostics. "
                      "Adds compaction front, crater, target momentum, beta "
                      "escaping mass and shock pressure columns to "
                      "statistics.csv "
                      "(doc/impact.md).");
    prm.declare_entry("Surface height",
                      "0",
                      Patterns::Double(),
                      "z0 (the last coordinate) of the target's original "
                      "surface, m; the impact runs along -z.");
    prm.declare_entry("Compaction threshold",
                      "0.01",
                      Patterns::Double(0., 1.),
                      "Loss of porosity phi0 - phi that counts as "
                      "compacted, in (0, 1).");
    prm.declare_entry("Escape speed",
                      "0.2",
                      Patterns::Double(0.),
                      "Speed above which target material above the surface "
                      "moving up counts as escaping, m/s, >= 0 (Bennu: about "
                      "0.2).");
    prm.declare_entry("Axis band",
                      "0.25",
                      Patterns::Double(0.),
                      "Half width around the axis x = 0 within which the "
                      "crater depth is measured, m, > 0.");
    prm.declare_entry("Target boundaries",
                      "",
                      Patterns::List(Patterns::Integer(0)),
                      "Boundary ids through which the target's momentum "
                      "leaves the domain (the open sides below the surface, "
                      "the bottom): the -z momentum carried out there, less "
                      "the far field's pressure force, is the target's too "
                      "(columns target_momentum_out, beta_total).");
    prm.declare_entry("Ejecta boundaries",
                      "",
                      Patterns::List(Patterns::Integer(0)),
                      "Boundary ids above the surface through which ejecta "
                      "leave (the top): the +z momentum carried out there "
                      "counts as escaping ejecta (columns "
                      "ejecta_momentum_out, beta_ejecta_total).");
    prm.leave_subsection();
  }


  template <int dim>
  void
  ImpactDiagnostics<dim>::parse_parameters(
    dealii::ParameterHandler                   &prm,
    const physics::MaterialList                &list,
    std::shared_ptr<const eos::EquationOfState> equation_of_state,
    const bool                                  rz)
  {
    prm.enter_subsection("Impact diagnostics");
    target         = prm.get("Target");
    surface        = prm.get_double("Surface height");
    threshold      = prm.get_double("Compaction threshold");
    escape_speed   = prm.get_double("Escape speed");
    band           = prm.get_double("Axis band");
    const auto ids = [&](const std::string &name) {
      std::vector<dealii::types::boundary_id> list;
      for (const auto &word :
           dealii::Utilities::split_string_list(prm.get(name)))
        list.push_back(dealii::Utilities::string_to_int(word));
      return list;
    };
    target_boundaries = ids("Target boundaries");
    ejecta_boundaries = ids("Ejecta boundaries");
    prm.leave_subsection();
    enable       = !target.empty();
    axisymmetric = rz;
    if (!enable)
      return;
    const auto it = std::find(list.names.begin(), list.names.end(), target);
    check_input(it != list.names.end(),
                "Impact diagnostics/Target",
                "'" + target +
                  "' is not the name of a material (Multi-material/"
                  "Material N/Name)");
    check_input(threshold > 0. && threshold < 1.,
                "Impact diagnostics/Compaction threshold",
                "must be in (0, 1)");
    check_input(band > 0., "Impact diagnostics/Axis band", "must be > 0");
    materials = std::make_shared<physics::MaterialList>(list);
    eos       = equation_of_state;
  }


  template <int dim>
  std::vector<std::string>
  ImpactDiagnostics<dim>::column_names() const
  {
    if (!enable)
      return {};
    return {"compaction_front_depth",
            "compaction_front_radius",
            "crater_depth",
            "crater_radius",
            "target_momentum",
            "beta",
            "escaping_mass",
            "ejecta_momentum",
            "beta_ejecta",
            "shock_pressure",
            "shock_depth",
            "target_momentum_out",
            "ejecta_momentum_out",
            "beta_total",
            "beta_ejecta_total"};
  }


  template <int dim>
  void
  ImpactDiagnostics<dim>::check_boundaries(
    const std::vector<dealii::types::boundary_id> &mesh_ids) const
  {
    if (!enable)
      return;
    std::string known;
    for (const auto id : mesh_ids)
      known += (known.empty() ? "" : ", ") + std::to_string(id);
    for (const auto *list : {&target_boundaries, &ejecta_boundaries})
      for (const auto id : *list)
        check_input(std::find(mesh_ids.begin(), mesh_ids.end(), id) !=
                      mesh_ids.end(),
                    std::string("Impact diagnostics/") +
                      (list == &target_boundaries ? "Target boundaries" :
                                                    "Ejecta boundaries"),
                    std::to_string(id) + " is not a boundary id of the mesh (" +
                      known + ")");
  }


  template <int dim>
  std::vector<double>
  ImpactDiagnostics<dim>::compute(
    const dealii::Mapping<dim>                    &mapping,
    const dealii::DoFHandler<dim>                 &dof_handler,
    const dg::VectorType                          &solution,
    const double                                   initial_momentum,
    const std::vector<double>                     &boundary_fluxes,
    const std::vector<dealii::types::boundary_id> &boundary_ids) const
  {
    using namespace dealii;
    if (!enable)
      return {};
    const unsigned int m =
      std::find(materials->names.begin(), materials->names.end(), target) -
      materials->names.begin();
    const double phi0 = m < materials->initial_porosities.size() ?
                          materials->initial_porosities[m] :
                          0.;
    // The derived fields by name (the output's DerivedQuantities).
    const DerivedQuantities<dim>   derived(eos, materials);
    const std::vector<std::string> names = derived.get_names();
    const auto                     index = [&](const std::string &name) {
      const auto at = std::find(names.begin(), names.end(), name);
      AssertThrow(at != names.end(), ExcMessage("no field " + name));
      return static_cast<unsigned int>(at - names.begin());
    };
    const unsigned int i_u        = index("velocity");
    const unsigned int i_fraction = index("volume_fraction_" + target);
    const unsigned int i_density  = index("density_" + target);
    const unsigned int i_pressure = index("pressure_" + target);
    const bool         porous     = phi0 > 0.;
    const unsigned int i_porosity =
      porous ? index("porosity_" + target) : numbers::invalid_unsigned_int;

    const QGauss<dim>  quadrature(dof_handler.get_fe().degree + 1);
    FEValues<dim>      values(mapping,
                         dof_handler.get_fe(),
                         quadrature,
                         update_values | update_quadrature_points |
                           update_JxW_values);
    const unsigned int n_q = quadrature.size();
    DataPostprocessorInputs::Vector<dim> inputs;
    inputs.solution_values.assign(n_q,
                                  Vector<double>(
                                    dof_handler.get_fe().n_components()));
    std::vector<Vector<double>> fields(n_q, Vector<double>(names.size()));

    double front_depth = 0., front_radius = 0., momentum = 0., escaping = 0.,
           ejecta = 0.;
    // The target's largest pressure on the axis and its depth.
    double shock_pressure = -std::numeric_limits<double>::max(),
           shock_depth    = 0.;
    // Points below the surface without target: (r, depth).
    std::vector<std::pair<double, double>> cavity;
    solution.update_ghost_values();
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values.get_function_values(solution, inputs.solution_values);
          inputs.evaluation_points = values.get_quadrature_points();
          derived.evaluate_vector_field(inputs, fields);
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const Point<dim> &x = values.quadrature_point(q);
              const double      r = std::abs(x[0]);
              const double      z = x[dim - 1];
              const double      weight =
                values.JxW(q) * (axisymmetric ? 2. * numbers::PI * r : 1.);
              const double fraction = fields[q][i_fraction];
              const double partial  = fraction * fields[q][i_density];
              const double u_z      = fields[q][i_u + dim - 1];
              double       speed    = 0.;
              for (unsigned int d = 0; d < dim; ++d)
                speed += fields[q][i_u + d] * fields[q][i_u + d];
              speed = std::sqrt(speed);
              // Escaping ejecta leave the target: the asteroid keeps the
              // momentum of the rest (Holsapple & Housen 2012, Icarus
              // 221:875: beta = 1 + p_ejecta / (m v)).
              if (std::isfinite(partial) && std::isfinite(u_z))
                {
                  if (z > surface && u_z > 0. && speed > escape_speed)
                    {
                      escaping += weight * partial;
                      ejecta += weight * partial * u_z;
                    }
                  else
                    momentum += weight * partial * (-u_z);
                }
              if (fraction > 0.5)
                {
                  const double p = fields[q][i_pressure];
                  if (r < band && z < surface && std::isfinite(p) &&
                      p > shock_pressure)
                    {
                      shock_pressure = p;
                      shock_depth    = surface - z;
                    }
                  if (porous && phi0 - fields[q][i_porosity] > threshold)
                    {
                      front_depth  = std::max(front_depth, surface - z);
                      front_radius = std::max(front_radius, r);
                    }
                }
              else if (z < surface)
                cavity.emplace_back(r, surface - z);
            }
        }
    const MPI_Comm comm = dof_handler.get_communicator();
    // The crater lies inside the compacted region (porous targets): a point
    // without target beyond it is not the crater (the open sides' start-up
    // mixing at the free surface, doc/impact.md).
    const double reach        = porous ?
                                  Utilities::MPI::max(front_radius, comm) + band :
                                  std::numeric_limits<double>::max();
    double       crater_depth = 0., crater_radius = 0.;
    for (const auto &[r, depth] : cavity)
      if (r <= reach)
        {
          crater_radius = std::max(crater_radius, r);
          if (r < band)
            crater_depth = std::max(crater_depth, depth);
        }
    double maxima[4] = {front_depth, front_radius, crater_depth, crater_radius};
    double sums[3]   = {momentum, escaping, ejecta};
    Utilities::MPI::max(ArrayView<const double>(maxima, 4),
                        comm,
                        ArrayView<double>(maxima, 4));
    Utilities::MPI::sum(ArrayView<const double>(sums, 3),
                        comm,
                        ArrayView<double>(sums, 3));
    // The depth of the rank that holds the largest pressure.
    const double largest = Utilities::MPI::max(shock_pressure, comm);
    const double depth =
      Utilities::MPI::max(shock_pressure == largest ? shock_depth : -1., comm);
    // What left through the boundaries: the z momentum flux per boundary id
    // (dg::DGOperatorBase::take_boundary_fluxes(), far-field pressure
    // force removed), -z for the target's, +z for the ejecta's.
    double             target_out = 0., ejecta_out = 0.;
    const unsigned int n_components =
      boundary_fluxes.size() / (1 + boundary_ids.size());
    for (unsigned int i = 0; i < boundary_ids.size(); ++i)
      {
        const double flux_z = boundary_fluxes[n_components * (1 + i) + dim];
        const auto   listed = [&](const auto &list) {
          return std::find(list.begin(), list.end(), boundary_ids[i]) !=
                 list.end();
        };
        if (listed(target_boundaries))
          target_out -= flux_z;
        if (listed(ejecta_boundaries))
          ejecta_out += flux_z;
      }
    const auto ratio = [&](const double p) {
      return initial_momentum != 0. ? p / initial_momentum : 0.;
    };
    return {maxima[0],
            maxima[1],
            maxima[2],
            maxima[3],
            sums[0],
            ratio(sums[0]),
            sums[1],
            sums[2],
            1. + ratio(sums[2]),
            std::max(largest, 0.),
            std::max(depth, 0.),
            target_out,
            ejecta_out,
            ratio(sums[0] + target_out),
            1. + ratio(sums[2] + ejecta_out)};
  }

  template class ImpactDiagnostics<1>;
  template class ImpactDiagnostics<2>;
  template class ImpactDiagnostics<3>;
} // namespace regolith::postprocess
