// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// The cell-centric Runge-Kutta stage (DGOperatorBase::
// apply_cell_centric_stage(): faces integrated from both sides, inverse
// mass and vector updates per cell) computes the same stages as the
// face-centric loop with its separate inverse-mass pass. For 1D, 2D and 3D
// cases with every boundary type (inflow from a prescribed state, outflow,
// reflective walls, periodic), cell counts that leave cell batches partly
// filled, HLLC and local Lax-Friedrichs fluxes, with and without the
// limiters, 12 steps of each low-storage scheme from the same state: the
// largest difference of the two solutions, relative to the largest value,
// must be round-off (< 1e-12). 1D meshes, a mesh with hanging faces and
// one-lane builds (REGOLITH_SIMD=off) must fall back to the face-centric loop,
// and the face-centric loop (SSP RK3) must be unchanged on the matrix-free
// set-up of the cell-centric stages. Run on 1 and 2 ranks (ghost faces between
// ranks).
#include <deal.II/base/mpi.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_dgq.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>

#include <regolith/dg/dg_operator.h>
#include <regolith/dg/time_integrator.h>
#include <regolith/drivers/dg_driver.h>
#include <regolith/eos/library.h>
#include <regolith/mesh/box_geometry.h>
#include <regolith/problem/flow_problem.h>
#include <regolith/problem/primitive_solution.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>

namespace
{
  using namespace regolith;

  struct Case
  {
    std::string name;
    int         dim;
    std::string text;
  };

  template <int dim>
  void
  run_case(const Case &c, MPI_Comm comm)
  {
    using namespace dealii;
    ParameterHandler prm;
    prm.declare_entry("Dimension", "2", Patterns::Integer(1, 3));
    prm.enter_subsection("Material");
    prm.enter_subsection("Equation of state");
    eos::declare_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    drivers::DGDriver<dim>::declare_parameters(prm);
    prm.parse_input_from_string(c.text, "", true);

    prm.enter_subsection("Material");
    prm.enter_subsection("Equation of state");
    std::shared_ptr<const eos::EquationOfState> eos =
      eos::create(prm, "Material/Equation of state");
    prm.leave_subsection();
    prm.leave_subsection();
    mesh::BoxGeometry<dim> geometry;
    geometry.parse_parameters(prm);
    problem::FlowProblem<dim> problem;
    problem.parse_parameters(prm, eos, geometry);
    dg::LimiterSettings limiter;
    limiter.parse_parameters(prm);
    prm.enter_subsection("Discretization");
    const unsigned int degree = prm.get_integer("Polynomial degree");
    const auto flux = physics::parse_numerical_flux(prm.get("Numerical flux"));
    prm.leave_subsection();
    prm.enter_subsection("Time stepping");
    const auto   scheme  = dg::parse_time_stepping_scheme(prm.get("Scheme"));
    const double courant = prm.get_double("Courant number");
    prm.leave_subsection();

    const auto     tria = geometry.create_triangulation(comm, problem.periodic);
    MappingQ1<dim> mapping;
    FESystem<dim>  fe(FE_DGQ<dim>(degree), dim + 2);
    DoFHandler<dim> dof_handler(*tria);
    dof_handler.distribute_dofs(fe);

    dg::VectorType solution[2];
    bool           cell_centric[2];
    double         dt = 0.;
    for (unsigned int variant = 0; variant < 2; ++variant)
      {
        dg::OperatorSettings<dim> settings;
        settings.eos        = eos;
        settings.flux       = flux;
        settings.boundaries = problem.boundaries;
        settings.limiter    = limiter;
        // As the driver does: one-lane builds keep the face-centric loop.
        settings.cell_centric_stages = (variant == 0) && n_simd_lanes > 1;
        const auto op = dg::create_dg_operator<dim>(degree, settings);
        op->reinit(mapping, dof_handler);
        cell_centric[variant] = op->has_cell_centric_stages();

        dg::TimeIntegrator<dim> integrator(scheme);
        op->initialize_vector(solution[variant]);
        integrator.reinit(solution[variant]);
        problem::ConservedStateFunction<dim> initial(problem.solution, eos, 0.);
        op->project(initial, solution[variant]);
        op->limit(solution[variant]);
        if (variant == 0)
          {
            dg::AdmissibilityReport<dim> report;
            dt = op->compute_time_step(solution[variant], courant, report);
          }
        double time = 0.;
        for (unsigned int step = 0; step < 12; ++step, time += dt)
          integrator.perform_time_step(*op, time, dt, solution[variant]);
      }

    const double scale = solution[1].linfty_norm();
    solution[0] -= solution[1];
    const double difference = solution[0].linfty_norm() / scale;
    // The cell-centric stage must run exactly where the mesh and the build
    // allow it (2D/3D, no hanging faces, more than one SIMD lane), and the
    // face-centric variant never.
    const bool mesh_allows = dim > 1 && !tria->has_hanging_nodes();
    const bool as_expected =
      cell_centric[0] == (mesh_allows && n_simd_lanes > 1) && !cell_centric[1];
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      std::cout << std::left << std::setw(34) << c.name
                << " mesh allows cell-centric: "
                << (mesh_allows ? "yes" : "no ")
                << " loop as expected: " << (as_expected ? "yes" : "NO")
                << "  relative difference < 1e-12: "
                << (difference < 1e-12 ? "yes" : "NO") << std::endl;
    if (difference >= 1e-12 && Utilities::MPI::this_mpi_process(comm) == 0)
      std::cout << "  difference " << difference << std::endl;
  }

