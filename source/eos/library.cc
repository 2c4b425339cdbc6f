// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/eos/ideal_gas.h>
#include <regolith/eos/library.h>
#include <regolith/eos/mie_gruneisen.h>
#include <regolith/eos/stiffened_gas.h>
#include <regolith/eos/tillotson.h>

#include <functional>

namespace regolith::eos
{
  namespace
  {
    /// One entry of the list: how to declare and build a model.
    struct Entry
    {
      std::string                                     name;
      std::function<void(dealii::ParameterHandler &)> declare;
      std::function<std::unique_ptr<EquationOfState>(dealii::ParameterHandler &,
                                                     const std::string &)>
        create;
    };

    template <typename Model>
    Entry
    make_entry()
    {
      return {Model::name(),
              &Model::declare_parameters,
              [](dealii::ParameterHandler &prm, const std::string &path) {
                auto eos = std::make_unique<EquationOfStateAdapter<Model>>();
                eos->parse_parameters(prm, path);
                return std::unique_ptr<EquationOfState>(std::move(eos));
              }};
    }

    /// Every equation of state regolith knows. Add new models here.
    const std::vector<Entry> &
    entries()
    {
      static const std::vector<Entry> list = {make_entry<IdealGas>(),
                                              make_entry<StiffenedGas>(),
                                              make_entry<Tillotson>(),
                                              make_entry<MieGruneisen>()};
      return list;
    }

    std::string
    subsection_name(const std::string &model_name)
    {
      // "ideal gas" -> "Ideal gas"
      std::string s = model_name;
      s[0]          = std::toupper(s[0]);
      return s;
    }
  } // namespace


  std::vector<std::string>
  model_names()
  {
    std::vector<std::string> names;
    for (const auto &entry : entries())
      names.push_back(entry.name);
    return names;
  }


  void
  declare_parameters(dealii::ParameterHandler &prm)
  {
    std::string selection;
    for (const auto &entry : entries())
      selection += (selection.empty() ? "" : "|") + entry.name;
    prm.declare_entry("Model",
                      entries().front().name,
                      dealii::Patterns::Selection(selection),
                      "Equation of state; the parameters of each model are "
                      "in the subsection of the same name.");
    for (const auto &entry : entries())
      {
        prm.enter_subsection(subsection_name(entry.name));
        entry.declare(prm);
        prm.leave_subsection();
      }
  }


  std::unique_ptr<EquationOfState>
  create(dealii::ParameterHandler &prm, const std::string &path)
  {
    const std::string name = prm.get("Model");
    for (const auto &entry : entries())
      if (entry.name == name)
        {
          const std::string sub = subsection_name(entry.name);
          prm.enter_subsection(sub);
          auto eos = entry.create(prm, path + "/" + sub);
          prm.leave_subsection();
          return eos;
        }
    throw InputError("Parameter <" + path + "/Model>: unknown model '" + name +
                     "'");
  }
} // namespace regolith::eos
