// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// regolith FILE.prm [--set "Section/Name=value"]... [--refinement-study L]
// Reads the parameter file, applies the overrides, validates everything,
// then dispatches on Driver and Dimension.
#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <regolith/base/exceptions.h>
#include <regolith/drivers/dg_driver.h>
#include <regolith/eos/library.h>

#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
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
    "Run under MPI with: mpirun -np N regolith FILE.prm\n";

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
                      Patterns::Selection("dg"),
                      "dg: the discontinuous Galerkin solver.");
    prm.enter_subsection("Material");
    prm.enter_subsection("Equation of state");
    eos::declare_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    // The DG driver's parameters do not depend on the dimension.
    drivers::DGDriver<2>::declare_parameters(prm);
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

  /// Applies "Section/Sub/Name=value".
  void
  apply_override(dealii::ParameterHandler &prm, const std::string &assignment)
  {
    const auto equal = assignment.find('=');
    check_input(equal != std::string::npos,
                "--set " + assignment,
                "expected \"Section/Name=value\"");
    const std::string path  = dealii::Utilities::trim(assignment.substr(0, equal));
    const std::string value = dealii::Utilities::trim(assignment.substr(equal + 1));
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
    driver.execute(directory, study_levels);
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::string file_name = "<command line>";

  try
    {
      std::vector<std::string> overrides;
      std::string              prm_file;
      unsigned int             study_levels     = 0;
      bool                     print_parameters = false;
      for (int i = 1; i < argc; ++i)
        {
          const std::string arg = argv[i];
          if (arg == "--help" || arg == "-h")
            {
              if (root)
                std::cout << usage;
              return 0;
            }
          else if (arg == "--print-parameters")
            print_parameters = true;
          else if (arg == "--set" && i + 1 < argc)
            overrides.push_back(argv[++i]);
          else if (arg == "--refinement-study" && i + 1 < argc)
            {
              const std::string levels = argv[++i];
              check_input(levels.find_first_not_of("0123456789") ==
                              std::string::npos &&
                            std::stoi(levels) >= 2 && std::stoi(levels) <= 12,
                          "--refinement-study",
                          "expected a number of levels from 2 to 12, got '" +
                            levels + "'");
              study_levels = std::stoi(levels);
            }
          else if (!arg.empty() && arg[0] == '-')
            throw InputError("unknown option '" + arg + "'\n" + usage);
          else
            {
              check_input(prm_file.empty(),
                          "command line",
                          "give one parameter file, got '" + prm_file +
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
      check_input(std::filesystem::is_regular_file(prm_file),
                  "command line",
                  "cannot open parameter file '" + prm_file + "'");
      try
        {
          prm.parse_input(prm_file, "", true, true);
        }
      catch (const dealii::ExceptionBase &error)
        {
          throw InputError(message_of(error));
        }
      for (const auto &assignment : overrides)
        apply_override(prm, assignment);

      prm.enter_subsection("Material");
      prm.enter_subsection("Equation of state");
      std::shared_ptr<const eos::EquationOfState> eos =
        eos::create(prm, "Material/Equation of state");
      prm.leave_subsection();
      prm.leave_subsection();

      prm.enter_subsection("Output");
      const std::string directory = prm.get("Output directory");
      prm.leave_subsection();

      const int dim = prm.get_integer("Dimension");
      if (dim == 1)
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
      if (root)
        std::cerr << "regolith: error in " << file_name << ": " << error.what()
                  << std::endl;
      return 1;
    }
  catch (const UnphysicalStateError &error)
    {
      if (root)
        std::cerr << "regolith: run stopped: " << error.what() << std::endl;
      return 2;
    }
  catch (const dealii::ExceptionBase &error)
    {
      std::cerr << "regolith: error: " << message_of(error) << std::endl;
      return 3;
    }
  catch (const std::exception &error)
    {
      std::cerr << "regolith: error: " << error.what() << std::endl;
      return 3;
    }
  return 0;
}
