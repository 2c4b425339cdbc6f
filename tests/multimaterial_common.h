// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Shared by the multimaterial_* tests: a run of the application on a
// parameter text and the CSV files it writes.
#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <regolith/base/application.h>
#include <regolith/eos/library.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace multimaterial_test
{
  /// A CSV file: the header's column names and the rows.
  struct Table
  {
    std::vector<std::string>         columns;
    std::vector<std::vector<double>> rows;

    /// The value of column @p name in row @p row (NaN if there is none).
    double
    get(const std::string &name, const std::size_t row) const
    {
      for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == name && row < rows.size())
          return rows[row][i];
      return std::nan("");
    }
  };

  inline Table
  read_csv(const std::string &file)
  {
    Table         table;
    std::ifstream in(file);
    std::string   line;
    std::getline(in, line);
    std::stringstream names(line);
    for (std::string name; std::getline(names, name, ',');)
      table.columns.push_back(name);
    while (std::getline(in, line))
      {
        std::vector<double> row;
        std::stringstream   items(line);
        for (std::string item; std::getline(items, item, ',');)
          row.push_back(std::stod(item));
        table.rows.push_back(row);
      }
    return table;
  }

  /// Runs the application on @p text in a fresh directory "out" (the
  /// text's Output directory), its screen output kept away from stdout.
  inline int
  run(const std::string &text, std::string *log = nullptr)
  {
    // One rank clears and writes; all run.
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      {
        std::filesystem::remove_all("out");
        std::ofstream("case.prm") << text;
      }
    MPI_Barrier(MPI_COMM_WORLD);
    std::ostringstream captured;
    auto              *old    = std::cout.rdbuf(captured.rdbuf());
    const int          status = regolith::run_application({"case.prm"});
    std::cout.rdbuf(old);
    if (log)
      *log = captured.str();
    return status;
  }

  /// The prm text of subsection Multi-material/Material @p index: @p eos
  /// is the text inside its Equation of state subsection.
  inline std::string
  material_section(const unsigned int index,
                   const std::string &name,
                   const std::string &region,
                   const std::string &eos,
                   const std::string &density,
                   const std::string &velocity,
                   const std::string &pressure)
  {
    return "  subsection Material " + std::to_string(index) +
           "\n    set Name = " + name + "\n    set Region = " + region +
           "\n    subsection Equation of state\n" + eos +
           "    end\n    subsection Initial state\n      set Density = " +
           density + "\n      set Velocity = " + velocity +
           "\n      set Pressure = " + pressure + "\n    end\n  end\n";
  }

  /// An equation of state from the text of its prm section.
  inline std::shared_ptr<const regolith::eos::EquationOfState>
  make_eos(const std::string &text)
  {
    dealii::ParameterHandler prm;
    regolith::eos::declare_parameters(prm);
    prm.parse_input_from_string(text);
    return regolith::eos::create(prm, "Equation of state");
  }

  /// The tenuous background gas of the steel tests: ideal gas 5/3.
  inline const char *const monatomic_gas = "set Model = ideal gas\n"
                                           "subsection Ideal gas\n"
                                           "  set Gamma = 1.6666666666666667\n"
                                           "end\n";

  /// Mie-Gruneisen steel without tension (p >= 0, no cold curve below
  /// rho0), as in the impact prm before 2026-12-20 (session 4).
  inline const char *const steel_without_tension =
    "set Model = Mie-Gruneisen\n"
    "subsection Mie-Gruneisen\n"
    "  set Minimum pressure = 0\n"
    "  set Tension cutoff start = 1\n"
    "  set Tension cutoff zero = 1\n"
    "end\n";

  /// A number from summary.json in "out" (NaN if it is not there).
  inline double
  summary_value(const std::string &key)
  {
    std::ifstream     in("out/summary.json");
    std::stringstream text;
    text << in.rdbuf();
    const std::string all = text.str();
    const auto        at  = all.find("\"" + key + "\":");
    return at == std::string::npos ? std::nan("") :
                                     std::stod(all.substr(at + key.size() + 3));
  }

  /// The last line probe of the run in "out".
  inline Table
  last_line_probe()
  {
    std::string last;
    for (const auto &entry : std::filesystem::directory_iterator("out"))
      if (entry.path().filename().string().rfind("line_probe_", 0) == 0)
        last = std::max(last, entry.path().string());
    return read_csv(last);
  }
} // namespace multimaterial_test
