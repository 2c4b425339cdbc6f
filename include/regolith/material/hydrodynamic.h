// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <regolith/material/material_core.h>

#include <string>

namespace regolith::material
{
  /// No strength, no porosity: sigma = -P(rho, e) I.
  template <typename EOS>
  class Hydrodynamic : public MaterialCore<EOS>
  {
  public:
    using MaterialCore<EOS>::MaterialCore;

    static std::string
    name()
    {
      return "hydrodynamic";
    }

    PointState
    initial_state(const double T, const bool stress_free) const
    {
      return this->make_initial_state(0., T, stress_free);
    }

    void
    update_point(const Kinematics & /*kinematics*/,
                 const double   rho,
                 const double   e,
                 PointState    &s,
                 PointResponse &r) const
    {
      s.density         = rho;
      s.internal_energy = e;
      double P, c;
      this->solid_pressure(rho, e, P, c);
      r                = PointResponse();
      r.stress         = -P * dealii::unit_symmetric_tensor<3>();
      r.pressure       = P;
      r.solid_pressure = P;
      r.solid_density  = rho;
      r.sound_speed    = c;
      this->thermal_response(rho, e, r);
    }
  };
} // namespace regolith::material
