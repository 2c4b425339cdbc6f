// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/base/exceptions.h>
#include <regolith/material/hugoniot.h>
#include <regolith/material/load_paths.h>
#include <regolith/material/material_point.h>

#include <cmath>
#include <iomanip>

namespace regolith::material
{
  namespace
  {
    /// Cayley rate x/dt with (1 + x/2)/(1 - x/2) = stretch exactly.
    double
    cayley_rate(const double stretch, const double dt)
    {
      return 2. * (stretch - 1.) / (stretch + 1.) / dt;
    }

    PathSample
    sample(const MaterialPoint &point, const double strain)
    {
      PathSample s;
      s.time     = point.time();
      s.strain   = strain;
      s.state    = point.state();
      s.response = point.response();
      s.work     = point.work();
      return s;
    }

    /// Uniaxial (x) or isotropic compression and release.
    std::vector<PathSample>
    run_compression(const PathSettings      &settings,
                    const ConstitutiveModel &model,
                    const PointState        &initial,
                    const bool               isotropic)
    {
      const double            rho0 = initial.density;
      MaterialPoint           point(model, initial);
      std::vector<PathSample> rows{sample(point, 0.)};
      const double d_strain = settings.maximum_strain / settings.n_steps;
      const auto   go_to    = [&](const double strain) {
        const double rho     = rho0 / (1. - strain);
        const double stretch = point.state().density / rho; // F_xx or det F
        const double dt =
          std::abs(strain - rows.back().strain) / settings.strain_rate;
        dealii::Tensor<2, 3> L;
        if (isotropic)
          for (unsigned int d = 0; d < 3; ++d)
            L[d][d] = cayley_rate(std::cbrt(stretch), dt);
        else
          L[0][0] = cayley_rate(stretch, dt);
        point.advance(L, dt);
        rows.push_back(sample(point, strain));
      };
      unsigned int k = 0;
      for (; k < settings.n_steps; ++k)
        {
          go_to((k + 1) * d_strain);
          if (settings.maximum_pressure > 0. &&
              point.response().pressure >= settings.maximum_pressure)
            break;
        }
      if (settings.release)
        for (; k > 0; --k)
          {
            go_to((k - 1) * d_strain);
            const double load = isotropic ? point.response().pressure :
                                            -point.response().stress[0][0];
            if (load <= 0.)
              break;
          }
      return rows;
    }

    std::vector<PathSample>
    run_simple_shear(const PathSettings      &settings,
                     const ConstitutiveModel &model,
                     const PointState        &initial)
    {
      const double            rho0 = initial.density;
      MaterialPoint           point(model, initial);
      std::vector<PathSample> rows{sample(point, 0.)};
      // Isotropic pre-compression to the confining strain.
      const unsigned int n_pre =
        settings.confining_strain > 0. ? std::max(1u, settings.n_steps / 5) : 0;
      for (unsigned int k = 1; k <= n_pre; ++k)
        {
          const double strain  = settings.confining_strain * k / n_pre;
          const double stretch = point.state().density * (1. - strain) / rho0;
          const double dt =
            settings.confining_strain / n_pre / settings.strain_rate;
          dealii::Tensor<2, 3> L;
          for (unsigned int d = 0; d < 3; ++d)
            L[d][d] = cayley_rate(std::cbrt(stretch), dt);
          point.advance(L, dt);
          rows.push_back(sample(point, 0.));
        }
      // Simple shear at constant volume (Cayley of a nilpotent L is exact).
      const double dt =
        settings.maximum_strain / settings.n_steps / settings.strain_rate;
      dealii::Tensor<2, 3> L;
      L[0][1] = settings.strain_rate;
      for (unsigned int k = 1; k <= settings.n_steps; ++k)
        {
          point.advance(L, dt);
          rows.push_back(
            sample(point, settings.maximum_strain * k / settings.n_steps));
        }
      return rows;
    }

    std::vector<PathSample>
    run_hugoniot(const PathSettings      &settings,
                 const ConstitutiveModel &model,
                 const PointState        &initial)
    {
      std::vector<PathSample> rows;
      PathSample              first;
      first.state    = initial;
      first.response = model.response(initial);
      rows.push_back(first);
      for (unsigned int i = 0; i < settings.n_points; ++i)
        {
          const double v =
            settings.n_points == 1 ?
              settings.minimum_velocity :
              settings.minimum_velocity +
                (settings.maximum_velocity - settings.minimum_velocity) * i /
                  (settings.n_points - 1);
          const HugoniotState h =
            solve_hugoniot(model, initial, v, settings.shock_velocity);
          PathSample s;
          s.strain   = 1. - initial.density / h.state.density;
          s.state    = h.state;
          s.response = h.response;
          s.work     = h.state.internal_energy - initial.internal_energy;
          s.particle_velocity = h.particle_velocity;
          s.shock_velocity    = h.shock_velocity;
          rows.push_back(s);
        }
      return rows;
    }
  } // namespace


  std::vector<PathSample>
  run_path(const PathSettings      &settings,
           const ConstitutiveModel &model,
           const PointState        &initial)
  {
    switch (settings.type)
      {
        case PathType::uniaxial_strain:
          return run_compression(settings, model, initial, false);
        case PathType::isotropic_compression:
          return run_compression(settings, model, initial, true);
        case PathType::simple_shear:
          return run_simple_shear(settings, model, initial);
        case PathType::hugoniot:
          return run_hugoniot(settings, model, initial);
      }
    return {};
  }


  void
  print_summary(std::ostream                  &out,
                const std::string             &file,
                const std::vector<PathSample> &rows)
  {
    const PathSample &first = rows.front(), &last = rows.back();
    double            p_max = first.response.pressure;
    for (const auto &r : rows)
      p_max = std::max(p_max, r.response.pressure);
    out << std::setprecision(6) << file << ": " << rows.size() << " rows\n"
        << "  initial: density " << first.state.density << " kg/m^3, "
        << "temperature " << first.response.temperature << " K, porosity "
        << first.state.porosity << "\n"
        << "  final:   density " << last.state.density << " kg/m^3, pressure "
        << last.response.pressure << " Pa, temperature "
        << last.response.temperature << " K, porosity " << last.state.porosity
        << ", breakage " << last.state.breakage << "\n"
        << "  maximum pressure " << p_max << " Pa\n";
  }
} // namespace regolith::material
