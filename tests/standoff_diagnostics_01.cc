// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// Standoff diagnostics (issue 15) on states whose answers are known: a
// porous regolith sphere of radius 10 m (Tillotson CI/CM grains at 2100
// kg/m^3, breakage model, phi0 = 0.4, bulk 1260 kg/m^3) in a tenuous gas,
// the burst 5 m off its surface, degree 1, Sample spacing 0.5 m:
// - r-z on [0, 12] x [-12, 12], 0.5 m cells, the burst at (0, 15): the
//   initial state (nothing crushed or heated, the body at rest), then the
//   porosity lowered to phi0 - 0.05 above z = 7 (depth < 3 m below the
//   sub-burst point (0, 10)) and 5 MJ/kg added to the regolith above
//   z = 9 (depth < 1 m, above its solidus): crushed_depth 3 and
//   heated_depth 1 within the sample spacing; regolith put outside the
//   sphere (r < 2, 11 < z < 12: 1260 pi 2^2 = 15834 kg) moving toward
//   the burst at 100 m/s: ablated_mass grows by that mass within 1e-6 and
//   ablated_momentum is -100 times it (negative: toward the burst); a
//   block inside (r < 2, |z| < 1) moving away from the burst at 1 m/s:
//   body_momentum = 1260 pi 2^2 2 within 1e-6 (the rest is at rest);
// - 3D on [-12, 12]^3, 2 m cells, the burst at (15, 0, 0) (the axis is
//   -x): crushed above x = 6 (depth 4), heated above x = 8 (depth 2),
//   the same checks with 2 m cubes of regolith, [10, 12] x [-2, 0]^2
//   outside (10080 kg, toward the burst) and [-2, 0]^3 inside;
// - the application: the columns in statistics.csv of a short r-z run
//   (nothing crushed or heated by a 1e-9 kt burst at t = 0, the body at
//   rest); bad input (an unknown Target, no point burst) exits with status 1
//   and names the parameter.
// On 1 and 2 ranks: the same output (the axis samples take the mean of
// the cells holding them, postprocess::point_values()).
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/full_matrix.h>

#include <regolith/postprocess/standoff_diagnostics.h>
#include <regolith/problem/material_regions.h>
#include <regolith/sources/energy_deposition.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <sstream>

#include "multimaterial_common.h"

namespace
{
  using namespace dealii;
  using namespace regolith;

  const std::string regolith_eos =
    "set Model = Tillotson\nsubsection Tillotson\n"
    "  set Parameter set = CI/CM chondrite\n"
    "  set Reference density = 2100\n"
    "  set Minimum pressure = 0\n"
    "  set Tension cutoff start = 1\n"
    "  set Tension cutoff zero = 1\nend\n";

  /// The Multi-material section: gas, and the regolith sphere of radius 10.
  std::string
  materials_text(const std::string &sphere, const std::string &velocity)
  {
    std::string regolith = multimaterial_test::material_section(2,
                                                                "regolith",
                                                                sphere,
                                                                regolith_eos,
                                                                "1260",
                                                                velocity,
                                                                "1e3");
    // The constitutive model goes inside the material's subsection.
    regolith.insert(regolith.rfind("  end\n"),
                    "    subsection Constitutive model\n"
                    "      set Model = breakage\n"
                    "      subsection Breakage\n"
                    "        set Initial porosity = 0.4\n"
                    "      end\n"
                    "    end\n");
    return "subsection Multi-material\n  set Number of materials = 2\n" +
           multimaterial_test::material_section(
             1,
             "gas",
             "1",
             multimaterial_test::monatomic_gas,
             "1e-3",
             velocity,
             "1e3") +
           regolith + "end\n";
  }

  const char *
  pass(const bool ok)
  {
    return ok ? "PASS" : "FAIL";
  }

