// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/material/elastic_distortion.h>
#include <regolith/material/material_point.h>

#include <cmath>
#include <sstream>

namespace regolith::material
{
  MaterialPoint::MaterialPoint(const ConstitutiveModel &model,
                               const PointState        &initial)
    : model(&model)
    , current(initial)
    , current_response(model.response(initial))
  {}


  void
  MaterialPoint::advance(const dealii::Tensor<2, 3> &L, const double dt)
  {
    const dealii::Tensor<2, 3> F =
      elastic_distortion::relative_deformation(L, dt);
    const double rho_old                     = current.density;
    const double rho_new                     = rho_old / dealii::determinant(F);
    const dealii::SymmetricTensor<2, 3> D_dt = dt * dealii::symmetrize(L);
    const double v_mean = 0.5 * (1. / rho_old + 1. / rho_new);
    const dealii::SymmetricTensor<2, 3> sigma_old = current_response.stress;

    Kinematics k;
    k.velocity_gradient = L;
    k.time_step         = dt;
    PointState    trial;
    PointResponse r;
    double       e_new = current.internal_energy + (sigma_old * D_dt) / rho_old;
    double       dw    = 0.;
    unsigned int it    = 0;
    for (; it < 100; ++it)
      {
        trial = current;
        model->update(k, rho_new, e_new, trial, r);
        dw               = 0.5 * ((sigma_old + r.stress) * D_dt) * v_mean;
        const double e_n = current.internal_energy + dw;
        const bool   done =
          std::abs(e_n - e_new) <= 1e-14 * (std::abs(e_n) + std::abs(dw)) ||
          std::abs(e_n - e_new) == 0.;
        e_new = e_n;
        if (done)
          break;
      }
    if (!std::isfinite(e_new))
      {
        std::ostringstream message;
        message << "material point: the energy is not finite at t = " << t
                << " s (density " << rho_new << " kg/m^3)";
        throw UnphysicalStateError(message.str());
      }
    // Final evaluation at the converged energy.
    trial = current;
    model->update(k, rho_new, e_new, trial, r);
    max_iterations   = std::max(max_iterations, it + 1);
    current          = trial;
    current_response = r;
    accumulated_work += dw;
    t += dt;
  }
} // namespace regolith::material
