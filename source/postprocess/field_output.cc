// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/mpi.h>

#include <deal.II/numerics/data_out.h>

#include <regolith/base/exceptions.h>
#include <regolith/postprocess/field_output.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace regolith::postprocess
{
  template <int dim>
  void
  FieldOutput<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry(
      "Field format",
      "vtu",
      dealii::Patterns::Selection("vtu|hdf5"),
      "vtu: per-rank VTU files with higher-order Lagrange cells, a PVTU per "
      "output time and solution.pvd; hdf5: one HDF5 file per output time "
      "(written by all ranks together) with an XDMF file each and the time "
      "series solution.xdmf (cells split into linear sub-cells, DG values "
      "on both sides of a face kept; 2D and 3D only). The finite-volume "
      "driver always writes vtu.");
  }


  template <int dim>
  FieldFormat
  FieldOutput<dim>::parse_format(dealii::ParameterHandler &prm)
  {
    const bool hdf5 = prm.get("Field format") == "hdf5";
    check_input(!hdf5 || dim > 1,
                "Output/Field format",
                "hdf5 needs Dimension = 2 or 3 (deal.II writes no 1D HDF5); "
                "use vtu in 1D");
    return hdf5 ? FieldFormat::hdf5 : FieldFormat::vtu;
  }


  template <int dim>
  FieldOutput<dim>::FieldOutput(
    const std::string                           &directory,
    std::shared_ptr<const eos::EquationOfState>  eos,
    const FieldFormat                            format,
    std::shared_ptr<const physics::MaterialList> materials)
    : directory(directory)
    , derived(eos, materials)
    , format(format)
  {}


  template <int dim>
  void
  FieldOutput<dim>::write(const dealii::Mapping<dim>    &mapping,
                          const dealii::DoFHandler<dim> &dof_handler,
                          const dg::VectorType          &solution,
                          const double                   time,
                          const dealii::Vector<float>   *blending_factors)
  {
    using namespace dealii;
    const MPI_Comm     comm   = dof_handler.get_communicator();
    const unsigned int degree = dof_handler.get_fe().degree;

    DataOut<dim>          data_out;
    DataOutBase::VtkFlags flags;
    flags.write_higher_order_cells = degree > 1 && format == FieldFormat::vtu;
    flags.time                     = time;
    data_out.set_flags(flags);

    solution.update_ghost_values();
    data_out.attach_dof_handler(dof_handler);
    data_out.add_data_vector(solution, derived);

    Vector<float> rank(dof_handler.get_triangulation().n_active_cells());
    rank = static_cast<float>(Utilities::MPI::this_mpi_process(comm));
    data_out.add_data_vector(rank, "mpi_rank", DataOut<dim>::type_cell_data);
    if (blending_factors)
      data_out.add_data_vector(*blending_factors,
                               "blending_factor",
                               DataOut<dim>::type_cell_data);

    // VTU: one Lagrange cell of degree k per cell; HDF5/XDMF has only
    // linear cells, so each cell is subdivided k times per direction.
    data_out.build_patches(mapping,
                           std::max(1u, degree),
                           DataOut<dim>::curved_inner_cells);
    if (format == FieldFormat::hdf5)
      {
        write_hdf5(data_out, time, comm);
        return;
      }
    Record record;
    record.time      = time;
    record.file_name = data_out.write_vtu_with_pvtu_record(directory + "/",
                                                           "solution",
                                                           records.size(),
                                                           comm,
                                                           4);
    records.push_back(record);

    if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        std::vector<std::pair<double, std::string>> pvd;
        for (const auto &r : records)
          pvd.emplace_back(r.time, r.file_name);
        std::ofstream out(directory + "/solution.pvd");
        DataOutBase::write_pvd_record(out, pvd);
      }
  }


  template <int dim>
  void
  FieldOutput<dim>::write_hdf5(const dealii::DataOut<dim> &data_out,
                               const double                time,
                               const MPI_Comm              comm)
  {
    using namespace dealii;
    // Duplicate vertices must stay: merging them would average the two DG
    // traces on a face (and, in deal.II, only within a rank).
    DataOutBase::DataOutFilter filter(
      DataOutBase::DataOutFilterFlags(/*filter_duplicate_vertices=*/false,
                                      /*xdmf_hdf5_output=*/true));
    data_out.write_filtered_data(filter);

    const std::string base =
      "solution_" + Utilities::int_to_string(records.size(), 4);
    data_out.write_hdf5_parallel(filter, directory + "/" + base + ".h5", comm);

    Record record;
    record.time      = time;
    record.file_name = base + ".h5";
    record.n_nodes = Utilities::MPI::sum<std::uint64_t>(filter.n_nodes(), comm);
    record.n_cells = Utilities::MPI::sum<std::uint64_t>(filter.n_cells(), comm);
    for (unsigned int i = 0; i < filter.n_data_sets(); ++i)
      record.data_sets.emplace_back(filter.get_data_set_name(i),
                                    filter.get_data_set_dim(i));
    records.push_back(record);

    // One XDMF file for this time and the whole series; the HDF5 file is
    // named relative to them (same directory).
    data_out.write_xdmf_file({xdmf_entry(record)},
                             directory + "/" + base + ".xdmf",
                             comm);
    std::vector<XDMFEntry> series;
    for (const auto &r : records)
      series.push_back(xdmf_entry(r));
    data_out.write_xdmf_file(series, directory + "/solution.xdmf", comm);
  }


  template <int dim>
  dealii::XDMFEntry
  FieldOutput<dim>::xdmf_entry(const Record &record) const
  {
    dealii::XDMFEntry entry(record.file_name,
                            record.file_name,
                            record.time,
                            record.n_nodes,
                            record.n_cells,
                            dim,
                            dim);
    for (const auto &[name, n_components] : record.data_sets)
      entry.add_attribute(name, n_components);
    return entry;
  }


  template <int dim>
  std::vector<std::string>
  FieldOutput<dim>::save_state() const
  {
    // time (exact, hexadecimal) file nodes cells name:components,...
    std::vector<std::string> lines;
    for (const auto &r : records)
      {
        char time[64];
        std::snprintf(time, sizeof(time), "%a", r.time);
        std::ostringstream line;
        line << time << ' ' << r.file_name << ' ' << r.n_nodes << ' '
             << r.n_cells << ' ';
        for (const auto &[name, n] : r.data_sets)
          line << name << ':' << n << ',';
        lines.push_back(line.str());
      }
    return lines;
  }


  template <int dim>
  void
  FieldOutput<dim>::restore_state(const std::vector<std::string> &lines)
  {
    records.clear();
    for (const auto &line : lines)
      {
        std::istringstream in(line);
        std::string        time, sets;
        Record             r;
        in >> time >> r.file_name >> r.n_nodes >> r.n_cells;
        AssertThrow(!in.fail(),
                    dealii::ExcMessage("checkpoint: bad field-output record '" +
                                       line + "'"));
        r.time = std::strtod(time.c_str(), nullptr);
        in >> sets;
        for (const auto &set : dealii::Utilities::split_string_list(sets, ','))
          {
            const auto colon = set.rfind(':');
            AssertThrow(colon != std::string::npos,
                        dealii::ExcMessage("checkpoint: bad data set '" + set +
                                           "'"));
            r.data_sets.emplace_back(set.substr(0, colon),
                                     std::stoi(set.substr(colon + 1)));
          }
        records.push_back(r);
      }
  }

  template class FieldOutput<1>;
  template class FieldOutput<2>;
  template class FieldOutput<3>;
} // namespace regolith::postprocess
