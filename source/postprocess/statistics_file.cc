// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/postprocess/statistics_file.h>

#include <filesystem>

namespace regolith::postprocess
{
  template <int dim>
  StatisticsFile<dim>::StatisticsFile(const std::string   &file_name,
                                      MPI_Comm             comm,
                                      const std::uintmax_t resume_size,
                                      const std::vector<std::string> &materials,
                                      const bool                      strength,
                                      const bool boundary_fluxes,
                                      const std::vector<std::string>  &extra,
                                      const std::vector<unsigned int> &ids)
    : n_materials(materials.size())
    , strength(strength)
    , n_extra(extra.size())
    , fluxes(boundary_fluxes)
    , flux_ids(ids)
    , file_name(file_name)
  {
    if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    // A resumed run drops the rows written after its checkpoint (by the run
    // that was stopped) and appends; if the file is gone or shorter, it
    // starts a new one.
    std::error_code error;
    const auto      size = std::filesystem::file_size(file_name, error);
    if (resume_size > 0 && !error && size >= resume_size)
      {
        std::filesystem::resize_file(file_name, resume_size);
        out.open(file_name, std::ios::app);
        out.precision(12);
        return;
      }
    out.open(file_name);
    out << "step,time,dt,mass,momentum_x,momentum_y,momentum_z,energy,"
           "min_density,max_density,min_pressure,max_pressure,n_cells";
    for (const auto &name : materials)
      out << ",mass_" << name << ",volume_" << name;
    // With strength, per material: the mass integral of its plastic strain
    // (over its mass: the mass-weighted mean plastic strain), the energy
    // it has dissipated (plastic work, compaction, breakage), and its
    // compacted (phi0 - phi > 0.01) and damaged (B > 0.1) volumes.
    if (strength)
      for (const auto &name : materials)
        out << ",plastic_strain_mass_" << name << ",dissipated_energy_" << name
            << ",compacted_volume_" << name << ",damaged_volume_" << name;
    // The energy balance: energy = kinetic + internal + stored elastic.
    out << ",kinetic_energy,internal_energy,stored_elastic_energy";
    if (n_materials > 0)
      out << ",removed_energy";
    // What has left through the boundary (outward flux integrated in time;
    // for the momentum at walls: the impulse of the wall forces).
    if (fluxes)
      {
        out << ",boundary_flux_mass,boundary_flux_momentum_x,"
               "boundary_flux_momentum_y,boundary_flux_momentum_z,"
               "boundary_flux_energy";
        for (const auto &name : materials)
          out << ",boundary_flux_mass_" << name;
        // Per boundary id; a far-field boundary's momentum without the far
        // field's pressure force (dg::DGOperatorBase::take_boundary_fluxes()).
        for (const unsigned int id : flux_ids)
          for (const char *c :
               {"mass", "momentum_x", "momentum_y", "momentum_z", "energy"})
            out << ",boundary" << id << "_flux_" << c;
      }
    for (const auto &name : extra)
      out << ',' << name;
    out << '\n';
    out.precision(12);
  }


  template <int dim>
  void
  StatisticsFile<dim>::write(const unsigned int                step,
                             const double                      time,
                             const double                      dt,
                             const dg::SolutionIntegrals<dim> &s,
                             const unsigned long long          n_cells,
                             const double                      removed_energy,
                             const std::vector<double>        &boundary_fluxes,
                             const std::vector<double>        &extra)
  {
    if (!out.is_open())
      return;
    out << step << ',' << time << ',' << dt << ',' << s.mass << ','
        << s.momentum[0] << ',' << s.momentum[1] << ',' << s.momentum[2] << ','
        << s.energy << ',' << s.min_density << ',' << s.max_density << ','
        << s.min_pressure << ',' << s.max_pressure << ',' << n_cells;
    // Layout of physics::MultiMaterialLayout: partial densities, energies,
    // volume fractions after the dim + 2 mixture components.
    // With strength, then per material its history (physics::
    // MultiMaterialLayout): B'e, then eps_p, phi, B, G, D, eps_c.
    const unsigned int fluid = dim + 2 + 3 * n_materials;
    if (s.component_integrals.size() >= fluid)
      for (unsigned int m = 0; m < n_materials; ++m)
        out << ',' << s.component_integrals[dim + 2 + m] << ','
            << s.component_integrals[dim + 2 + 2 * n_materials + m];
    if (strength && n_materials > 0 && s.component_integrals.size() > fluid)
      {
        const unsigned int n_history =
          (s.component_integrals.size() - fluid) / n_materials;
        for (unsigned int m = 0; m < n_materials; ++m)
          {
            // eps_p follows B'e: the sixth component from the end.
            const unsigned int eps = fluid + (m + 1) * n_history - 6;
            out << ',' << s.component_integrals[eps] << ','
                << s.component_integrals[eps + 4] << ','
                << (m < s.compacted_volume.size() ? s.compacted_volume[m] : 0.)
                << ','
                << (m < s.damaged_volume.size() ? s.damaged_volume[m] : 0.);
          }
      }
    out << ',' << s.kinetic_energy << ','
        << s.energy - s.kinetic_energy - s.stored_energy << ','
        << s.stored_energy;
    if (n_materials > 0)
      out << ',' << removed_energy;
    if (fluxes)
      {
        const auto flux = [&](const unsigned int c) {
          return c < boundary_fluxes.size() ? boundary_fluxes[c] : 0.;
        };
        out << ',' << flux(0);
        for (unsigned int d = 0; d < 3; ++d)
          out << ',' << (d < dim ? flux(1 + d) : 0.);
        out << ',' << flux(dim + 1);
        for (unsigned int m = 0; m < n_materials; ++m)
          out << ',' << flux(dim + 2 + m);
        const unsigned int n_components =
          boundary_fluxes.size() / (1 + flux_ids.size());
        for (unsigned int i = 0; i < flux_ids.size(); ++i)
          {
            const unsigned int first = n_components * (1 + i);
            out << ',' << flux(first);
            for (unsigned int d = 0; d < 3; ++d)
              out << ',' << (d < dim ? flux(first + 1 + d) : 0.);
            out << ',' << flux(first + dim + 1);
          }
      }
    for (unsigned int i = 0; i < n_extra; ++i)
      out << ',' << (i < extra.size() ? extra[i] : 0.);
    out << std::endl;
  }

  template <int dim>
  std::uintmax_t
  StatisticsFile<dim>::size() const
  {
    // Every row is flushed, so the file's size is what has been written.
    return out.is_open() ? std::filesystem::file_size(file_name) : 0;
  }

  template class StatisticsFile<1>;
  template class StatisticsFile<2>;
  template class StatisticsFile<3>;
} // namespace regolith::postprocess
