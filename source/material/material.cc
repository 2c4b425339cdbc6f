// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/eos/ideal_gas.h>
#include <regolith/eos/library.h>
#include <regolith/eos/mie_gruneisen.h>
#include <regolith/eos/stiffened_gas.h>
#include <regolith/eos/tillotson.h>
#include <regolith/material/breakage_model.h>
#include <regolith/material/epsilon_alpha.h>
#include <regolith/material/hydrodynamic.h>
#include <regolith/material/material.h>
#include <regolith/material/p_alpha.h>
#include <regolith/material/von_mises.h>

namespace regolith::material
{
  namespace
  {
    template <typename Model, typename... Args>
    std::unique_ptr<ConstitutiveModel>
    make(Args &&...args)
    {
      return std::make_unique<ConstitutiveModelAdapter<Model>>(
        std::forward<Args>(args)...);
    }

    /// Reads the chosen model's parameters and builds it on the EOS type.
    template <typename EOS>
    std::unique_ptr<ConstitutiveModel>
    create_model(const EOS                &eos,
                 const double              rho_s0,
                 const ThermalModel       &thermal,
                 const MeltCurves         &melt,
                 dealii::ParameterHandler &prm,
                 const std::string        &path)
    {
      const std::string name = prm.get("Model");
      if (name == "hydrodynamic")
        return make<Hydrodynamic<EOS>>(eos, rho_s0, thermal, melt);
      if (name == "von Mises")
        {
          VonMisesParameters p;
          prm.enter_subsection("Von Mises");
          p.parse_parameters(prm, path + "/Von Mises");
          prm.leave_subsection();
          return make<VonMises<EOS>>(eos, rho_s0, thermal, melt, p);
        }
      if (name == "P-alpha")
        {
          PAlphaParameters p;
          prm.enter_subsection("P-alpha");
          p.parse_parameters(prm, path + "/P-alpha");
          prm.leave_subsection();
          return make<PAlpha<EOS>>(eos, rho_s0, thermal, melt, p);
        }
      if (name == "epsilon-alpha")
        {
          EpsilonAlphaParameters p;
          prm.enter_subsection("Epsilon-alpha");
          p.parse_parameters(prm, path + "/Epsilon-alpha");
          prm.leave_subsection();
          return make<EpsilonAlpha<EOS>>(eos, rho_s0, thermal, melt, p);
        }
      if (name == "breakage")
        {
          BreakageParameters p;
          prm.enter_subsection("Breakage");
          p.parse_parameters(prm, path + "/Breakage");
          prm.leave_subsection();
          return make<BreakageModel<EOS>>(eos, rho_s0, thermal, melt, p);
        }
      throw InputError("Parameter <" + path + "/Model>: unknown model '" +
                       name + "'");
    }
  } // namespace


  std::string
  constitutive_model_names()
  {
    return "hydrodynamic|von Mises|P-alpha|epsilon-alpha|breakage";
  }


  void
  declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Thermal model");
    ThermalModel::declare_parameters(prm);
    prm.enter_subsection("Melt curves");
    MeltCurves::declare_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();

    prm.enter_subsection("Constitutive model");
    prm.declare_entry("Model",
                      "hydrodynamic",
                      dealii::Patterns::Selection(constitutive_model_names()),
                      "Constitutive model on top of the solid EOS; the "
                      "parameters of each are in the subsection of the same "
                      "name (Von Mises, P-alpha, Epsilon-alpha, Breakage).");
    prm.enter_subsection("Von Mises");
    VonMisesParameters::declare_parameters(prm);
    prm.leave_subsection();
    prm.enter_subsection("P-alpha");
    PAlphaParameters::declare_parameters(prm);
    prm.leave_subsection();
    prm.enter_subsection("Epsilon-alpha");
    EpsilonAlphaParameters::declare_parameters(prm);
    prm.leave_subsection();
    prm.enter_subsection("Breakage");
    BreakageParameters::declare_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
  }


  Material::Material(std::unique_ptr<eos::EquationOfState> eos_in,
                     const ThermalModel                   &thermal,
                     const MeltCurves                     &melt)
    : eos(std::move(eos_in))
    , thermal(thermal)
    , melt(melt)
  {}


  std::unique_ptr<Material>
  create(dealii::ParameterHandler &prm, const std::string &path)
  {
    prm.enter_subsection("Equation of state");
    auto eos = eos::create(prm, path + "/Equation of state");
    prm.leave_subsection();

    ThermalModel thermal;
    MeltCurves   melt;
    prm.enter_subsection("Thermal model");
    thermal.parse_parameters(prm, path + "/Thermal model");
    prm.enter_subsection("Melt curves");
    melt.parse_parameters(prm, path + "/Thermal model/Melt curves");
    prm.leave_subsection();
    prm.leave_subsection();

    auto material =
      std::unique_ptr<Material>(new Material(std::move(eos), thermal, melt));
    const eos::EquationOfState &base = *material->eos;
    const std::string           sub  = path + "/Constitutive model";
    prm.enter_subsection("Constitutive model");
    if (const auto *t = dynamic_cast<const eos::Tillotson *>(&base))
      {
        material->rho_s0 = t->rho0;
        material->model  = create_model(*t, t->rho0, thermal, melt, prm, sub);
      }
    else if (const auto *m = dynamic_cast<const eos::MieGruneisen *>(&base))
      {
        material->rho_s0 = m->rho0;
        material->model  = create_model(*m, m->rho0, thermal, melt, prm, sub);
      }
    else if (const auto *g = dynamic_cast<const eos::IdealGas *>(&base))
      material->model = create_model(*g, 1., thermal, melt, prm, sub);
    else if (const auto *s = dynamic_cast<const eos::StiffenedGas *>(&base))
      material->model = create_model(*s, 1., thermal, melt, prm, sub);
    else
      {
        prm.leave_subsection();
        throw InputError("Parameter <" + path +
                         "/Equation of state/Model>: no constitutive models "
                         "are available for '" +
                         base.name() + "'");
      }
    prm.leave_subsection();
    return material;
  }
} // namespace regolith::material
