// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/utilities.h>

#include <regolith/base/exceptions.h>
#include <regolith/drivers/material_point.h>
#include <regolith/io/output_directory.h>
#include <regolith/material/load_paths.h>
#include <regolith/material/material.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace regolith::drivers
{
  using material::PathSample;
  using material::PathSettings;

  namespace
  {
    const std::string section = "Material point";

    std::vector<double>
    parse_list(const std::string &text, const std::string &entry)
    {
      std::vector<double> values;
      for (const auto &item : dealii::Utilities::split_string_list(text, ','))
        {
          std::size_t end = 0;
          double      v   = 0.;
          try
            {
              v = std::stod(item, &end);
            }
          catch (...)
            {
              end = 0;
            }
          check_input(end == item.size() && end > 0,
                      section + "/" + entry,
                      "must be a comma-separated list of numbers (got '" +
                        text + "')");
          values.push_back(v);
        }
      return values;
    }

    std::string
    exact(const double v)
    {
      std::ostringstream s;
      s << std::setprecision(17) << v;
      return s.str();
    }

    /// Subsection of the porosity of the selected constitutive model.
    std::string
    porosity_subsection(const std::string &model)
    {
      if (model == "breakage")
        return "Breakage";
      if (model == "P-alpha")
        return "P-alpha";
      if (model == "epsilon-alpha")
        return "Epsilon-alpha";
      return "";
    }

    /**
     * Builds the material of one case: sets the overrides in the prm, reads
     * the material, then restores the entries the user gave.
     */
    std::unique_ptr<material::Material>
    create_case_material(dealii::ParameterHandler &prm,
                         const double              porosity,
                         const double              bulk_density,
                         const double              reference_temperature)
    {
      prm.enter_subsection("Material");
      std::string old_temperature;
      if (reference_temperature > 0.)
        {
          prm.enter_subsection("Thermal model");
          old_temperature = prm.get("Reference temperature");
          prm.set("Reference temperature", exact(reference_temperature));
          prm.leave_subsection();
        }
      prm.enter_subsection("Constitutive model");
      const std::string model = prm.get("Model");
      const std::string sub   = porosity_subsection(model);
      std::string       old_porosity;
      if (porosity >= 0.)
        {
          check_input(!sub.empty(),
                      section + "/Initial porosities",
                      "needs a porous constitutive model (breakage, "
                      "P-alpha or epsilon-alpha), not '" +
                        model + "'");
          prm.enter_subsection(sub);
          old_porosity = prm.get("Initial porosity");
          prm.set("Initial porosity", exact(porosity));
          prm.leave_subsection();
        }
      prm.leave_subsection();

      prm.enter_subsection("Equation of state");
      const std::string eos = prm.get("Model");
      std::string       old_density;
      if (bulk_density > 0.)
        {
          check_input(eos == "Tillotson" || eos == "Mie-Gruneisen",
                      section + "/Bulk density",
                      "needs the Tillotson or Mie-Gruneisen EOS");
          const double phi0 = porosity >= 0. ? porosity : 0.;
          prm.enter_subsection(eos);
          old_density = prm.get("Reference density");
          prm.set("Reference density", exact(bulk_density / (1. - phi0)));
          prm.leave_subsection();
        }
      prm.leave_subsection();

      std::unique_ptr<material::Material> m;
      std::string                         error;
      try
        {
          m = material::create(prm, "Material");
        }
      catch (const InputError &e)
        {
          error = e.what();
        }
      // Restore.
      if (!old_density.empty())
        {
          prm.enter_subsection("Equation of state");
          prm.enter_subsection(eos);
          prm.set("Reference density", old_density);
          prm.leave_subsection();
          prm.leave_subsection();
        }
      if (!old_temperature.empty())
        {
          prm.enter_subsection("Thermal model");
          prm.set("Reference temperature", old_temperature);
          prm.leave_subsection();
        }
      if (!old_porosity.empty())
        {
          prm.enter_subsection("Constitutive model");
          prm.enter_subsection(sub);
          prm.set("Initial porosity", old_porosity);
          prm.leave_subsection();
          prm.leave_subsection();
        }
      prm.leave_subsection();
      if (!error.empty())
        throw InputError(error);
      return m;
    }

    void
    write_csv(const std::string             &file,
              const std::vector<PathSample> &rows,
              const material::MeltCurves    &melt)
    {
      std::ofstream out(file);
      check_input(static_cast<bool>(out),
                  "Output/Output directory",
                  "cannot write '" + file + "'");
      out << "time,strain,density,pressure,stress_xx,stress_yy,stress_zz,"
             "stress_xy,stress_yz,stress_zx,internal_energy,temperature,"
             "melt_fraction,solidus,liquidus,solid_density,porosity,"
             "breakage,plastic_strain,shear_modulus,yield_stress,"
             "dissipation,work,particle_velocity,shock_velocity\n";
      out << std::setprecision(10);
      for (const auto &row : rows)
        {
          const auto &s = row.state;
          const auto &r = row.response;
          out << row.time << ',' << row.strain << ',' << s.density << ','
              << r.pressure << ',' << r.stress[0][0] << ',' << r.stress[1][1]
              << ',' << r.stress[2][2] << ',' << r.stress[0][1] << ','
              << r.stress[1][2] << ',' << r.stress[2][0] << ','
              << s.internal_energy << ',' << r.temperature << ','
              << r.melt_fraction << ',' << melt.solidus(r.pressure) << ','
              << melt.liquidus(r.pressure) << ',' << r.solid_density << ','
              << s.porosity << ',' << s.breakage << ',' << s.plastic_strain
              << ',' << r.shear_modulus << ',' << r.yield_stress << ','
              << s.dissipation << ',' << row.work << ','
              << row.particle_velocity << ',' << row.shock_velocity << '\n';
        }
    }
  } // namespace


  void
  declare_material_point_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection(section);
    material::declare_path_parameters(prm);
    prm.declare_entry("Initial temperatures",
                      "",
                      dealii::Patterns::Anything(),
                      "Comma-separated initial temperatures in K, > 0, one "
                      "case each; empty: Material/Thermal model/Reference "
                      "temperature.");
    prm.declare_entry("Initial porosities",
                      "",
                      dealii::Patterns::Anything(),
                      "Comma-separated initial porosities, one case each, "
                      "overriding the porous model's Initial porosity; empty: "
                      "the model's value.");
    prm.declare_entry("Bulk density",
                      "0",
                      dealii::Patterns::Double(0.),
                      "If > 0 (kg/m^3): every case starts at this bulk "
                      "density, i.e. the EOS reference (grain) density is "
                      "set to Bulk density/(1 - phi0).");
    prm.declare_entry("Initial state",
                      "reference",
                      dealii::Patterns::Selection(
                        "reference|stress free|reference density"),
                      "reference: the EOS reference state (rho_s0, e = 0, P "
                      "= 0) taken to be at the initial temperature (the "
                      "thermal model's Reference temperature is set to it); "
                      "stress free: the solid density at which P_s = 0 at "
                      "the initial temperature (thermal expansion; falls "
                      "back to rho_s0 if there is none); reference density: "
                      "rho_s0 at the initial temperature (P_s != 0).");
    prm.declare_entry("Output file name",
                      "material_point",
                      dealii::Patterns::Anything(),
                      "CSV base name in the output directory; with several "
                      "cases, _<label> is appended (labels below, or 1, 2, "
                      "...), then .csv.");
    prm.declare_entry("Case labels",
                      "",
                      dealii::Patterns::Anything(),
                      "Comma-separated labels of the cases, used in the file "
                      "names; empty: 1, 2, ...");
    prm.leave_subsection();
  }


  void
  run_material_point(dealii::ParameterHandler &prm,
                     const std::string        &output_directory)
  {
    // Validate all input before writing anything.
    prm.enter_subsection(section);
    const PathSettings  path = material::parse_path_parameters(prm, section);
    std::vector<double> temperatures =
      parse_list(prm.get("Initial temperatures"), "Initial temperatures");
    std::vector<double> porosities =
      parse_list(prm.get("Initial porosities"), "Initial porosities");
    const double             bulk_density  = prm.get_double("Bulk density");
    const std::string        initial_state = prm.get("Initial state");
    const bool               stress_free   = initial_state == "stress free";
    const std::string        base          = prm.get("Output file name");
    std::vector<std::string> labels =
      dealii::Utilities::split_string_list(prm.get("Case labels"), ',');
    prm.leave_subsection();
    for (const double T : temperatures)
      check_input(T > 0., section + "/Initial temperatures", "must be > 0 K");
    for (const double phi : porosities)
      check_input(phi >= 0. && phi < 1.,
                  section + "/Initial porosities",
                  "must be in [0, 1)");
    check_input(!base.empty() && base.find('/') == std::string::npos,
                section + "/Output file name",
                "must be a plain file name");

    const unsigned int n_cases =
      std::max<std::size_t>({temperatures.size(), porosities.size(), 1});
    for (const auto *list : {&temperatures, &porosities})
      check_input(list->size() <= 1 || list->size() == n_cases,
                  section + "/Initial temperatures",
                  "the lists of initial temperatures and porosities must "
                  "have one entry or the same length");
    check_input(labels.empty() || labels.size() == n_cases,
                section + "/Case labels",
                "give one label per case (" + std::to_string(n_cases) + ")");

    std::vector<std::unique_ptr<material::Material>> materials;
    std::vector<double>                              case_temperature;
    for (unsigned int c = 0; c < n_cases; ++c)
      {
        const double phi =
          porosities.empty() ?
            -1. :
            porosities[std::min<std::size_t>(c, porosities.size() - 1)];
        const double T =
          temperatures.empty() ?
            -1. :
            temperatures[std::min<std::size_t>(c, temperatures.size() - 1)];
        materials.push_back(
          create_case_material(prm,
                               phi,
                               bulk_density,
                               initial_state == "reference" ? T : -1.));
        case_temperature.push_back(
          temperatures.empty() ?
            materials.back()->thermal_model().reference_temperature :
            temperatures[std::min<std::size_t>(c, temperatures.size() - 1)]);
      }

    const io::OutputDirectory output(output_directory,
                                     "Output/Output directory",
                                     MPI_COMM_WORLD);
    for (unsigned int c = 0; c < n_cases; ++c)
      {
        const auto                &m     = *materials[c];
        const auto                &model = m.constitutive_model();
        const material::PointState initial =
          model.initial_state(case_temperature[c], stress_free);
        const std::vector<PathSample> rows =
          material::run_path(path, model, initial);
        const std::string label =
          n_cases == 1 ?
            "" :
            "_" + (labels.empty() ? std::to_string(c + 1) : labels[c]);
        const std::string file = base + label + ".csv";
        write_csv(output_directory + "/" + file, rows, m.melt_curves());
        material::print_summary(std::cout, file, rows);
      }
  }
} // namespace regolith::drivers