  /// Changes the state at the Gauss points of every cell (@p change of x
  /// and the state there) and writes it back as nodal values, as
  /// MaterialRegions::interpolate() does (exact both ways).
  template <int dim>
  void
  rewrite(
    const Mapping<dim>                                              &mapping,
    const DoFHandler<dim>                                           &dofs,
    LinearAlgebra::distributed::Vector<double>                      &w,
    const std::function<void(const Point<dim> &, Vector<double> &)> &change)
  {
    const auto        &fe   = dofs.get_fe();
    const auto        &base = fe.base_element(0);
    const QGauss<dim>  gauss(base.degree + 1);
    const unsigned int n = gauss.size();
    FullMatrix<double> shape(n, n), to_nodes(n, n);
    for (unsigned int q = 0; q < n; ++q)
      for (unsigned int j = 0; j < n; ++j)
        shape(q, j) = base.shape_value(j, gauss.point(q));
    to_nodes.invert(shape);
    FEValues<dim>               values(mapping,
                         fe,
                         gauss,
                         update_values | update_quadrature_points);
    std::vector<Vector<double>> states(n, Vector<double>(fe.n_components()));
    std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
    w.update_ghost_values();
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values.get_function_values(w, states);
          for (unsigned int q = 0; q < n; ++q)
            change(values.quadrature_point(q), states[q]);
          cell->get_dof_indices(indices);
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            {
              const auto [component, node] = fe.system_to_component_index(i);
              double value                 = 0.;
              for (unsigned int q = 0; q < n; ++q)
                value += to_nodes(node, q) * states[q][component];
              w(indices[i]) = value;
            }
        }
    w.zero_out_ghost_values();
  }

  /**
   * One geometry: @p subdivisions cells on [-12, 12]^dim (r-z: [0, 12] x
   * [-12, 12]), the burst at @p burst, the axis along the last coordinate
   * (r-z) or -x (3D). @p crushed and @p heated are the depths of the
   * modified layers, @p outside and @p inside boxes [lo, hi] of regolith,
   * the first moving toward the burst at 100 m/s, the second away from it
   * at 1 m/s.
   */
  template <int dim>
  void
  check(const std::string               &title,
        const std::vector<unsigned int> &subdivisions,
        const std::string               &burst,
        const double                     crushed,
        const double                     heated,
        const Point<dim>                &outside_lo,
        const Point<dim>                &outside_hi,
        const Point<dim>                &inside_lo,
        const Point<dim>                &inside_hi)
  {
    const bool        rz = dim == 2;
    const double      pi = M_PI;
    const std::string sphere =
      rz ? "10 - sqrt(x^2 + y^2)" : "10 - sqrt(x^2 + y^2 + z^2)";
    const std::string text = materials_text(sphere, rz ? "0; 0" : "0; 0; 0") +
                             "subsection Energy deposition\n"
                             "  set Model = point burst\n"
                             "  set Energy = 1\n"
                             "  set Burst position = " +
                             burst +
                             "\nend\n"
                             "subsection Standoff diagnostics\n"
                             "  set Enable = true\n"
                             "  set Target = regolith\n"
                             "end\n";
    ParameterHandler prm;
    problem::MaterialRegions<dim>::declare_parameters(prm);
    sources::EnergyDeposition<dim>::declare_parameters(prm);
    postprocess::StandoffDiagnostics<dim>::declare_parameters(prm);
    prm.parse_input_from_string(text);
    Point<dim> lower, upper;
    for (unsigned int d = 0; d < dim; ++d)
      {
        lower[d] = rz && d == 0 ? 0. : -12.;
        upper[d] = 12.;
      }
    problem::MaterialRegions<dim> regions;
    regions.parse_parameters(prm, lower);
    regions.axisymmetric = rz;
    sources::EnergyDeposition<dim> deposition;
    deposition.parse_parameters(prm, regions, rz);
    postprocess::StandoffDiagnostics<dim> diagnostics;
    diagnostics.parse_parameters(prm, regions, deposition, nullptr, rz);

    parallel::distributed::Triangulation<dim> tria(MPI_COMM_WORLD);
    GridGenerator::subdivided_hyper_rectangle(tria, subdivisions, lower, upper);
    const MappingQ1<dim> mapping;
    const FESystem<dim>  fe(FE_DGQ<dim>(1), regions.n_components());
    DoFHandler<dim>      dofs(tria);
    dofs.distribute_dofs(fe);
    LinearAlgebra::distributed::Vector<double> w(
      dofs.locally_owned_dofs(),
      DoFTools::extract_locally_relevant_dofs(dofs),
      MPI_COMM_WORLD);
    regions.interpolate(mapping, dofs, w);

    const auto         layout = regions.layout();
    const auto        &list   = regions.material_list();
    const unsigned int t      = 1; // the regolith
    const double       phi0   = list.initial_porosities[t];
    const unsigned int axis   = rz ? 1 : 0;
    std::printf("%s: surface point (", title.c_str());
    for (unsigned int d = 0; d < dim; ++d)
      std::printf("%s%g", d ? ", " : "", diagnostics.surface_point()[d]);
    std::printf(")\n");

    const auto before = diagnostics.compute(mapping, dofs, w);
    std::printf("  initial state: crushed %g m, heated %g m, ablated mass "
                "%.1f kg (cut cells), ablated momentum %g, body momentum %g: "
                "%s\n",
                before[0],
                before[1],
                before[2],
                before[3],
                before[4],
                pass(before[0] == 0. && before[1] == 0. &&
                     std::abs(before[3]) <= 1e-9 * before[2] &&
                     before[4] == 0.));

    const auto in_box =
      [](const Point<dim> &x, const Point<dim> &lo, const Point<dim> &hi) {
        for (unsigned int d = 0; d < dim; ++d)
          if (x[d] < lo[d] || x[d] > hi[d])
            return false;
        return true;
      };
    const double speed = 100.;
    // Along the axis toward the burst: +z in r-z, +x in 3D.
    rewrite<dim>(mapping, dofs, w, [&](const Point<dim> &x, Vector<double> &s) {
      std::vector<double> state(s.begin(), s.end());
      const auto          set_velocity = [&](const double u) {
        regions.mixture_state(x, {0., 1.}, state);
        state[1 + axis] = state[0] * u;
        state[dim + 1] += 0.5 * state[0] * u * u;
      };
      const double height = x[axis]; // the surface at +10 on the axis
      if (in_box(x, outside_lo, outside_hi))
        set_velocity(speed);
      else if (in_box(x, inside_lo, inside_hi))
        set_velocity(-1.);
      else
        {
          const double mass = state[layout.partial_density(t)];
          if (height > 10. - crushed)
            state[layout.porosity(t)] = mass * (phi0 - 0.05);
          if (height > 10. - heated)
            {
              state[layout.partial_energy(t)] += mass * 5e6;
              state[dim + 1] += mass * 5e6;
            }
        }
      std::copy(state.begin(), state.end(), s.begin());
    });
    const auto after  = diagnostics.compute(mapping, dofs, w);
    const auto volume = [&](const Point<dim> &lo, const Point<dim> &hi) {
      return rz ?
               pi * (hi[0] * hi[0] - lo[0] * lo[0]) * (hi[1] - lo[1]) :
               (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[dim - 1] - lo[dim - 1]);
    };
    const double blob  = 1260. * volume(outside_lo, outside_hi);
    const double block = 1260. * volume(inside_lo, inside_hi);
    std::printf("  crushed_depth %g m, expected %g within 0.5: %s\n",
                after[0],
                crushed,
                pass(std::abs(after[0] - crushed) <= 0.5));
    std::printf("  heated_depth %g m, expected %g within 0.5: %s\n",
                after[1],
                heated,
                pass(std::abs(after[1] - heated) <= 0.5));
    std::printf("  ablated_mass - initial %.2f kg, the blob's %.2f within "
                "1e-6: %s\n",
                after[2] - before[2],
                blob,
                pass(std::abs((after[2] - before[2]) / blob - 1.) <= 1e-6));
    std::printf("  ablated_momentum %.5e, -%g x the blob's mass within 1e-6: "
                "%s\n",
                after[3],
                speed,
                pass(std::abs(after[3] / (-speed * blob) - 1.) <= 1e-6));
    std::printf("  body_momentum %.5e, the block's %.5e within 1e-6: %s\n",
                after[4],
                block,
                pass(std::abs(after[4] / block - 1.) <= 1e-6));
  }

  /// A short r-z run of the application with the diagnostics (@p extra:
  /// more lines of the Standoff diagnostics subsection, @p burst: the
  /// Energy deposition subsection's lines); its stderr into @p errors.
  int
  run(const std::string &extra, const std::string &burst, std::string &errors)
  {
    const std::string text =
      R"(set Dimension = 2
subsection Geometry
  set Coordinate system = axisymmetric
  subsection Box
    set Lower corner = 0, -12
    set Upper corner = 12, 12
    set Subdivisions = 12, 24
  end
end
subsection Boundary conditions
  set Types = 0: reflective wall, 1: outflow, 2: outflow, 3: outflow
end
subsection Discretization
  set Polynomial degree = 1
  set Numerical flux    = local Lax-Friedrichs
end
subsection Shock capturing
  set Positivity limiter = true
end
subsection Time stepping
  set Scheme   = SSP RK3
  set End time = 1e-9
end
subsection Output
  set Output directory = out
  set Screen output    = quiet
  set Write fields     = false
end
subsection Energy deposition
)" + burst +
      "end\nsubsection Standoff diagnostics\n  set Enable = true\n" + extra +
      "end\n" + materials_text("10 - sqrt(x^2 + y^2)", "0; 0");
    std::ostringstream captured;
    auto              *old    = std::cerr.rdbuf(captured.rdbuf());
    const int          status = multimaterial_test::run(text);
    std::cerr.rdbuf(old);
    errors = captured.str();
    return status;
  }
} // namespace


