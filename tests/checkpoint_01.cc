// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Checkpoint/restart continues a run exactly. For 1D (Sod, degree 2, shared
// triangulation, own cell format), 2D (periodic isentropic vortex, degree
// 2, a locally refined patch with hanging faces, HDF5 fields) and 3D (a
// Riemann problem along x, degree 1, VTU fields), with statistics rows, line
// probes and field outputs falling inside both halves (3D: a Riemann problem
// with the pressure ratio 2, which unlimited degree 1 keeps admissible at every
// point the guard checks; Sod's face traces reach negative energies there,
// and with a limiter the limiter's active set amplifies the round-off
// between rank counts beyond the 1e-12 asserted here):
//  A) 2N steps straight against N steps + checkpoint + resume to 2N, on the
//     same ranks (this program runs on 1 and on 2 ranks): statistics.csv,
//     every line probe, the VTU fields and the field-output series (PVD or
//     XDMF) must be identical files (but for deal.II's date line), and the
//     final solutions identical bit for bit (max |difference| = 0).
//  B) on 2 ranks only: a checkpoint written on 1 rank resumed on 2, and one
//     written on 2 resumed on 1. p4est repartitions the mesh; the result
//     must agree with the straight 2-rank run to round-off (|difference|
//     <= 1e-12 relative to the largest value; statistics rows to 1e-10,
//     relative, with round-off zeros such as a 1e-19 momentum counted as
//     absolute differences).
// Each case runs twice: on its fixed mesh and adaptively (Mesh refinement
// every 4 steps, so that the mesh also changes at the checkpoint's step).
#include <deal.II/base/mpi.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_system.h>

#include <regolith/base/application.h>
#include <regolith/drivers/dg_driver.h>
#include <regolith/eos/library.h>
#include <regolith/io/checkpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

namespace
{
  using namespace regolith;
  using CellValues = std::map<std::string, std::vector<double>>;

  const unsigned int n_half = 12;

  std::string
  case_text(const int dim)
  {
    if (dim == 1)
      return R"(set Dimension = 1
subsection Geometry
  set Global refinements = 6
end
subsection Initial conditions
  set Type = Riemann problem
end
subsection Boundary conditions
  set Types = 0: outflow, 1: outflow
end
subsection Discretization
  set Polynomial degree = 2
end
subsection Shock capturing
  set Positivity limiter = true
  set Indicator blending = true
end
subsection Time stepping
  set Courant number = 0.3
  set End time       = 1
end
subsection Output
  set Output interval = 0.007
  set Statistics interval = 5
  subsection Line probe
    set Number of points = 11
  end
end
)";
    if (dim == 2)
      return R"(set Dimension = 2
subsection Geometry
  set Global refinements = 1
  set Local refinements = 1
  set Local refinement box = 3, 3; 7, 7
  subsection Box
    set Lower corner = 0, 0
    set Upper corner = 10, 10
    set Subdivisions = 4, 4
  end
end
subsection Initial conditions
  set Type = isentropic vortex
end
subsection Boundary conditions
  set Types = 0: periodic, 1: periodic, 2: periodic, 3: periodic
end
subsection Discretization
  set Polynomial degree = 2
end
subsection Time stepping
  set End time = 10
end
subsection Output
  set Field format = hdf5
  set Output interval = 0.1
  set Statistics interval = 5
  subsection Line probe
    set Number of points = 7
    set Start point = 1, 5
    set End point = 9, 5
  end
end
)";
    return R"(set Dimension = 3
subsection Geometry
  subsection Box
    set Subdivisions = 8, 2, 2
  end
end
subsection Initial conditions
  set Type = Riemann problem
  subsection Riemann problem
    set Right state = 0.5, 0, 0.5
  end
end
subsection Boundary conditions
  set Types = 0: outflow, 1: outflow
end
subsection Discretization
  set Polynomial degree = 1
end
subsection Time stepping
  set End time = 1
end
subsection Output
  set Output interval = 0.02
  set Statistics interval = 5
  subsection Line probe
    set Number of points = 9
  end
