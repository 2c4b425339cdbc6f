// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/exceptions.h>
#include <deal.II/base/numbers.h>
#include <deal.II/base/utilities.h>

#include <regolith/base/exceptions.h>
#include <regolith/problem/expression_solution.h>

#include <cmath>
#include <map>
#include <sstream>

namespace regolith::problem
{
  namespace
  {
    std::string
    variable_names(const int dim)
    {
      return std::string(dim == 1 ? "x" : (dim == 2 ? "x,y" : "x,y,z")) + ",t";
    }

    std::map<std::string, double>
    parse_constants(const std::string &text, const std::string &entry)
    {
      std::map<std::string, double> constants;
      for (const std::string &item :
           dealii::Utilities::split_string_list(text, ','))
        {
          const auto pair = dealii::Utilities::split_string_list(item, '=');
          check_input(pair.size() == 2,
                      entry,
                      "expected 'name=value, name=value, ...', got '" + item +
                        "'");
          try
            {
              constants[pair[0]] = dealii::Utilities::string_to_double(pair[1]);
            }
          catch (...)
            {
              throw InputError("Parameter <" + entry + ">: '" + pair[1] +
                               "' is not a number");
            }
        }
      return constants;
    }

  } // namespace


  template <int dim>
  void
  ExpressionSolution<dim>::declare_parameters(
    dealii::ParameterHandler &prm,
    const std::string        &default_density,
    const std::string        &default_velocity,
    const std::string        &default_pressure)
  {
    using dealii::Patterns::Anything;
    prm.declare_entry(
      "Constants",
      "",
      Anything(),
      "Constants usable in the expressions (pi is predefined), as "
      "'name=value, name=value'.");
    prm.declare_entry("Density",
                      default_density,
                      Anything(),
                      "Density in kg/m^3 (> 0), an expression of x, y, z "
                      "(up to the dimension) and t.");
    prm.declare_entry("Velocity",
                      default_velocity,
                      Anything(),
                      "Velocity in m/s: one expression per direction, "
                      "separated by ';' (one expression is used for every "
                      "direction).");
    prm.declare_entry("Pressure",
                      default_pressure,
                      Anything(),
                      "Pressure in Pa, an expression of x, y, z and t.");
    prm.declare_entry("Is exact solution",
                      "false",
                      dealii::Patterns::Bool(),
                      "true if the expressions solve the Euler equations for "
                      "all t (e.g. an advected density wave): error norms and "
                      "refinement studies then compare against them.");
  }


  template <int dim>
  ExpressionSolution<dim>::ExpressionSolution(dealii::ParameterHandler &prm,
                                              const std::string        &path,
                                              const dealii::Point<dim> &probe)
  {
    auto constants = parse_constants(prm.get("Constants"), path + "/Constants");
    constants.emplace("pi", dealii::numbers::PI);
    const std::string variables = variable_names(dim);

    auto make = [&](const std::string &name, const unsigned int n_components) {
      std::vector<std::string> expressions =
        dealii::Utilities::split_string_list(prm.get(name), ';');
      if (expressions.size() == 1 && n_components > 1)
        expressions.resize(n_components, expressions[0]);
      check_input(expressions.size() == n_components,
                  path + "/" + name,
                  "give " + std::to_string(n_components) +
                    " expression(s) separated by ';'");
      auto parser = std::make_unique<dealii::FunctionParser<dim>>(n_components);
      try
        {
          parser->initialize(variables, expressions, constants, true);
          // muparser compiles lazily: evaluate once to catch errors now.
          for (unsigned int c = 0; c < n_components; ++c)
            {
              const double v = parser->value(probe, c);
              check_input(std::isfinite(v),
                          path + "/" + name,
                          "the expression is not finite at the lower corner");
            }
        }
      catch (const InputError &)
        {
          throw;
        }
      catch (const dealii::ExceptionBase &error)
        {
          // Keep muparser's own words, not deal.II's stack trace.
          std::ostringstream info;
          error.print_info(info);
          throw InputError(
            "Parameter <" + path + "/" + name + ">: cannot parse '" +
            prm.get(name) + "' as expression(s) of " + variables +
            ", pi and the Constants: " + dealii::Utilities::trim(info.str()));
        }
      return parser;
    };
    exact    = prm.get_bool("Is exact solution");
    density  = make("Density", 1);
    velocity = make("Velocity", dim);
    pressure = make("Pressure", 1);
    check_input(density->value(probe) > 0.,
                path + "/Density",
                "must be > 0 (checked at the lower corner)");
  }


  template <int dim>
  PrimitiveState<dim>
  ExpressionSolution<dim>::value(const dealii::Point<dim> &x,
                                 const double              time) const
  {
    density->set_time(time);
    velocity->set_time(time);
    pressure->set_time(time);
    PrimitiveState<dim> s;
    s.density = density->value(x);
    for (unsigned int d = 0; d < dim; ++d)
      s.velocity[d] = velocity->value(x, d);
    s.pressure = pressure->value(x);
    return s;
  }

  template class ExpressionSolution<1>;
  template class ExpressionSolution<2>;
  template class ExpressionSolution<3>;
} // namespace regolith::problem
