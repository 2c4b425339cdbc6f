// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Bad material input is rejected with an InputError that names the full
// parameter path and the accepted range: negative density, Eiv >= Ecv, a
// non-numeric override, porosity outside [phi_min, phi_max], P-alpha
// pressures out of order, a temperature floor where C_v < 0, an inverted
// melt curve.

#include <deal.II/base/parameter_handler.h>

#include <regolith/base/exceptions.h>
#include <regolith/eos/library.h>
#include <regolith/material/material.h>

#include <cstdio>

using namespace regolith;

namespace
{
  void
  try_material(const std::string &text)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Material");
    prm.enter_subsection("Equation of state");
    eos::declare_parameters(prm);
    prm.leave_subsection();
    material::declare_parameters(prm);
    prm.leave_subsection();
    prm.parse_input_from_string("subsection Material\n" + text + "\nend\n");
    prm.enter_subsection("Material");
    try
      {
        material::create(prm, "Material");
        std::printf("accepted\n");
      }
    catch (const InputError &e)
      {
        std::printf("rejected: %s\n", e.what());
      }
    prm.leave_subsection();
  }

  const std::string tillotson = R"(
    subsection Equation of state
      set Model = Tillotson
      subsection Tillotson
        set %s
      end
    end)";

  std::string
  with(const std::string &assignment)
  {
    std::string s = tillotson;
    s.replace(s.find("%s"), 2, assignment);
    return s;
  }
} // namespace

int
main()
{
  try_material(with("Reference density = -2500"));
  try_material(with("Eiv = 20e6"));
  try_material(with("A = 24 GPa"));
  try_material(with("Reference density = 2500") + R"(
    subsection Constitutive model
      set Model = breakage
      subsection Breakage
        set Initial porosity = 0.45
      end
    end)");
  try_material(with("Parameter set = basalt") + R"(
    subsection Constitutive model
      set Model = breakage
      subsection Breakage
        set phi_min = 0.5
      end
    end)");
  try_material(with("Parameter set = granite") + R"(
    subsection Constitutive model
      set Model = P-alpha
      subsection P-alpha
        set Elastic limit pressure   = 1e9
        set Full compaction pressure = 1e8
      end
    end)");
  try_material(with("Parameter set = iron") + R"(
    subsection Thermal model
      set Temperature floor = 100
    end)");
  try_material(with("Parameter set = water") + R"(
    subsection Thermal model
      subsection Melt curves
        set Liquidus temperature at zero pressure = 1000
      end
    end)");
  try_material(R"(
    subsection Equation of state
      set Model = Mie-Gruneisen
      subsection Mie-Gruneisen
        set Hugoniot slope = -1
      end
    end)");
  try_material(with("Parameter set = CI/CM chondrite") + R"(
    subsection Constitutive model
      set Model = breakage
    end)");
  return 0;
}
