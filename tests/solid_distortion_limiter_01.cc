// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// The distortion limiter (dg_limiter.templates.h, bound_distortions()):
// two von Mises solids on [0, 1]^2, 8 x 8 cells, degrees 1 and 2, the
// state interpolated at the Gauss points (DGOperatorBase::project()) and
// then limited once (DGOperatorBase::limit(), positivity limiter on). Each
// material's H = a_k rho_k B'e with B'e a simple shear of det 1, gamma =
// 0.6 sin(2 pi (x + y)), positive definite at every Gauss point.
//  - "steep": the second solid's volume fraction a = 0.002 exp(20 k (x -
//    0.5)), 4.2 (k = 1) and 7.0 (k = 2) times larger from one Gauss point
//    to the next: the
//    polynomials of H, extrapolated from the Gauss points, are indefinite
//    at face and cell quadrature points (where the flux and the cell
//    integral read the stress, (det H)^(-1/3) unbounded). After limit(): no
//    such point, and every cell mean of every component kept (relative to
//    the component's largest mean, < 1e-12).
//  - "steep shear": a = 0.3 everywhere, gamma = 1.5 sin(8 pi (x + y)),
//    varying by more than sqrt(2) between neighbouring Gauss points, where
//    the interpolant of H = m B'e is indefinite at the faces although m is
//    uniform: limited, the means kept, and no other component changed (the
//    state is otherwise admissible: only the distortion limiter acts).
//  - "smooth": a = 0.3 everywhere: the limiter leaves every DoF unchanged
//    (a smooth field is not clipped).
// Printed: the number of cell and face quadrature points (QGauss(k + 2),
// where the operator reads the state) with an indefinite H, before (> 0
// for "steep") and after (0).
#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>

#include <regolith/dg/dg_operator.h>
#include <regolith/dg/dof_numbering.h>
#include <regolith/dg/limiter_settings.h>
#include <regolith/physics/multimaterial_layout.h>
#include <regolith/problem/material_regions.h>

#include <cmath>
#include <iostream>
#include <string>

namespace
{
  using namespace regolith;
  using namespace dealii;

