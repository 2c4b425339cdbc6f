// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// The MUSCL–Hancock sweep of the finite-volume solver (Toro 2009 §14.4,
// in primitive variables as in §14.4.2): slopes, the half-step evolution
// of the boundary-extrapolated values, Riemann fluxes and the update.
#include <regolith/fv/fv_solver.h>

#include <cmath>

namespace regolith::fv
{
  template <int dim>
  void
  FiniteVolumeSolver<dim>::sweep(const double               dt,
                                 const std::array<bool, 3> &active)
  {
    const std::size_t n_stored = grid.n_stored_cells();
    W.resize(n_stored);
    flux.resize(n_stored);
    cell_e.resize(n_stored);
    cell_c.resize(n_stored);
    std::array<int, 3> two{{0, 0, 0}}, one{{0, 0, 0}};
    for (unsigned int d = 0; d < dim; ++d)
      if (active[d])
        {
          two[d] = 2;
          one[d] = 1;
        }

    // 1. W = (rho, u_x, u_y, u_z, p), e and c of every cell a slope needs;
    //    one batched EOS call.
    std::vector<std::size_t> cells;
    {
      const auto [first, last] = grid.range(two);
      CartesianGrid<dim>::for_each(first, last, [&](const Index &i) {
        cells.push_back(grid.index(i));
      });
    }
    std::vector<double> rho(cells.size()), e(cells.size()), p(cells.size()),
      c(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k)
      {
        const State &w = U[cells[k]];
        rho[k]         = w[0];
        e[k] = (w[4] - 0.5 * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3]) / w[0]) /
               w[0];
      }
    eos->pressure_and_sound_speed(cells.size(),
                                  rho.data(),
                                  e.data(),
                                  p.data(),
                                  c.data());
    for (std::size_t k = 0; k < cells.size(); ++k)
      {
        const State &w = U[cells[k]];
        W[cells[k]]    = {
             {rho[k], w[1] / rho[k], w[2] / rho[k], w[3] / rho[k], p[k]}};
        cell_e[cells[k]] = e[k];
        cell_c[cells[k]] = c[k];
      }

    // 2. Limited slopes and the evolved boundary-extrapolated values of the
    //    cells next to the updated faces.
    cells.clear();
    {
      const auto [first, last] = grid.range(one);
      CartesianGrid<dim>::for_each(first, last, [&](const Index &i) {
        cells.push_back(grid.index(i));
      });
    }
    std::vector<unsigned int> directions;
    for (unsigned int d = 0; d < dim; ++d)
      if (active[d])
        {
          directions.push_back(d);
          faces[d][0].resize(n_stored);
          faces[d][1].resize(n_stored);
        }
    const unsigned int  n_faces = 2 * directions.size();
    std::vector<double> face_rho(cells.size() * n_faces),
      face_p(cells.size() * n_faces), face_e(cells.size() * n_faces),
      face_c(cells.size() * n_faces), scratch(cells.size() * n_faces);
    for (std::size_t k = 0; k < cells.size(); ++k)
      {
        const std::size_t i  = cells[k];
        const State      &wi = W[i];
        State             slope[3];
        State             change{{0., 0., 0., 0., 0.}};
        for (const unsigned int d : directions)
          {
            const std::size_t s = grid.step(d);
            for (unsigned int q = 0; q < 5; ++q)
              slope[d][q] = limited_slope(settings.limiter,
                                          wi[q] - W[i - s][q],
                                          W[i + s][q] - wi[q]);
            // (dt / 2h) A_d(W) Delta_d W for the primitive Euler equations,
            // with rho c^2 from the EOS (Toro 2009 eq. 3.81 ff.).
            const double a   = 0.5 * dt / grid.h[d];
            const double u_n = wi[1 + d];
            const double rc2 = wi[0] * cell_c[i] * cell_c[i];
            const State &sl  = slope[d];
            change[0] += a * (u_n * sl[0] + wi[0] * sl[1 + d]);
            for (unsigned int m = 0; m < 3; ++m)
              change[1 + m] += a * u_n * sl[1 + m];
            change[1 + d] += a * sl[4] / wi[0];
            change[4] += a * (rc2 * sl[1 + d] + u_n * sl[4]);
          }
        for (unsigned int f = 0; f < n_faces; ++f)
          {
            const unsigned int d    = directions[f / 2];
            const double       sign = f % 2 == 0 ? -0.5 : 0.5;
            FaceState         &face = faces[d][f % 2][i];
            face.rho                = wi[0] + sign * slope[d][0] - change[0];
            for (unsigned int m = 0; m < 3; ++m)
              face.u[m] = wi[1 + m] + sign * slope[d][1 + m] - change[1 + m];
            face.p                    = wi[4] + sign * slope[d][4] - change[4];
            face_rho[k * n_faces + f] = face.rho > 0. ? face.rho : 1.;
            face_p[k * n_faces + f]   = face.p;
          }
      }
    // e and c of all face states, two batched EOS calls.
    eos->internal_energy(face_rho.size(),
                         face_rho.data(),
                         face_p.data(),
                         face_e.data());
    eos->pressure_and_sound_speed(face_rho.size(),
                                  face_rho.data(),
                                  face_e.data(),
                                  scratch.data(),
                                  face_c.data());
    // Positivity fallback: a cell with an inadmissible face state is first
    // order (zero slopes, no evolution).
    for (std::size_t k = 0; k < cells.size(); ++k)
      {
        const std::size_t i    = cells[k];
        bool              good = true;
        for (unsigned int f = 0; f < n_faces; ++f)
          {
            const FaceState &face = faces[directions[f / 2]][f % 2][i];
            good                  = good && face.rho > 0. &&
                   std::isfinite(face_c[k * n_faces + f]) &&
                   eos->is_admissible(face.rho, face_e[k * n_faces + f]);
          }
        for (unsigned int f = 0; f < n_faces; ++f)
          {
            FaceState &face = faces[directions[f / 2]][f % 2][i];
            if (good)
              {
                face.e = face_e[k * n_faces + f];
                face.c = face_c[k * n_faces + f];
              }
            else
              face = {W[i][0],
                      {{W[i][1], W[i][2], W[i][3]}},
                      W[i][4],
                      cell_e[i],
                      cell_c[i]};
          }
        if (!good)
          ++n_first_order_cells;
      }

    // 3. Godunov fluxes on the faces normal to each active direction, then
    //    U_i += dt/h (F_{i-1/2} - F_{i+1/2}).
    for (const unsigned int d : directions)
      {
        const std::size_t s      = grid.step(d);
        auto [first, last]       = grid.range({{0, 0, 0}});
        const auto interior_last = last;
        last[d] += 1;
        CartesianGrid<dim>::for_each(first, last, [&](const Index &i) {
          const std::size_t k = grid.index(i);
          flux[k] = riemann.flux(faces[d][1][k - s], faces[d][0][k], d);
        });
        const double ratio = dt / grid.h[d];
        CartesianGrid<dim>::for_each(first, interior_last, [&](const Index &i) {
          const std::size_t k = grid.index(i);
          for (unsigned int q = 0; q < 5; ++q)
            U[k][q] += ratio * (flux[k][q] - flux[k + s][q]);
        });
      }
  }

  template void
  FiniteVolumeSolver<1>::sweep(double, const std::array<bool, 3> &);
  template void
  FiniteVolumeSolver<2>::sweep(double, const std::array<bool, 3> &);
  template void
  FiniteVolumeSolver<3>::sweep(double, const std::array<bool, 3> &);
} // namespace regolith::fv