int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // One rank reports (the results are the same on every rank; the
  // application prints its errors on rank 0).
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0 &&
      !std::freopen("/dev/null", "w", stdout))
    return 1;
  check<2>("r-z",
           {24, 48},
           "0, 15",
           3.,
           1.,
           Point<2>(0., 11.),
           Point<2>(2., 12.),
           Point<2>(0., -1.),
           Point<2>(2., 1.));
  check<3>("3D",
           {12, 12, 12},
           "15, 0, 0",
           4.,
           2.,
           Point<3>(10., -2., -2.),
           Point<3>(12., 0., 0.),
           Point<3>(-2., -2., -2.),
           Point<3>(0., 0., 0.));

  const std::string burst = "  set Model = point burst\n"
                            "  set Energy = 1e-9\n"
                            "  set Burst position = 0, 15\n";
  std::string       errors;
  int               status = run("", burst, errors);
  const auto        rows   = multimaterial_test::read_csv("out/statistics.csv");
  bool              found  = true;
  for (const char *name : {"crushed_depth",
                           "heated_depth",
                           "ablated_mass",
                           "ablated_momentum",
                           "body_momentum"})
    found = found && !std::isnan(rows.get(name, 0));
  std::printf("application: exit status %d, the five columns in "
              "statistics.csv, at t = 0 crushed %g, heated %g, body momentum "
              "%g: %s\n",
              status,
              rows.get("crushed_depth", 0),
              rows.get("heated_depth", 0),
              rows.get("body_momentum", 0),
              pass(status == 0 && found && rows.get("crushed_depth", 0) == 0. &&
                   rows.get("heated_depth", 0) == 0. &&
                   rows.get("body_momentum", 0) == 0.));
  status = run("  set Target = rock\n", burst, errors);
  std::printf("unknown Target: exit status %d, names Standoff "
              "diagnostics/Target: %s\n",
              status,
              pass(status == 1 &&
                   errors.find("<Standoff diagnostics/Target>") !=
                     std::string::npos));
  status = run("", "  set Model = none\n", errors);
  std::printf("no point burst: exit status %d, names Standoff "
              "diagnostics/Enable: %s\n",
              status,
              pass(status == 1 &&
                   errors.find("<Standoff diagnostics/Enable>") !=
                     std::string::npos));
}