  const char *const solid_text = R"(    subsection Equation of state
      set Model = Mie-Gruneisen
      subsection Mie-Gruneisen
        set Reference density   = 2785
        set Bulk sound speed    = 5328
        set Hugoniot slope      = 1.34
        set Gruneisen parameter = 2
      end
    end
    subsection Constitutive model
      set Model = von Mises
      subsection Von Mises
        set Shear modulus  = 27.6e9
        set Yield strength = 0.3e9
      end
    end
    subsection Initial state
      set Density  = 2785
      set Pressure = 1e5
    end
)";

  std::string
  prm_text()
  {
    return std::string("subsection Shock capturing\n"
                       "  set Positivity limiter = true\n"
                       "  set Indicator blending = false\nend\n"
                       "subsection Multi-material\n"
                       "  set Number of materials = 2\n"
                       "  subsection Material 1\n    set Name = hard\n"
                       "    set Region = 1\n") +
           solid_text +
           "  end\n  subsection Material 2\n    set Name = soft\n"
           "    set Region = x - 0.5\n" +
           solid_text + "  end\nend\n";
  }

  /// The mixture state of problem::MaterialRegions with the second solid's
  /// volume fraction a(x), both distortions a simple shear, and their
  /// stored energy in the total energy.
  class ShearedMixture : public Function<2>
  {
  public:
    ShearedMixture(const problem::MaterialRegions<2> &regions,
                   const double                       steepness,
                   const double                       amplitude,
                   const double                       wave_number)
      : Function<2>(regions.n_components())
      , regions(regions)
      , layout(regions.layout())
      , steepness(steepness)
      , amplitude(amplitude)
      , wave_number(wave_number)
    {}

    void
    vector_value(const Point<2> &x, Vector<double> &value) const override
    {
      const double a =
        steepness > 0. ?
          std::min(0.5, 0.002 * std::exp(steepness * (x[0] - 0.5))) :
          0.3;
      std::vector<double> w(value.size());
      regions.mixture_state(x, {1. - a, a}, w);
      const double gamma =
        amplitude * std::sin(2. * M_PI * wave_number * (x[0] + x[1]));
      // B'e = F F^T, F = I + gamma e_x e_y: xx, yy, zz, xy.
      const double B[4] = {1. + gamma * gamma, 1., 1., gamma};
      for (unsigned int m = 0; m < 2; ++m)
        for (unsigned int j = 0; j < 4; ++j)
          w[layout.distortion(m, j)] = w[layout.partial_density(m)] * B[j];
      w[2 + 1] += physics::stored_elastic_energy( // rho E
        regions.material_list(),
        layout,
        w.data());
      for (unsigned int c = 0; c < w.size(); ++c)
        value[c] = w[c];
    }

  private:
    const problem::MaterialRegions<2> &regions;
    const physics::MultiMaterialLayout layout;
    const double                       steepness, amplitude, wave_number;
  };


  /// Quadrature points of the cells and their faces (QGauss(k + 2)) where
  /// some material's H is not positive definite.
  unsigned int
  indefinite_points(const DoFHandler<2>                &dof_handler,
                    const physics::MultiMaterialLayout &layout,
                    const dg::VectorType               &solution,
                    const unsigned int                  degree)
  {
    const MappingQ1<2> mapping;
    const unsigned int n_c = layout.n_components();
    FEValues<2>        cell_values(mapping,
                            dof_handler.get_fe(),
                            QGauss<2>(degree + 2),
                            update_values);
    FEFaceValues<2>    face_values(mapping,
                                dof_handler.get_fe(),
                                QGauss<1>(degree + 2),
                                update_values);
    unsigned int       count = 0;
    const auto         check = [&](const std::vector<Vector<double>> &w) {
      for (const auto &point : w)
        for (unsigned int m = 0; m < 2; ++m)
          {
            double H[4];
            for (unsigned int j = 0; j < 4; ++j)
              H[j] = point[layout.distortion(m, j)];
            if (!physics::distortion_is_positive_definite(H, 4))
              {
                ++count;
                break;
              }
          }
    };
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        cell_values.reinit(cell);
        std::vector<Vector<double>> w(cell_values.n_quadrature_points,
                                      Vector<double>(n_c));
        cell_values.get_function_values(solution, w);
        check(w);
        for (const unsigned int f : cell->face_indices())
          {
            face_values.reinit(cell, f);
            std::vector<Vector<double>> w_f(face_values.n_quadrature_points,
                                            Vector<double>(n_c));
            face_values.get_function_values(solution, w_f);
            check(w_f);
          }
      }
    return count;
  }

  /// Cell means of every component (QGauss(k + 1), exact).
  std::vector<Vector<double>>
  cell_means(const DoFHandler<2>  &dof_handler,
             const dg::VectorType &solution,
             const unsigned int    degree)
  {
    const MappingQ1<2>          mapping;
    const unsigned int          n_c = dof_handler.get_fe().n_components();
    FEValues<2>                 values(mapping,
                       dof_handler.get_fe(),
                       QGauss<2>(degree + 1),
                       update_values | update_JxW_values);
    std::vector<Vector<double>> means;
    std::vector<Vector<double>> w(values.n_quadrature_points,
                                  Vector<double>(n_c));
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        values.reinit(cell);
        values.get_function_values(solution, w);
        Vector<double> mean(n_c);
        for (unsigned int q = 0; q < w.size(); ++q)
          mean.add(values.JxW(q) / cell->measure(), w[q]);
        means.push_back(mean);
      }
    return means;
  }
} // namespace


