// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/numerics/vector_tools.h>

#include <regolith/base/exceptions.h>
#include <regolith/postprocess/point_values.h>
#include <regolith/sources/self_gravity.h>

#include <cmath>
#include <map>
#include <sstream>

namespace regolith::sources
{
  namespace
  {
    /// The far field of a point mass M at c: -G M / |x - c|.
    template <int dim>
    class PointMassPotential : public dealii::Function<dim>
    {
    public:
      PointMassPotential(const double gm, const dealii::Point<dim> &c)
        : gm(gm)
        , c(c)
      {}

      double
      value(const dealii::Point<dim> &x, const unsigned int) const override
      {
        return -gm / std::max(x.distance(c), 1e-300);
      }

    private:
      double             gm;
      dealii::Point<dim> c;
    };
  } // namespace


  template <int dim>
  void
  SelfGravity<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii;
    prm.enter_subsection("Gravity");
    prm.declare_entry("Self-gravity",
                      "false",
                      Patterns::Bool(),
                      "Solve Poisson's equation for the potential of the "
                      "run's own mass (FE_Q, CG with Trilinos AMG; 3D or "
                      "r-z): escape speeds, bound and unbound mass in "
                      "statistics.csv (doc/standoff.md).");
    prm.declare_entry("Gravitational constant",
                      "6.674e-11",
                      Patterns::Double(0.),
                      "G, m^3/(kg s^2), > 0.");
    prm.declare_entry("Degree",
                      "2",
                      Patterns::Integer(1, 4),
                      "Degree of the FE_Q potential, 1 to 4.");
    prm.declare_entry("Recompute interval",
                      "0",
                      Patterns::Integer(0),
                      "Steps between solves; 0: once, at t = 0.");
    prm.declare_entry("Solver tolerance",
                      "1e-10",
                      Patterns::Double(0.),
                      "CG stops at this residual relative to the right-hand "
                      "side's, in (0, 1).");
    prm.declare_entry("Report points",
                      "",
                      Patterns::Anything(),
                      "Points (coordinates separated by commas, points by "
                      "semicolons) whose potential and escape speed "
                      "sqrt(-2 phi) the log reports after each solve and "
                      "statistics.csv has as potential_<i>.");
    prm.leave_subsection();
  }


  template <int dim>
  void
  SelfGravity<dim>::parse_parameters(dealii::ParameterHandler &prm,
                                     const bool                rz)
  {
    prm.enter_subsection("Gravity");
    enable                   = prm.get_bool("Self-gravity");
    G                        = prm.get_double("Gravitational constant");
    degree                   = prm.get_integer("Degree");
    recompute_interval       = prm.get_integer("Recompute interval");
    tolerance                = prm.get_double("Solver tolerance");
    const std::string points = prm.get("Report points");
    prm.leave_subsection();
    axisymmetric = rz;
    if (!enable)
      return;
    check_input(dim == 3 || (dim == 2 && rz),
                "Gravity/Self-gravity",
                "needs 3D or r-z (Dimension = 2 with Geometry/Coordinate "
                "system = axisymmetric): a 2D Cartesian mass is a line mass");
    check_input(G > 0., "Gravity/Gravitational constant", "must be > 0");
    check_input(tolerance > 0. && tolerance < 1.,
                "Gravity/Solver tolerance",
                "must be in (0, 1)");
    report_points.clear();
    for (const auto &text : dealii::Utilities::split_string_list(points, ';'))
      {
        const auto words = dealii::Utilities::split_string_list(text, ',');
        check_input(words.size() == dim,
                    "Gravity/Report points",
                    "each point needs " + std::to_string(dim) +
                      " coordinates; got '" + text + "'");
        dealii::Point<dim> x;
        for (unsigned int d = 0; d < dim; ++d)
          x[d] = dealii::Utilities::string_to_double(words[d]);
        report_points.push_back(x);
      }
  }


  template <int dim>
  void
  SelfGravity<dim>::solve(const dealii::Mapping<dim>      &mapping,
                          const dealii::DoFHandler<dim>   &dg_dofs,
                          const dg::VectorType            &solution,
                          const dealii::types::boundary_id axis_id)
  {
    using namespace dealii;
    if (!enable)
      return;
    const auto     &tria = dg_dofs.get_triangulation();
    const MPI_Comm  comm = dg_dofs.get_communicator();
    const FE_Q<dim> fe(degree);
    if (!dofs)
      dofs = std::make_shared<DoFHandler<dim>>();
    dofs->reinit(tria);
    dofs->distribute_dofs(fe);
    const IndexSet owned = dofs->locally_owned_dofs();
    IndexSet       relevant;
    DoFTools::extract_locally_relevant_dofs(*dofs, relevant);

    // The density at the Gauss points of the DG cells (same cells).
    const QGauss<dim> quadrature(std::max(degree, dg_dofs.get_fe().degree) + 1);
    FEValues<dim>     dg_values(mapping,
                            dg_dofs.get_fe(),
                            quadrature,
                            update_values | update_quadrature_points |
                              update_JxW_values);
    FEValues<dim>     values(mapping,
                         fe,
                         quadrature,
                         update_values | update_gradients |
                           update_quadrature_points | update_JxW_values);
    const FEValuesExtractors::Scalar density(0);
    std::vector<double>              rho(quadrature.size());
    solution.update_ghost_values();
    const auto weight = [&](const FEValues<dim> &v, const unsigned int q) {
      return v.JxW(q) *
             (axisymmetric ? 2. * numbers::PI * v.quadrature_point(q)[0] : 1.);
    };

    // Mass and its centre for the far field.
    double moments[1 + dim] = {};
    for (const auto &cell : dg_dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          dg_values.reinit(cell);
          dg_values[density].get_function_values(solution, rho);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              const double m = weight(dg_values, q) * rho[q];
              moments[0] += m;
              for (unsigned int d = 0; d < dim; ++d)
                moments[1 + d] += m * dg_values.quadrature_point(q)[d];
            }
        }
    Utilities::MPI::sum(ArrayView<const double>(moments, 1 + dim),
                        comm,
                        ArrayView<double>(moments, 1 + dim));
    mass = moments[0];
    for (unsigned int d = 0; d < dim; ++d)
      centre[d] = moments[1 + d] / mass;
    if (axisymmetric)
      centre[0] = 0.; // the axis, by symmetry

    AffineConstraints<double> constraints;
    constraints.reinit(relevant);
    DoFTools::make_hanging_node_constraints(*dofs, constraints);
    const PointMassPotential<dim>                       far(G * mass, centre);
    std::map<types::boundary_id, const Function<dim> *> boundary;
    for (const auto id : tria.get_boundary_ids())
      if (!(axisymmetric && id == axis_id))
        boundary[id] = &far;
    VectorTools::interpolate_boundary_values(mapping,
                                             *dofs,
                                             boundary,
                                             constraints);
    constraints.close();

    DynamicSparsityPattern pattern(relevant);
    DoFTools::make_sparsity_pattern(*dofs, pattern, constraints, false);
    SparsityTools::distribute_sparsity_pattern(pattern, owned, comm, relevant);
    TrilinosWrappers::SparseMatrix matrix;
    matrix.reinit(owned, owned, pattern, comm);
    TrilinosWrappers::MPI::Vector rhs(owned, comm), x(owned, comm);

    // -laplacian(phi) = -4 pi G rho, weak form with the weight r in r-z.
    const unsigned int                   n = fe.n_dofs_per_cell();
    FullMatrix<double>                   cell_matrix(n, n);
    Vector<double>                       cell_rhs(n);
    std::vector<types::global_dof_index> indices(n);
    for (const auto &cell : dofs->active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const typename DoFHandler<dim>::active_cell_iterator
            dg_cell(&tria, cell->level(), cell->index(), &dg_dofs);
          values.reinit(cell);
          dg_values.reinit(dg_cell);
          dg_values[density].get_function_values(solution, rho);
          cell_matrix = 0.;
          cell_rhs    = 0.;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              const double w = weight(values, q);
              for (unsigned int i = 0; i < n; ++i)
                {
                  for (unsigned int j = 0; j < n; ++j)
                    cell_matrix(i, j) +=
                      values.shape_grad(i, q) * values.shape_grad(j, q) * w;
                  cell_rhs(i) -= 4. * numbers::PI * G * rho[q] *
                                 values.shape_value(i, q) * w;
                }
            }
          cell->get_dof_indices(indices);
          constraints.distribute_local_to_global(cell_matrix,
                                                 cell_rhs,
                                                 indices,
                                                 matrix,
                                                 rhs);
        }
    matrix.compress(VectorOperation::add);
    rhs.compress(VectorOperation::add);

    TrilinosWrappers::PreconditionAMG                 amg;
    TrilinosWrappers::PreconditionAMG::AdditionalData data;
    data.elliptic              = true;
    data.higher_order_elements = degree > 1;
    amg.initialize(matrix, data);
    SolverControl control(1000, tolerance * rhs.l2_norm());
    SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
    cg.solve(matrix, x, rhs, amg);
    iterations = control.last_step();
    constraints.distribute(x);
    phi.reinit(owned, relevant, comm);
    phi = x;

    report_values.clear();
    for (const auto &value :
         postprocess::point_values(mapping, *dofs, phi, report_points))
      {
        AssertThrow(!value.empty(),
                    ExcMessage("Gravity/Report points: a point outside the "
                               "mesh"));
        report_values.push_back(value[0]);
      }
  }


  template <int dim>
  double
  SelfGravity<dim>::potential(const dealii::Mapping<dim> &mapping,
                              const dealii::Point<dim>   &x) const
  {
    const auto values =
      postprocess::point_values(mapping,
                                *dofs,
                                phi,
                                std::vector<dealii::Point<dim>>{x});
    AssertThrow(!values[0].empty(),
                dealii::ExcMessage("Gravity/Report points: a point outside "
                                   "the mesh"));
    return values[0][0];
  }


  template <int dim>
  std::vector<std::string>
  SelfGravity<dim>::column_names() const
  {
    if (!enable)
      return {};
    std::vector<std::string> names;
    for (unsigned int i = 0; i < report_points.size(); ++i)
      names.push_back("potential_" + std::to_string(i));
    names.push_back("bound_mass");
    names.push_back("unbound_mass");
    // The bound material's mass-weighted velocity (the deflection), in r-z
    // along the axis only (the radial components cancel).
    const char *axes[3] = {"x", "y", "z"};
    for (unsigned int d = axisymmetric ? dim - 1 : 0; d < dim; ++d)
      names.push_back(std::string("bound_velocity_") +
                      axes[dim == 2 && d == 1 ? 2 : d]);
    for (unsigned int i = 0; i < report_points.size(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        names.push_back("velocity_" + std::to_string(i) + "_" +
                        (dim == 2 ? (d == 0 ? "r" : "z") : axes[d]));
    return names;
  }


  template <int dim>
  std::vector<double>
  SelfGravity<dim>::columns(const dealii::Mapping<dim>    &mapping,
                            const dealii::DoFHandler<dim> &dg_dofs,
                            const dg::VectorType          &solution) const
  {
    using namespace dealii;
    if (!enable)
      return {};
    std::vector<double> result = report_values;
    const auto         &tria   = dg_dofs.get_triangulation();
    const QGauss<dim>   quadrature(dg_dofs.get_fe().degree + 1);
    FEValues<dim>       dg_values(mapping,
                            dg_dofs.get_fe(),
                            quadrature,
                            update_values | update_quadrature_points |
                              update_JxW_values);
    FEValues<dim> values(mapping, dofs->get_fe(), quadrature, update_values);
    const unsigned int               n_q = quadrature.size();
    std::vector<double>              rho(n_q), potential_values(n_q);
    std::vector<Tensor<1, dim>>      momentum(n_q);
    const FEValuesExtractors::Scalar density(0);
    const FEValuesExtractors::Vector momenta(1);
    solution.update_ghost_values();
    double masses[2 + dim] = {}; // bound, unbound, bound momentum
    for (const auto &cell : dg_dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const typename DoFHandler<dim>::active_cell_iterator
            g_cell(&tria, cell->level(), cell->index(), dofs.get());
          dg_values.reinit(cell);
          values.reinit(g_cell);
          dg_values[density].get_function_values(solution, rho);
          dg_values[momenta].get_function_values(solution, momentum);
          values.get_function_values(phi, potential_values);
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const double w =
                dg_values.JxW(q) *
                (axisymmetric ?
                   2. * numbers::PI * dg_values.quadrature_point(q)[0] :
                   1.);
              const double specific =
                0.5 * momentum[q].norm_square() / (rho[q] * rho[q]) +
                potential_values[q];
              masses[specific > 0. ? 1 : 0] += w * rho[q];
              if (!(specific > 0.))
                for (unsigned int d = 0; d < dim; ++d)
                  masses[2 + d] += w * momentum[q][d];
            }
        }
    const MPI_Comm comm = dg_dofs.get_communicator();
    Utilities::MPI::sum(ArrayView<const double>(masses, 2 + dim),
                        comm,
                        ArrayView<double>(masses, 2 + dim));
    result.push_back(masses[0]);
    result.push_back(masses[1]);
    for (unsigned int d = axisymmetric ? dim - 1 : 0; d < dim; ++d)
      result.push_back(masses[0] > 0. ? masses[2 + d] / masses[0] : 0.);
    // The velocity at the report points: momentum over density.
    for (const auto &w :
         postprocess::point_values(mapping, dg_dofs, solution, report_points))
      {
        AssertThrow(!w.empty(),
                    ExcMessage("Gravity/Report points: a point outside the "
                               "mesh"));
        for (unsigned int d = 0; d < dim; ++d)
          result.push_back(w[1 + d] / w[0]);
      }
    return result;
  }


  template <int dim>
  std::string
  SelfGravity<dim>::describe() const
  {
    std::ostringstream s;
    s.precision(5);
    s << "Self-gravity: mass " << mass << " kg, centre (";
    for (unsigned int d = 0; d < dim; ++d)
      s << (d ? ", " : "") << centre[d];
    s << "), GM " << G * mass << " m^3/s^2, " << iterations << " CG steps";
    for (unsigned int i = 0; i < report_points.size(); ++i)
      {
        s << "; at (";
        for (unsigned int d = 0; d < dim; ++d)
          s << (d ? ", " : "") << report_points[i][d];
        s << "): potential " << report_values[i] << " m^2/s^2, escape speed "
          << std::sqrt(std::max(-2. * report_values[i], 0.)) << " m/s";
      }
    s << ".";
    return s.str();
  }

  template class SelfGravity<1>;
  template class SelfGravity<2>;
  template class SelfGravity<3>;
} // namespace regolith::sources