  const char *vortex_2d = R"(
subsection Geometry
  set Global refinements = 0
  subsection Box
    set Lower corner = 0, 0
    set Upper corner = 10, 10
    set Subdivisions = 7, 5
  end
end
subsection Initial conditions
  set Type = isentropic vortex
end
)";
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;

  const std::vector<Case> cases = {
    {"1D Sod, k=2, outflow, limiters",
     1,
     R"(set Dimension = 1
subsection Geometry
  set Global refinements = 5
end
subsection Initial conditions
  set Type = Riemann problem
end
subsection Boundary conditions
  set Types = 0: outflow, 1: reflective wall
end
subsection Discretization
  set Polynomial degree = 2
end
subsection Shock capturing
  set Positivity limiter = true
  set Indicator blending = true
end
subsection Time stepping
  set Courant number = 0.3
end
)"},
    {"2D vortex, k=3, inflow/outflow/wall", 2, std::string(vortex_2d) + R"(
subsection Boundary conditions
  set Types = 0: exact solution, 1: outflow, 2: reflective wall, 3: exact solution
end
subsection Discretization
  set Polynomial degree = 3
  set Numerical flux = local Lax-Friedrichs
end
)"},
    {"2D vortex, k=4, periodic x, walls y", 2, std::string(vortex_2d) + R"(
subsection Boundary conditions
  set Types = 0: periodic, 1: periodic, 2: reflective wall, 3: reflective wall
end
subsection Discretization
  set Polynomial degree = 4
end
subsection Time stepping
  set Scheme = low storage RK33
end
)"},
    {"2D vortex, k=2, SSP RK3 (face loop)", 2, std::string(vortex_2d) + R"(
subsection Boundary conditions
  set Types = 0: periodic, 1: periodic, 2: periodic, 3: periodic
end
subsection Time stepping
  set Scheme = SSP RK3
end
)"},
    {"2D Riemann, k=2, walls, limiters, RK74",
     2,
     R"(set Dimension = 2
subsection Geometry
  set Global refinements = 2
  subsection Box
    set Subdivisions = 3, 1
  end
end
subsection Initial conditions
  set Type = Riemann problem
end
subsection Boundary conditions
  set Types = 0: reflective wall, 1: outflow, 2: reflective wall, 3: reflective wall
end
subsection Shock capturing
  set Positivity limiter = true
  set Indicator blending = true
end
subsection Time stepping
  set Scheme = low storage RK74
  set Courant number = 0.3
end
)"},
    {"2D vortex, k=2, hanging faces", 2, std::string(vortex_2d) + R"(
subsection Geometry
  set Local refinements = 1
  set Local refinement box = 3, 3; 7, 7
end
subsection Boundary conditions
  set Types = 0: exact solution, 1: exact solution, 2: exact solution, 3: exact solution
end
)"},
    {"3D Riemann, k=2, outflow/wall/periodic",
     3,
     R"(set Dimension = 3
subsection Geometry
  subsection Box
    set Subdivisions = 5, 3, 2
  end
end
subsection Initial conditions
  set Type = Riemann problem
end
subsection Boundary conditions
  set Types = 0: outflow, 1: outflow, 2: reflective wall, 3: reflective wall, 4: periodic, 5: periodic
end
subsection Discretization
  set Polynomial degree = 2
end
)"}};

  for (const auto &c : cases)
    {
      if (c.dim == 1)
        run_case<1>(c, comm);
      else if (c.dim == 2)
        run_case<2>(c, comm);
      else
        run_case<3>(c, comm);
    }
  return 0;
}