int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  ParameterHandler                 prm;
  dg::LimiterSettings::declare_parameters(prm);
  problem::MaterialRegions<2>::declare_parameters(prm);
  prm.parse_input_from_string(prm_text(), "", true);
  dg::LimiterSettings limiter;
  limiter.parse_parameters(prm);
  problem::MaterialRegions<2> regions;
  regions.parse_parameters(prm, Point<2>());
  const auto layout = regions.layout();

  parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
  GridGenerator::subdivided_hyper_cube(tria, 8);
  const MappingQ1<2> mapping;

  struct Case
  {
    const char *name;
    double      steepness_per_degree, amplitude, wave_number;
    bool        needs_limiting;
  };
  const Case cases[] = {{"steep fraction", 20., 0.6, 1., true},
                        {"steep shear", 0., 1.5, 4., true},
                        {"smooth", 0., 0.6, 1., false}};
  for (unsigned int degree = 1; degree <= 2; ++degree)
    for (const Case &c : cases)
      {
        FESystem<2>   fe(FE_DGQ<2>(degree), regions.n_components());
        DoFHandler<2> dof_handler(tria);
        dg::distribute_dofs(dof_handler, fe);
        dg::OperatorSettings<2> settings;
        settings.materials = regions.material_list();
        settings.flux      = physics::NumericalFlux::local_lax_friedrichs;
        settings.limiter   = limiter;
        const auto op      = dg::create_dg_operator<2>(degree, settings);
        op->reinit(mapping, dof_handler);

        dg::VectorType solution;
        op->initialize_vector(solution);
        op->project(ShearedMixture(regions,
                                   c.steepness_per_degree * degree,
                                   c.amplitude,
                                   c.wave_number),
                    solution);
        const unsigned int before =
          indefinite_points(dof_handler, layout, solution, degree);
        const auto means_before = cell_means(dof_handler, solution, degree);
        const dg::VectorType projected = solution;
        op->limit(solution);
        const unsigned int after =
          indefinite_points(dof_handler, layout, solution, degree);
        const auto means_after = cell_means(dof_handler, solution, degree);

        double mean_change = 0.;
        for (unsigned int c = 0; c < fe.n_components(); ++c)
          {
            // A distortion component against the largest mean of its
            // material's distortion (the shear's cell means are round-off).
            std::vector<unsigned int> group = {c};
            for (unsigned int m = 0; m < 2; ++m)
              if (c >= layout.distortion(m, 0) && c <= layout.distortion(m, 3))
                group = {layout.distortion(m, 0),
                         layout.distortion(m, 1),
                         layout.distortion(m, 2),
                         layout.distortion(m, 3)};
            double scale = 0., change = 0.;
            for (unsigned int i = 0; i < means_before.size(); ++i)
              {
                for (const unsigned int g : group)
                  scale = std::max(scale, std::abs(means_before[i][g]));
                change =
                  std::max(change,
                           std::abs(means_after[i][c] - means_before[i][c]));
              }
            if (scale > 0.)
              mean_change = std::max(mean_change, change / scale);
          }
        // Distortion DoFs and other DoFs changed by limit().
        unsigned int                         changed = 0, others = 0;
        std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
        for (const auto &cell : dof_handler.active_cell_iterators())
          {
            cell->get_dof_indices(dofs);
            for (unsigned int i = 0; i < dofs.size(); ++i)
              {
                const unsigned int c = fe.system_to_component_index(i).first;
                bool               distortion = false;
                for (unsigned int m = 0; m < 2; ++m)
                  for (unsigned int j = 0; j < 4; ++j)
                    distortion = distortion || c == layout.distortion(m, j);
                if (solution(dofs[i]) != projected(dofs[i]))
                  ++(distortion ? changed : others);
              }
          }
        std::cout << "degree " << degree << ", " << c.name
                  << ": indefinite H at " << before << " points before, "
                  << after << " after limit(); means kept (< 1e-12): "
                  << (mean_change < 1e-12 ? "yes" : "no") << "; ";
        if (c.needs_limiting)
          std::cout << "limiter needed: " << (before > 0 ? "yes" : "no");
        else
          std::cout << "distortion unchanged: "
                    << (changed == 0 ? "yes" : "no");
        // Without a steep fraction the state is admissible: only the
        // distortion limiter acts, on the distortions alone.
        if (c.steepness_per_degree == 0.)
          std::cout << "; other components unchanged: "
                    << (others == 0 ? "yes" : "no");
        std::cout << std::endl;
        if (std::getenv("SOLID_VALUES"))
          std::cout << "  largest relative change of a mean " << mean_change
                    << ", distortion DoFs changed " << changed << ", others "
                    << others << std::endl;
      }
}
