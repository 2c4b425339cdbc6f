// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <deal.II/distributed/shared_tria.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/vector.h>

#include <regolith/base/exceptions.h>
#include <regolith/io/checkpoint.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>
#include <fcntl.h>
#include <unistd.h>

namespace regolith::io
{
  namespace
  {
    namespace fs = std::filesystem;

    const char *format_line = "regolith checkpoint 1";

    /// Exact text form of a double (C99 hexadecimal floating point).
    std::string
    hex(const double x)
    {
      char text[64];
      std::snprintf(text, sizeof(text), "%a", x);
      return text;
    }

    double
    from_hex(const std::string &text)
    {
      char        *end = nullptr;
      const double x   = std::strtod(text.c_str(), &end);
      AssertThrow(end != text.c_str(),
                  dealii::ExcMessage("checkpoint: bad number '" + text + "'"));
      return x;
    }

    /// fsync() a file or directory, so that a rename after it cannot reach
    /// the disk before the data.
    void
    sync_to_disk(const fs::path &path)
    {
      const int fd = ::open(path.c_str(), O_RDONLY);
      AssertThrow(fd >= 0,
                  dealii::ExcMessage("checkpoint: cannot open " +
                                     path.string() + " to flush it"));
      const int status = ::fsync(fd);
      ::close(fd);
      AssertThrow(status == 0,
                  dealii::ExcMessage("checkpoint: fsync of " + path.string() +
                                     " failed"));
    }

    /// The step of a directory named checkpoint_SSSSSSSS (8 or more
    /// digits), -1 otherwise.
    long
    step_of(const std::string &name)
    {
      const std::string prefix = "checkpoint_";
      if (name.size() < prefix.size() + 8 || name.rfind(prefix, 0) != 0 ||
          name.find_first_not_of("0123456789", prefix.size()) !=
            std::string::npos)
        return -1;
      return std::stol(name.substr(prefix.size()));
    }

    /// Checkpoint directories (complete or not), newest first.
    std::vector<std::pair<long, fs::path>>
    list_checkpoints(const fs::path &directory)
    {
      std::vector<std::pair<long, fs::path>> found;
      std::error_code                        error;
      if (!fs::is_directory(directory, error))
        return found;
      for (const auto &entry : fs::directory_iterator(directory))
        {
          const long step = step_of(entry.path().filename().string());
          if (step >= 0 && entry.is_directory())
            found.emplace_back(step, entry.path());
        }
      std::sort(found.begin(), found.end(), [](const auto &a, const auto &b) {
        return a.first > b.first;
      });
      return found;
    }

    /// state.txt as (key, rest of the line) pairs.
    std::vector<std::pair<std::string, std::string>>
    split_lines(const std::string &text)
    {
      std::vector<std::pair<std::string, std::string>> lines;
      std::istringstream                               in(text);
      std::string                                      line;
      while (std::getline(in, line))
        {
          const auto space = line.find(' ');
          if (space == std::string::npos)
            lines.emplace_back(line, "");
          else
            lines.emplace_back(line.substr(0, space), line.substr(space + 1));
        }
      return lines;
    }

    /**
     * Why the checkpoint in @p path is not complete (empty if it is): a
     * state.txt that starts with the format line and ends with "end", and
     * every file it lists present with the size it records. Its text is
     * returned in @p text.
     */
    std::string
    check_complete(const fs::path &path, std::string &text)
    {
      std::ifstream in(path / "state.txt", std::ios::binary);
      if (!in)
        return "no state.txt";
      std::ostringstream content;
      content << in.rdbuf();
      text             = content.str();
      const auto lines = split_lines(text);
      if (lines.empty() ||
          lines.front().first + " " + lines.front().second != format_line)
        return "state.txt does not start with '" + std::string(format_line) +
               "'";
      if (lines.back().first != "end")
        return "state.txt is cut short";
      for (const auto &[key, value] : lines)
        if (key == "file")
          {
            std::istringstream entry(value);
            std::string        name;
            std::uintmax_t     size = 0;
            entry >> name >> size;
            std::error_code error;
            const auto      actual = fs::file_size(path / name, error);
            if (error)
              return name + " is missing";
            if (actual != size)
              return name + " has " + std::to_string(actual) +
                     " bytes instead of " + std::to_string(size);
          }
      return "";
    }

