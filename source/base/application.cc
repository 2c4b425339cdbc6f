// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// The command line of regolith: reads the parameter file, applies the
// --set overrides, validates everything, then dispatches on Driver and
// Dimension. Errors in the input are reported with the file, the entry and
// what is accepted, and give a non-zero exit status.
#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <regolith/base/application.h>
#include <regolith/base/exceptions.h>
#include <regolith/drivers/dg_driver.h>
#include <regolith/drivers/fv_driver.h>
#include <regolith/drivers/material_point.h>
#include <regolith/eos/library.h>
#include <regolith/io/output_directory.h>
#include <regolith/material/material.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace
{
  using namespace regolith;

  const char *usage =
    "Usage: regolith FILE.prm [options]\n"
    "  --set \"Section/Subsection/Name=value\"  override one parameter "
    "(repeatable)\n"
    "  --refinement-study L                  run L successive global "
    "refinements\n"
    "                                        and print a convergence table\n"
    "  --print-parameters                    print every parameter with its\n"
    "                                        default, documentation and "
    "range\n"
    "  --help                                this text\n"
    "Run under MPI with: mpirun -np N regolith FILE.prm\n"
    "Exit status: 0 success; 1 bad input (file, command line, parameters,\n"
    "  initial data, output directory; nothing is written); 2 the run turned\n"
    "  unphysical (the last good state is written); 3 an internal or system\n"
    "  error (e.g. a full disk); 4 a requested verification check failed.\n"
    "  With several MPI ranks an error found by one rank alone aborts all\n"
    "  ranks with the same status.\n";

  void
  declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii;
    prm.declare_entry("Dimension",
                      "2",
                      Patterns::Integer(1, 3),
                      "Space dimension, 1 to 3.");
    prm.declare_entry("Driver",
                      "dg",
                      Patterns::Selection("dg|finite volume|material point"),
                      "dg: the discontinuous Galerkin solver; finite volume: "
                      "the second-order MUSCL-Hancock reference solver "
                      "(serial; subsection Finite volume); material point: "
                      "the constitutive-model driver (subsection Material "
                      "point).");
    prm.enter_subsection("Material");
    prm.enter_subsection("Equation of state");
    eos::declare_parameters(prm);
    prm.leave_subsection();
    material::declare_parameters(prm);
    prm.leave_subsection();
    drivers::declare_material_point_parameters(prm);
    // The DG driver's parameters do not depend on the dimension.
    drivers::DGDriver<2>::declare_parameters(prm);
    drivers::declare_finite_volume_parameters(prm);
  }

  /// The additional-information part of a deal.II exception.
  std::string
  message_of(const dealii::ExceptionBase &error)
  {
    std::ostringstream text;
    error.print_info(text);
    std::string s = text.str();
    while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
      s.pop_back();
    const auto start = s.find_first_not_of(" \n");
    return start == std::string::npos ? s : s.substr(start);
  }

  /**
   * deal.II names the line of a parse error but not the subsection: find it
   * by following "subsection" and "end" up to that line.
   */
  std::string
  subsection_at_error(const std::string &file_name, const std::string &message)
  {
    const auto start = message.find("Line <");
    if (start == std::string::npos)
      return "";
    const unsigned int line_number =
      std::atoi(message.c_str() + start + std::strlen("Line <"));
    std::ifstream            file(file_name);
    std::vector<std::string> path;
    std::string              line;
    for (unsigned int n = 1; n < line_number && std::getline(file, line); ++n)
      {
        line = dealii::Utilities::trim(line.substr(0, line.find('#')));
        if (line.rfind("subsection ", 0) == 0)
          path.push_back(dealii::Utilities::trim(line.substr(11)));
        else if (line == "end" && !path.empty())
          path.pop_back();
      }
    std::string where;
    for (const auto &name : path)
      where += (where.empty() ? "" : "/") + name;
    return where.empty() ? " (at the top level)" :
                           " (in subsection " + where + ")";
  }

  /// Applies "Section/Sub/Name=value".
  void
  apply_override(dealii::ParameterHandler &prm, const std::string &assignment)
  {
    const auto equal = assignment.find('=');
    check_input(equal != std::string::npos,
                "--set " + assignment,
                "expected \"Section/Name=value\"");
    const std::string path =
      dealii::Utilities::trim(assignment.substr(0, equal));
    const std::string value =
      dealii::Utilities::trim(assignment.substr(equal + 1));
    const auto parts = dealii::Utilities::split_string_list(path, '/');
    for (unsigned int i = 0; i + 1 < parts.size(); ++i)
      prm.enter_subsection(parts[i]);
    try
      {
        prm.set(parts.back(), value);
      }
    catch (const dealii::ExceptionBase &error)
      {
        throw InputError("--set " + assignment + ": " + message_of(error));
      }
    for (unsigned int i = 0; i + 1 < parts.size(); ++i)
      prm.leave_subsection();
  }

  template <int dim>
  void
  run_dg(dealii::ParameterHandler                   &prm,
         std::shared_ptr<const eos::EquationOfState> eos,
         const std::string                          &directory,
         const unsigned int                          study_levels)
  {
    const drivers::DGDriver<dim> driver(prm, eos, MPI_COMM_WORLD);
    const io::OutputDirectory    output(directory,
                                     "Output/Output directory",
                                     MPI_COMM_WORLD);
    driver.execute(directory, study_levels);
  }

  template <int dim>
  void
  run_finite_volume(dealii::ParameterHandler                   &prm,
                    std::shared_ptr<const eos::EquationOfState> eos,
                    const std::string                          &directory,
                    const unsigned int                          study_levels)
  {
    const drivers::FVDriver<dim> driver(prm, eos, MPI_COMM_WORLD);
    const io::OutputDirectory    output(directory,
                                     "Output/Output directory",
                                     MPI_COMM_WORLD);
    driver.execute(directory, study_levels);
  }
} // namespace