end
)";
  }

  /// Adaptation every 4 steps on density gradients.
  std::string
  adaptation_text(const int dim)
  {
    const unsigned int base = dim == 1 ? 6 : dim == 2 ? 2 : 0;
    return "subsection Mesh refinement\n  set Enable = true\n"
           "  set Interval = 4\n  set Criteria = density gradient\n"
           "  set Minimum level = " +
           std::to_string(base > 0 ? base - 1 : 0) +
           "\n  set Maximum level = " + std::to_string(base + 1) +
           "\n  set Refine threshold = 0.2\n  set Coarsen threshold = 0.05\n"
           "end\n";
  }

  /// The case with its output directory, step limit and checkpointing.
  std::string
  prm_text(const int          dim,
           const std::string &directory,
           const unsigned int max_steps,
           const bool         resume,
           const bool         adaptive)
  {
    return case_text(dim) + (adaptive ? adaptation_text(dim) : "") +
           "subsection Time stepping\n" +
           "  set Maximum number of steps = " + std::to_string(max_steps) +
           "\nend\nsubsection Output\n  set Output directory = " + directory +
           "\n  set Screen output = quiet\nend\n" +
           "subsection Checkpointing\n  set Interval = " +
           std::to_string(n_half) +
           "\n  set Resume = " + (resume ? "true" : "false") + "\nend\n";
  }

  void
  declare(dealii::ParameterHandler &prm, const int dim)
  {
    prm.declare_entry("Dimension", "2", dealii::Patterns::Integer(1, 3));
    prm.enter_subsection("Material");
    prm.enter_subsection("Equation of state");
    eos::declare_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    if (dim == 1)
      drivers::DGDriver<1>::declare_parameters(prm);
    else if (dim == 2)
      drivers::DGDriver<2>::declare_parameters(prm);
    else
      drivers::DGDriver<3>::declare_parameters(prm);
  }

  std::shared_ptr<const eos::EquationOfState>
  read_eos(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    prm.enter_subsection("Equation of state");
    std::shared_ptr<const eos::EquationOfState> eos =
      eos::create(prm, "Material/Equation of state");
    prm.leave_subsection();
    prm.leave_subsection();
    return eos;
  }

  /// Runs the DG driver on @p comm (which may be a part of the ranks).
  template <int dim>
  void
  run_on(const std::string &text, MPI_Comm comm)
  {
    dealii::ParameterHandler prm;
    declare(prm, dim);
    prm.parse_input_from_string(text, "", true);
    const drivers::DGDriver<dim> driver(prm, read_eos(prm), comm);
    prm.enter_subsection("Output");
    const std::string directory = prm.get("Output directory");
    prm.leave_subsection();
    driver.execute(directory, 0);
  }

  /// The newest checkpoint of a run, cell by cell, on rank 0.
  template <int dim>
  CellValues
  read_final_solution(const std::string &text, MPI_Comm comm)
  {
    using namespace dealii;
    ParameterHandler prm;
    declare(prm, dim);
    prm.parse_input_from_string(text, "", true);
    const auto             eos = read_eos(prm);
    mesh::BoxGeometry<dim> geometry;
    geometry.parse_parameters(prm);
    problem::FlowProblem<dim> problem;
    problem.parse_parameters(prm, eos, geometry);
    prm.enter_subsection("Discretization");
    const unsigned int degree = prm.get_integer("Polynomial degree");
    prm.leave_subsection();
    prm.enter_subsection("Output");
    const std::string directory = prm.get("Output directory");
    prm.leave_subsection();

    io::CheckpointSettings settings;
    settings.resume = true;
    io::Checkpointer<dim> checkpoint(settings,
                                     directory,
                                     geometry,
                                     problem.periodic,
                                     degree,
                                     comm,
                                     false);
    const auto            tria = checkpoint.create_triangulation(false);
    FESystem<dim>         fe(FE_DGQ<dim>(degree), dim + 2);
    DoFHandler<dim>       dof_handler(*tria);
    dof_handler.distribute_dofs(fe);
    dg::VectorType solution(dof_handler.locally_owned_dofs(), comm);
    checkpoint.read_solution(dof_handler, solution);

    CellValues     local;
    Vector<double> values(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_values(solution, values);
          local[cell->id().to_string()].assign(values.begin(), values.end());
        }
    CellValues all;
    for (const auto &part : Utilities::MPI::gather(comm, local, 0))
      all.insert(part.begin(), part.end());
    return all;
  }

  /// max |a - b| over all DoFs, and max |a|; -1 if the meshes differ.
  std::pair<double, double>
  difference(const CellValues &a, const CellValues &b)
  {
    if (a.size() != b.size())
      return {-1., 0.};
    double diff = 0., scale = 0.;
    for (const auto &[id, va] : a)
      {
        const auto vb = b.find(id);
        if (vb == b.end() || vb->second.size() != va.size())
          return {-1., 0.};
        for (unsigned int i = 0; i < va.size(); ++i)
          {
            diff  = std::max(diff, std::abs(va[i] - vb->second[i]));
            scale = std::max(scale, std::abs(va[i]));
          }
      }
    return {diff, scale};
  }

  /// A file's text without deal.II's "generated on <date>" line.
  std::string
  contents(const std::string &file_name)
  {
    std::ifstream in(file_name, std::ios::binary);
    if (!in)
      return "<missing " + file_name + ">";
    std::string text, line;
    while (std::getline(in, line))
      if (line.find("generated by the deal.II library on") == std::string::npos)
        text += line + '\n';
    return text;
  }

  /// Largest difference |a - b| / (max(|a|, |b|) + 1e-5) between the
  /// numbers of two CSV files with the same layout; -1 if the layouts
  /// differ.
  double
  csv_difference(const std::string &a, const std::string &b)
  {
    std::istringstream ia(contents(a)), ib(contents(b));
    std::string        la, lb;
    double             diff = 0.;
    while (true)
      {
        const bool more_a = bool(std::getline(ia, la)),
                   more_b = bool(std::getline(ib, lb));
        if (more_a != more_b)
          return -1.;
        if (!more_a)
          return diff;
        std::istringstream ra(la), rb(lb);
        std::string        xa, xb;
        while (std::getline(ra, xa, ','))
          {
            if (!std::getline(rb, xb, ','))
              return -1.;
            char        *end;
            const double va = std::strtod(xa.c_str(), &end);
            if (end == xa.c_str())
              continue; // the header
            const double vb = std::strtod(xb.c_str(), nullptr);
            // Relative, but round-off zeros (momentum ~1e-19) are absolute.
            diff = std::max(diff,
                            std::abs(va - vb) /
                              (std::max(std::abs(va), std::abs(vb)) + 1e-5));
          }
      }
  }

  /// The output files that must match: statistics, line probes, series.
  std::vector<std::string>
  compared_files(const std::string &directory, const int dim)
  {
    std::vector<std::string> names = {"statistics.csv",
                                      dim == 2 ? "solution.xdmf" :
                                                 "solution.pvd"};
    for (const auto &entry : std::filesystem::directory_iterator(directory))
      {
        const std::string name = entry.path().filename().string();
        if (name.rfind("line_probe_", 0) == 0 ||
            name.find(".vtu") != std::string::npos)
          names.push_back(name);
      }
    std::sort(names.begin(), names.end());
    return names;
  }

  template <int dim>
  void
  same_ranks(const bool adaptive)
  {
    const std::string suffix = adaptive ? "_adaptive" : "";
    const MPI_Comm    comm   = MPI_COMM_WORLD;
    const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    const std::string straight =
      "straight_" + std::to_string(dim) + "d" + suffix;
    const std::string split = "split_" + std::to_string(dim) + "d" + suffix;
    if (root) // a clean start: files of an earlier run would be counted
      for (const auto &directory : {straight, split})
        std::filesystem::remove_all(directory);
    auto run = [&](const std::string &text) {
      if (root)
        std::ofstream("case.prm") << text;
      MPI_Barrier(comm);
      return run_application({"case.prm"});
    };
    int status = run(prm_text(dim, straight, 2 * n_half, false, adaptive));
    status += run(prm_text(dim, split, n_half, false, adaptive));
    status += run(prm_text(dim, split, 2 * n_half, true, adaptive));

    const auto files = compared_files(straight, dim);
    bool       same  = files.size() > 3;
    for (const auto &name : files)
      same =
        same && contents(straight + "/" + name) == contents(split + "/" + name);
    const auto [diff, scale] =
      difference(read_final_solution<dim>(
                   prm_text(dim, straight, 2 * n_half, false, adaptive),
                   comm),
                 read_final_solution<dim>(
                   prm_text(dim, split, 2 * n_half, false, adaptive),
                   comm));
    if (root)
      std::cout << dim << "D" << suffix << ": exit statuses " << status
                << ", statistics, line probes and field series identical ("
                << files.size() << " files): " << (same ? "yes" : "no")
                << ", max |w_straight - w_resumed| = " << diff << std::endl;
  }

  /// Written on one rank count, resumed on the other.
  template <int dim>
  void
  other_ranks(const bool adaptive)
  {
    const std::string suffix = adaptive ? "_adaptive" : "";
    const MPI_Comm    world  = MPI_COMM_WORLD;
    const bool root = dealii::Utilities::MPI::this_mpi_process(world) == 0;
    const std::string straight =
      "straight_" + std::to_string(dim) + "d" + suffix;
    const std::string up   = "one_to_two_" + std::to_string(dim) + "d" + suffix;
    const std::string down = "two_to_one_" + std::to_string(dim) + "d" + suffix;
    if (root)
      for (const auto &directory : {up, down})
        std::filesystem::remove_all(directory);
    if (root)
      run_on<dim>(prm_text(dim, up, n_half, false, adaptive), MPI_COMM_SELF);
    MPI_Barrier(world);
    run_on<dim>(prm_text(dim, up, 2 * n_half, true, adaptive), world);
    run_on<dim>(prm_text(dim, down, n_half, false, adaptive), world);
    if (root)
      run_on<dim>(prm_text(dim, down, 2 * n_half, true, adaptive),
                  MPI_COMM_SELF);
    MPI_Barrier(world);

    const auto reference = read_final_solution<dim>(
      prm_text(dim, straight, 2 * n_half, false, adaptive),
      world);
    for (const auto &directory : {up, down})
      {
        const auto [diff, scale] =
          difference(reference,
                     read_final_solution<dim>(
                       prm_text(dim, directory, 2 * n_half, false, adaptive),
                       world));
        const double rows = csv_difference(straight + "/statistics.csv",
                                           directory + "/statistics.csv");
        if (root)
          std::cout << directory << ": solution agrees to 1e-12: "
                    << (diff >= 0. && diff <= 1e-12 * scale ? "yes" : "no")
                    << ", statistics rows agree to 1e-10: "
                    << (rows >= 0. && rows <= 1e-10 ? "yes" : "no")
                    << std::endl;
      }
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const bool adaptive : {false, true})
    {
      same_ranks<1>(adaptive);
      same_ranks<2>(adaptive);
      same_ranks<3>(adaptive);
      if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1)
        {
          other_ranks<1>(adaptive);
          other_ranks<2>(adaptive);
          other_ranks<3>(adaptive);
        }
    }
}