    /// Runs @p f on rank 0 and rethrows its error, if any, on every rank.
    template <typename F>
    void
    on_root(MPI_Comm comm, const F &f)
    {
      std::string error;
      if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
        try
          {
            f();
          }
        catch (const std::exception &e)
          {
            error = std::string("checkpoint: ") + e.what();
          }
      error = dealii::Utilities::MPI::broadcast(comm, error, 0);
      AssertThrow(error.empty(), dealii::ExcMessage(error));
    }
  } // namespace


  void
  CheckpointSettings::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii;
    prm.enter_subsection("Checkpointing");
    prm.declare_entry("Interval",
                      "0",
                      Patterns::Integer(0),
                      "Steps between checkpoints; 0: none by steps. A run "
                      "with checkpoints also writes one at its end.");
    prm.declare_entry("Wall-clock interval",
                      "0",
                      Patterns::Double(0.),
                      "Wall-clock minutes between checkpoints (>= 0); 0: "
                      "none by time.");
    prm.declare_entry("Directory",
                      "checkpoints",
                      Patterns::DirectoryName(),
                      "Where checkpoint_SSSSSSSS/ (S the step) are written; "
                      "relative to the output directory unless absolute.");
    prm.declare_entry("Keep",
                      "2",
                      Patterns::Integer(1, 1000),
                      "Number of newest checkpoints kept (1 to 1000).");
    prm.declare_entry("Resume",
                      "false",
                      Patterns::Bool(),
                      "Continue from the newest complete checkpoint in "
                      "Directory: its mesh (possibly adapted), solution, "
                      "time, step and output counters; statistics.csv, line "
                      "probes and the field-output series continue without "
                      "gaps or repeated rows. Needs the same dimension, "
                      "degree and coarse mesh (Geometry); the end time, "
                      "step limit, Courant number and limiter may change.");
    prm.leave_subsection();
  }


  void
  CheckpointSettings::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Checkpointing");
    step_interval      = prm.get_integer("Interval");
    wall_clock_minutes = prm.get_double("Wall-clock interval");
    directory          = prm.get("Directory");
    keep               = prm.get_integer("Keep");
    resume             = prm.get_bool("Resume");
    prm.leave_subsection();
    check_input(!directory.empty(),
                "Checkpointing/Directory",
                "must not be empty");
  }


  template <int dim>
  Checkpointer<dim>::Checkpointer(const CheckpointSettings     &settings,
                                  const std::string            &output_dir,
                                  const mesh::BoxGeometry<dim> &geometry,
                                  const std::array<bool, dim>  &periodic,
                                  const unsigned int            degree,
                                  MPI_Comm                      comm,
                                  const bool                    may_write,
                                  const unsigned int            n_components)
    : settings(settings)
    , directory(fs::path(settings.directory).is_absolute() ?
                  settings.directory :
                  output_dir + "/" + settings.directory)
    , geometry(geometry)
    , periodic(periodic)
    , degree(degree)
    , n_components(n_components)
    , comm(comm)
    , may_write(may_write)
  {
    if (!settings.resume)
      return;

    // Rank 0 picks the newest complete checkpoint; all ranks then parse the
    // same text, so they all accept it or throw the same error.
    std::string text, path, notes;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      for (const auto &[step, candidate] : list_checkpoints(directory))
        {
          std::string       candidate_text;
          const std::string why = check_complete(candidate, candidate_text);
          if (why.empty())
            {
              text = candidate_text;
              path = candidate.string();
              break;
            }
          notes += "regolith: skipping incomplete checkpoint " +
                   candidate.string() + " (" + why + ")\n";
        }
    if (!notes.empty())
      std::cerr << notes << std::flush;
    path = dealii::Utilities::MPI::broadcast(comm, path, 0);
    text = dealii::Utilities::MPI::broadcast(comm, text, 0);
    check_input(!path.empty(),
                "Checkpointing/Resume",
                "no complete checkpoint (checkpoint_SSSSSSSS/ with its "
                "state.txt) in '" +
                  directory + "'; set Resume = false to start from t = 0");
    resumed_path = path;
    parse_and_check(text);
    // That step's checkpoint exists: no need to write it again.
    last_written_step = resumed->step;
  }


  template <int dim>
  std::string
  Checkpointer<dim>::describe(const RunState<dim>           &state,
                              const dealii::DoFHandler<dim> &dof_handler) const
  {
    std::ostringstream out;
    out << format_line << '\n'
        << "dimension " << dim << '\n'
        << "degree " << degree << '\n'
        << "components " << dof_handler.get_fe().n_components() << '\n'
        << "mesh " << (dim > 1 ? "p4est" : "cells") << '\n'
        << "ranks " << dealii::Utilities::MPI::n_mpi_processes(comm) << '\n'
        << "cells " << dof_handler.get_triangulation().n_global_active_cells()
        << '\n'
        << "dofs " << dof_handler.n_dofs() << '\n';
    out << "coarse_mesh";
    for (unsigned int d = 0; d < dim; ++d)
      out << ' ' << hex(geometry.lower[d]) << ' ' << hex(geometry.upper[d])
          << ' ' << geometry.subdivisions[d] << ' ' << periodic[d];
    out << '\n'
        << "time " << hex(state.time) << '\n'
        << "next_output " << hex(state.next_output) << '\n'
        << "step " << state.step << '\n'
        << "n_outputs " << state.n_outputs << '\n'
        << "statistics_size " << state.statistics_size << '\n'
        << "removed_energy " << hex(state.removed_energy) << '\n'
        << "deposited_energy " << hex(state.deposited_energy) << '\n'
        << "boundary_fluxes";
    for (const double f : state.boundary_fluxes)
      out << ' ' << hex(f);
    out << '\n';
    const auto &s = state.initial_integrals;
    out << "initial_integrals " << hex(s.mass) << ' ' << hex(s.momentum[0])
        << ' ' << hex(s.momentum[1]) << ' ' << hex(s.momentum[2]) << ' '
        << hex(s.energy) << ' ' << hex(s.min_density) << ' '
        << hex(s.max_density) << ' ' << hex(s.min_pressure) << ' '
        << hex(s.max_pressure) << '\n';
    for (const auto &line : state.report_lines)
      out << "report " << line << '\n';
    for (const auto &line : state.field_outputs)
      out << "field_output " << line << '\n';
    return out.str();
  }


  template <int dim>
  void
  Checkpointer<dim>::parse_and_check(const std::string &text)
  {
    std::map<std::string, std::string> value;
    RunState<dim>                      state;
    for (const auto &[key, rest] : split_lines(text))
      if (key == "report")
        state.report_lines.push_back(rest);
      else if (key == "field_output")
        state.field_outputs.push_back(rest);
      else
        value[key] = rest;
    const std::string where = "the checkpoint " + resumed_path;
    auto              get   = [&](const std::string &key) {
      AssertThrow(value.count(key),
                  dealii::ExcMessage(where + ": state.txt has no '" + key +
                                     "'"));
      return value[key];
    };

    const int saved_dim = std::stoi(get("dimension"));
    check_input(saved_dim == dim,
                "Dimension",
                "is " + std::to_string(dim) + ", but " + where +
                  " was written by a " + std::to_string(saved_dim) +
                  "D run; resume with the same dimension");
    const unsigned int saved_degree = std::stoul(get("degree"));
    check_input(saved_degree == degree,
                "Discretization/Polynomial degree",
                "is " + std::to_string(degree) + ", but " + where +
                  " was written with degree " + std::to_string(saved_degree) +
                  "; resume with the same degree");
    check_input(std::stoul(get("components")) == n_components,
                "Checkpointing/Resume",
                where + " has " + get("components") +
                  " solution components, this run " +
                  std::to_string(n_components) +
                  " (another number of materials?)");
    {
      std::istringstream in(get("coarse_mesh"));
      bool               same = true;
      for (unsigned int d = 0; d < dim; ++d)
        {
          std::string  lo, hi;
          unsigned int n = 0;
          bool         p = false;
          in >> lo >> hi >> n >> p;
          same = same && !in.fail() && from_hex(lo) == geometry.lower[d] &&
                 from_hex(hi) == geometry.upper[d] &&
                 n == geometry.subdivisions[d] && p == periodic[d];
        }
      check_input(same,
                  "Geometry",
                  "the box (corners, subdivisions) or the periodic "
                  "directions differ from those of " +
                    where +
                    "; a checkpoint can only be resumed on the coarse mesh "
                    "it was written on");
    }
    resumed_cells         = std::stoull(get("cells"));
    resumed_dofs          = std::stoull(get("dofs"));
    state.time            = from_hex(get("time"));
    state.next_output     = from_hex(get("next_output"));
    state.step            = std::stoul(get("step"));
    state.n_outputs       = std::stoul(get("n_outputs"));
    state.statistics_size = std::stoull(get("statistics_size"));
    // (Absent from checkpoints written before 2026-12-21.)
    state.removed_energy =
      value.count("removed_energy") ? from_hex(value["removed_energy"]) : 0.;
    state.deposited_energy = value.count("deposited_energy") ?
                               from_hex(value["deposited_energy"]) :
                               0.;
    state.boundary_fluxes.clear();
    if (value.count("boundary_fluxes"))
      {
        std::istringstream in(value["boundary_fluxes"]);
        for (std::string x; in >> x;)
          state.boundary_fluxes.push_back(from_hex(x));
      }
    {
      std::istringstream       in(get("initial_integrals"));
      std::vector<std::string> v(9);
      for (auto &x : v)
        in >> x;
      AssertThrow(!in.fail(),
                  dealii::ExcMessage(where + ": bad initial_integrals"));
      auto &s        = state.initial_integrals;
      s.mass         = from_hex(v[0]);
      s.momentum     = {{from_hex(v[1]), from_hex(v[2]), from_hex(v[3])}};
      s.energy       = from_hex(v[4]);
      s.min_density  = from_hex(v[5]);
      s.max_density  = from_hex(v[6]);
      s.min_pressure = from_hex(v[7]);
      s.max_pressure = from_hex(v[8]);
    }
    resumed = state;
  }


  template <int dim>
  std::unique_ptr<dealii::parallel::TriangulationBase<dim>>
  Checkpointer<dim>::create_triangulation(const bool adaptive) const
  {
    using namespace dealii;
    Assert(resuming(), ExcInternalError());
    auto tria = geometry.create_coarse_triangulation(comm, periodic, adaptive);
    if constexpr (dim > 1)
      dynamic_cast<parallel::distributed::Triangulation<dim> &>(*tria).load(
        resumed_path + "/mesh");
    else
      {
        // Every rank reads the (small) 1D file, then refines the coarse mesh
        // until each saved cell exists: a cell is refined while it is an
        // ancestor of a saved one. Ids are "coarse_n:c1c2...cn".
        saved_cells.clear();
        std::ifstream in(resumed_path + "/cells.bin", std::ios::binary);
        std::uint64_t n_cells = 0, n_values = 0;
        in.read(reinterpret_cast<char *>(&n_cells), sizeof(n_cells));
        in.read(reinterpret_cast<char *>(&n_values), sizeof(n_values));
        for (std::uint64_t c = 0; c < n_cells && in; ++c)
          {
            std::uint32_t length = 0;
            in.read(reinterpret_cast<char *>(&length), sizeof(length));
            std::string id(length, ' ');
            in.read(id.data(), length);
            std::vector<double> values(n_values);
            in.read(reinterpret_cast<char *>(values.data()),
                    n_values * sizeof(double));
            saved_cells[id] = std::move(values);
          }
        AssertThrow(in && saved_cells.size() == n_cells,
                    ExcMessage("checkpoint " + resumed_path +
                               ": cells.bin is unreadable"));
        // A flat adapted mesh (all cells coarse, not the box's coarse
        // mesh): rebuilt from its saved vertices, left to right as
        // adaptivity::adapt_line_mesh numbers its cells, so that CellIds
        // and vertex positions are the same as in the run that wrote it.
        std::vector<double> x;
        {
          std::ifstream lin(resumed_path + "/line_mesh.bin", std::ios::binary);
          std::uint64_t n = 0;
          lin.read(reinterpret_cast<char *>(&n), sizeof(n));
          x.resize(n);
          lin.read(reinterpret_cast<char *>(x.data()), n * sizeof(double));
          AssertThrow(lin && n == n_cells + 1,
                      ExcMessage("checkpoint " + resumed_path +
                                 ": line_mesh.bin is unreadable"));
        }
        bool flat = true;
        for (const auto &[id, values] : saved_cells)
          flat = flat && id.back() == ':';
        const double h_coarse =
          (geometry.upper[0] - geometry.lower[0]) / geometry.subdivisions[0];
        bool coarse = x.size() == geometry.subdivisions[0] + 1;
        for (unsigned int i = 0; coarse && i < x.size(); ++i)
          coarse = std::abs(x[i] - (geometry.lower[0] + i * h_coarse)) <=
                   1e-12 * h_coarse;
        if (flat && !coarse)
          {
            std::vector<Point<dim>>    vertices(x.size());
            std::vector<CellData<dim>> cells(x.size() - 1);
            for (unsigned int i = 0; i < x.size(); ++i)
              vertices[i][0] = x[i];
            for (unsigned int c = 0; c < cells.size(); ++c)
              cells[c].vertices = {c, c + 1};
            tria->clear();
            tria->create_triangulation(vertices, cells, SubCellData());
            // Boundary ids as the box colours them: 0 left, 1 right.
            for (const auto &cell : tria->active_cell_iterators())
              for (const unsigned int f : cell->face_indices())
                if (cell->at_boundary(f))
                  cell->face(f)->set_boundary_id(f);
            if (periodic[0])
              {
                std::vector<GridTools::PeriodicFacePair<
                  typename Triangulation<dim>::cell_iterator>>
                  pairs;
                GridTools::collect_periodic_faces(
                  static_cast<Triangulation<dim> &>(*tria),
                  0,
                  1,
                  0,
                  pairs);
                tria->add_periodicity(pairs);
              }
          }
        std::set<std::string> ancestors;
        for (const auto &[id, values] : saved_cells)
          {
            const auto        underscore = id.find('_'), colon = id.find(':');
            const std::string coarse = id.substr(0, underscore);
            const std::string path   = id.substr(colon + 1);
            for (unsigned int k = 0; k < path.size(); ++k)
              ancestors.insert(coarse + "_" + std::to_string(k) + ":" +
                               path.substr(0, k));
          }
        for (bool refined = true; refined;)
          {
            refined = false;
            for (const auto &cell : tria->active_cell_iterators())
              if (ancestors.count(cell->id().to_string()))
                {
                  cell->set_refine_flag();
                  refined = true;
                }
            if (refined)
              tria->execute_coarsening_and_refinement();
          }
      }
    AssertThrow(tria->n_global_active_cells() == resumed_cells,
                ExcMessage("checkpoint " + resumed_path + ": the mesh has " +
                           std::to_string(tria->n_global_active_cells()) +
                           " cells, state.txt says " +
                           std::to_string(resumed_cells)));
    return tria;
  }


  template <int dim>
  void
  Checkpointer<dim>::read_solution(const dealii::DoFHandler<dim> &dof_handler,
                                   dg::VectorType &solution) const
  {
    using namespace dealii;
    AssertThrow(dof_handler.n_dofs() == resumed_dofs,
                ExcMessage("checkpoint " + resumed_path + ": " +
                           std::to_string(dof_handler.n_dofs()) +
                           " DoFs, state.txt says " +
                           std::to_string(resumed_dofs)));
    if constexpr (dim > 1)
      {
        parallel::distributed::SolutionTransfer<dim, dg::VectorType> transfer(
          dof_handler);
        transfer.deserialize(solution);
      }
    else
      {
        Vector<double> values(dof_handler.get_fe().n_dofs_per_cell());
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              const auto saved = saved_cells.find(cell->id().to_string());
              AssertThrow(saved != saved_cells.end() &&
                            saved->second.size() == values.size(),
                          ExcMessage("checkpoint " + resumed_path +
                                     ": no values for cell " +
                                     cell->id().to_string()));
              std::copy(saved->second.begin(),
                        saved->second.end(),
                        values.begin());
              cell->set_dof_values(values, solution);
            }
        saved_cells.clear();
      }
  }


  template <int dim>
  void
  Checkpointer<dim>::write_cells(const dealii::DoFHandler<dim> &dof_handler,
                                 const dg::VectorType          &solution,
                                 const std::string             &file_name) const
  {
    using namespace dealii;
    using CellValues = std::pair<std::string, std::vector<double>>;
    std::vector<CellValues> local;
    Vector<double>          values(dof_handler.get_fe().n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_values(solution, values);
          local.emplace_back(cell->id().to_string(),
                             std::vector<double>(values.begin(), values.end()));
        }
    const auto gathered = Utilities::MPI::gather(comm, local, 0);
    on_root(comm, [&]() {
      std::map<std::string, const std::vector<double> *> by_id;
      for (const auto &part : gathered)
        for (const auto &[id, v] : part)
          by_id[id] = &v;
      std::ofstream       out(file_name, std::ios::binary);
      const std::uint64_t n_cells = by_id.size(), n_values = values.size();
      out.write(reinterpret_cast<const char *>(&n_cells), sizeof(n_cells));
      out.write(reinterpret_cast<const char *>(&n_values), sizeof(n_values));
      // The mesh's own cell order (the same on every rank count).
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          const std::string   id     = cell->id().to_string();
          const std::uint32_t length = id.size();
          out.write(reinterpret_cast<const char *>(&length), sizeof(length));
          out.write(id.data(), length);
          out.write(reinterpret_cast<const char *>(by_id.at(id)->data()),
                    n_values * sizeof(double));
        }
      AssertThrow(out.good(), ExcMessage("cannot write " + file_name));

      // The vertices from left to right: what a flat adapted 1D mesh is
      // rebuilt from.
      std::vector<double> x;
      for (const auto &cell : dof_handler.active_cell_iterators())
        x.push_back(cell->vertex(0)[0]);
      std::sort(x.begin(), x.end());
      x.push_back(geometry.upper[0]);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->vertex(1)[0] >= x.back() - 1e-12 * std::abs(x.back()))
          x.back() = cell->vertex(1)[0];
      std::ofstream lout(fs::path(file_name).parent_path() / "line_mesh.bin",
                         std::ios::binary);
      const std::uint64_t n = x.size();
      lout.write(reinterpret_cast<const char *>(&n), sizeof(n));
      lout.write(reinterpret_cast<const char *>(x.data()), n * sizeof(double));
      AssertThrow(lout.good(), ExcMessage("cannot write line_mesh.bin"));
    });
  }


  template <int dim>
  void
  Checkpointer<dim>::remove_checkpoints(const unsigned int keep_newest,
                                        const unsigned int above_step) const
  {
    unsigned int kept = 0;
    for (const auto &[step, path] : list_checkpoints(directory))
      if (step > static_cast<long>(above_step) || ++kept > keep_newest)
        fs::remove_all(path);
  }


  template <int dim>
  std::string
  Checkpointer<dim>::write(const dealii::DoFHandler<dim> &dof_handler,
                           const dg::VectorType          &solution,
                           const RunState<dim>           &state)
  {
    using namespace dealii;
    if (!may_write)
      return "";
    const std::string name =
      "checkpoint_" + Utilities::int_to_string(state.step, 8);
    const fs::path final_path = fs::path(directory) / name;
    const fs::path temporary  = fs::path(directory) / (name + ".tmp");
    if (state.step == last_written_step)
      return final_path.string();

    on_root(comm, [&]() {
      fs::create_directories(directory);
      // .tmp directories are what a killed run left behind.
      for (const auto &entry : fs::directory_iterator(directory))
        if (entry.path().extension() == ".tmp")
          fs::remove_all(entry.path());
      fs::create_directory(temporary);
    });

    if constexpr (dim > 1)
      {
        const auto &tria =
          dynamic_cast<const parallel::distributed::Triangulation<dim> &>(
            dof_handler.get_triangulation());
        parallel::distributed::SolutionTransfer<dim, dg::VectorType> transfer(
          dof_handler);
        solution.update_ghost_values();
        transfer.prepare_for_serialization(solution);
        tria.save((temporary / "mesh").string());
      }
    else
      write_cells(dof_handler, solution, (temporary / "cells.bin").string());

    const std::string header = describe(state, dof_handler);
    on_root(comm, [&]() {
      std::vector<fs::path> files;
      for (const auto &entry : fs::directory_iterator(temporary))
        files.push_back(entry.path());
      std::sort(files.begin(), files.end());
      std::ostringstream text;
      text << header;
      for (const auto &file : files)
        {
          sync_to_disk(file);
          text << "file " << file.filename().string() << ' '
               << fs::file_size(file) << '\n';
        }
      text << "end\n";
      {
        std::ofstream out(temporary / "state.txt", std::ios::binary);
        out << text.str();
        out.close();
        AssertThrow(!out.fail(), ExcMessage("cannot write state.txt"));
      }
      sync_to_disk(temporary / "state.txt");
      sync_to_disk(temporary);
      // The rename is the commit. A checkpoint of the same step from an
      // earlier run is moved aside first (older ones stay valid meanwhile).
      const fs::path old = fs::path(directory) / (name + ".old.tmp");
      if (fs::exists(final_path))
        fs::rename(final_path, old);
      fs::rename(temporary, final_path);
      sync_to_disk(directory);
      fs::remove_all(old);
      // Newer checkpoints belong to a continuation that this run replaces
      // (it resumed from an older one, or started again).
      remove_checkpoints(settings.keep, state.step);
    });
    last_written_step = state.step;
    wall_clock.restart();
    return final_path.string();
  }


  template <int dim>
  std::string
  Checkpointer<dim>::write_if_due(const dealii::DoFHandler<dim> &dof_handler,
                                  const dg::VectorType          &solution,
                                  const RunState<dim>           &state)
  {
    if (!may_write || !settings.enabled())
      return "";
    bool due =
      settings.step_interval > 0 && state.step % settings.step_interval == 0;
    if (!due && settings.wall_clock_minutes > 0.)
      // Rank 0's clock decides, so that all ranks write together.
      due =
        dealii::Utilities::MPI::broadcast(comm, wall_clock.wall_time(), 0) >=
        60. * settings.wall_clock_minutes;
    return due ? write(dof_handler, solution, state) : "";
  }


  template <int dim>
  std::string
  Checkpointer<dim>::write_last_good(const dealii::DoFHandler<dim> &dof_handler,
                                     const dg::VectorType          &solution,
                                     const RunState<dim>           &state)
  {
    // write() removes the newer checkpoints, which hold the bad state.
    if (last_written_step != dealii::numbers::invalid_unsigned_int &&
        last_written_step > state.step)
      last_written_step = dealii::numbers::invalid_unsigned_int;
    return write(dof_handler, solution, state);
  }

  template class Checkpointer<1>;
  template class Checkpointer<2>;
  template class Checkpointer<3>;
} // namespace regolith::io