namespace
{
  /// How long ranks wait for each other after an error before the run is
  /// aborted (seconds): long enough for every rank to reach an error raised
  /// by a collective check, short enough not to look like a hang.
  constexpr double error_agreement_time = 10.;

  /**
   * Ends a run that failed with exit status @p status. On one rank, prints
   * @p message and returns @p status. On several, the ranks first wait (at
   * most error_agreement_time) for each other on @p error_comm, a
   * communicator used for nothing else: if all of them arrive, the error was
   * found collectively, rank 0 prints it and all return @p status; if not,
   * the error is this rank's own (the others are waiting in some collective
   * call), so this rank prints it and aborts all ranks with @p status,
   * which mpirun returns. Never a hang.
   */
  int
  end_with_error(const int          status,
                 const std::string &message,
                 MPI_Comm           error_comm)
  {
    const unsigned int rank =
      dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
    if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) == 1)
      {
        std::cerr << message << std::endl;
        return status;
      }
    MPI_Request request;
    MPI_Ibarrier(error_comm, &request);
    const auto start = std::chrono::steady_clock::now();
    int        done  = 0;
    while (!done)
      {
        MPI_Test(&request, &done, MPI_STATUS_IGNORE);
        if (done)
          break;
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                          start)
              .count() > error_agreement_time)
          {
            std::cerr << message << " (found on MPI rank " << rank
                      << " alone; aborting all ranks)" << std::endl;
            MPI_Abort(MPI_COMM_WORLD, status);
          }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    if (rank == 0)
      std::cerr << message << std::endl;
    return status;
  }


  /// True if @p file_name holds at least one line that is not blank or a
  /// comment.
  bool
  has_content(const std::string &file_name)
  {
    std::ifstream file(file_name);
    std::string   line;
    while (std::getline(file, line))
      if (!dealii::Utilities::trim(line.substr(0, line.find('#'))).empty())
        return true;
    return false;
  }
} // namespace


int
regolith::run_application(const std::vector<std::string> &arguments)
{
  const bool root =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::string file_name = "<command line>";
  // For agreeing on errors only (end_with_error()).
  const MPI_Comm error_comm =
    dealii::Utilities::MPI::duplicate_communicator(MPI_COMM_WORLD);
  struct FreeCommunicator
  {
    MPI_Comm comm;
    ~FreeCommunicator()
    {
      MPI_Comm c = comm;
      dealii::Utilities::MPI::free_communicator(c);
    }
  } free_error_comm{error_comm};

  try
    {
      std::vector<std::string> overrides;
      std::string              prm_file;
      unsigned int             study_levels     = 0;
      bool                     print_parameters = false;
      const unsigned int       argc             = arguments.size();
      const auto               option_argument  = [&](unsigned int      &i,
                                       const std::string &what) {
        if (i + 1 >= argc)
          throw InputError("option " + arguments[i] +
                           " needs an argument: " + what + "\n" + usage);
        return arguments[++i];
      };
      for (unsigned int i = 0; i < argc; ++i)
        {
          const std::string arg = arguments[i];
          if (arg == "--help" || arg == "-h")
            {
              if (root)
                std::cout << usage;
              return 0;
            }
          else if (arg == "--print-parameters")
            print_parameters = true;
          else if (arg == "--set")
            overrides.push_back(
              option_argument(i, "\"Section/Subsection/Name=value\""));
          else if (arg == "--refinement-study")
            {
              const std::string levels =
                option_argument(i, "a number of levels from 2 to 12");
              check_input(!levels.empty() &&
                            levels.find_first_not_of("0123456789") ==
                              std::string::npos &&
                            levels.size() < 4 && std::stoi(levels) >= 2 &&
                            std::stoi(levels) <= 12,
                          "--refinement-study",
                          "expected a number of levels from 2 to 12, got '" +
                            levels + "'");
              study_levels = std::stoi(levels);
            }
          else if (!arg.empty() && arg[0] == '-')
            throw InputError("unknown option '" + arg + "'\n" + usage);
          else
            {
              if (!prm_file.empty())
                throw InputError("give one parameter file, got '" + prm_file +
                                 "' and '" + arg + "'");
              prm_file = arg;
            }
        }

      dealii::ParameterHandler prm;
      declare_parameters(prm);
      if (print_parameters)
        {
          if (root)
            prm.print_parameters(std::cout, dealii::ParameterHandler::PRM);
          return 0;
        }
      if (prm_file.empty())
        throw InputError(std::string("no parameter file given\n") + usage);

      file_name = prm_file;
      if (!std::filesystem::is_regular_file(prm_file))
        throw InputError("cannot open parameter file '" + prm_file + "'");
      if (!has_content(prm_file))
        throw InputError("the parameter file is empty (no 'set' or "
                         "'subsection' line); start from a file in "
                         "parameter_files/ or see --print-parameters");
      try
        {
          prm.parse_input(prm_file, "", false, false);
        }
      catch (const dealii::ExceptionBase &error)
        {
          throw InputError(message_of(error) +
                           subsection_at_error(prm_file, message_of(error)));
        }
      for (const auto &assignment : overrides)
        apply_override(prm, assignment);

      prm.enter_subsection("Output");
      const std::string directory = prm.get("Output directory");
      prm.leave_subsection();

      if (prm.get("Driver") == "material point")
        {
          drivers::run_material_point(prm, directory);
          return 0;
        }

      prm.enter_subsection("Material");
      prm.enter_subsection("Equation of state");
      std::shared_ptr<const eos::EquationOfState> eos =
        eos::create(prm, "Material/Equation of state");
      prm.leave_subsection();
      prm.leave_subsection();

      const int dim = prm.get_integer("Dimension");
      if (prm.get("Driver") == "finite volume")
        {
          if (dim == 1)
            run_finite_volume<1>(prm, eos, directory, study_levels);
          else if (dim == 2)
            run_finite_volume<2>(prm, eos, directory, study_levels);
          else
            run_finite_volume<3>(prm, eos, directory, study_levels);
        }
      else if (dim == 1)
        run_dg<1>(prm, eos, directory, study_levels);
      else if (dim == 2)
        run_dg<2>(prm, eos, directory, study_levels);
      else
        run_dg<3>(prm, eos, directory, study_levels);

      if (root)
        prm.print_parameters(directory + "/parameters_used.prm",
                             dealii::ParameterHandler::ShortPRM);
    }
  catch (const InputError &error)
    {
      return end_with_error(1,
                            "regolith: error in " + file_name + ": " +
                              error.what(),
                            error_comm);
    }
  catch (const UnphysicalStateError &error)
    {
      return end_with_error(2,
                            std::string("regolith: run stopped: ") +
                              error.what(),
                            error_comm);
    }
  catch (const CheckFailed &error)
    {
      return end_with_error(4,
                            std::string("regolith: ") + error.what(),
                            error_comm);
    }
  catch (const dealii::ExceptionBase &error)
    {
      return end_with_error(3,
                            "regolith: error: " + message_of(error),
                            error_comm);
    }
  catch (const std::exception &error)
    {
      return end_with_error(3,
                            std::string("regolith: error: ") + error.what(),
                            error_comm);
    }
  return 0;
}
