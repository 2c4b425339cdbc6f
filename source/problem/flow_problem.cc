// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/utilities.h>

#include <regolith/base/exceptions.h>
#include <regolith/base/parameter_tools.h>
#include <regolith/eos/ideal_gas.h>
#include <regolith/problem/expression_solution.h>
#include <regolith/problem/flow_problem.h>
#include <regolith/problem/isentropic_vortex.h>
#include <regolith/problem/noh_problem.h>
#include <regolith/problem/riemann_problem.h>
#include <regolith/problem/sedov_blast.h>

#include <cctype>

namespace regolith::problem
{
  namespace
  {
    physics::PrimitiveState1D
    parse_state(const std::string &text, const std::string &entry)
    {
      const auto v = dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(text, ','));
      check_input(v.size() == 3,
                  entry,
                  "give 'density, velocity, pressure', got '" + text + "'");
      check_input(v[0] > 0., entry, "density must be > 0");
      return {v[0], v[1], v[2]};
    }

    const char *boundary_names[] = {"x-", "x+", "y-", "y+", "z-", "z+"};

    std::string
    boundary_name(const unsigned int id)
    {
      return id < 6 ? boundary_names[id] : "region";
    }

    /// Gamma of @p eos, which must be an ideal gas for the built-in @p name.
    double
    ideal_gas_gamma(const eos::EquationOfState &eos, const std::string &name)
    {
      const auto *ideal =
        dynamic_cast<const eos::EquationOfStateAdapter<eos::IdealGas> *>(&eos);
      check_input(ideal != nullptr,
                  "Initial conditions/Type",
                  name + " needs Material/Equation of state/Model = ideal gas");
      return ideal->gamma;
    }

    /// True if @p value lies on a face of the coarse mesh in direction d.
    template <int dim>
    bool
    on_coarse_face(const mesh::BoxGeometry<dim> &geometry,
                   const unsigned int            d,
                   const double                  value)
    {
      if (value <= geometry.lower[d] || value >= geometry.upper[d])
        return true;
      const double cells = (value - geometry.lower[d]) /
                           (geometry.upper[d] - geometry.lower[d]) *
                           geometry.subdivisions[d];
      return std::abs(cells - std::round(cells)) < 1e-8;
    }
  } // namespace


  template <int dim>
  void
  FlowProblem<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii;
    prm.enter_subsection("Initial conditions");
    {
      prm.declare_entry("Type",
                        "expressions",
                        Patterns::Selection("expressions|isentropic vortex|"
                                            "Riemann problem|Noh|Sedov blast"),
                        "expressions: the subsection Expressions; isentropic "
                        "vortex (2D/3D, ideal gas; exact solution); Riemann "
                        "problem (exact solution for ideal and stiffened "
                        "gas); Noh (converging cold gas, ideal gas; exact "
                        "solution); Sedov blast (point blast, ideal gas; "
                        "errors against the similarity solution).");
      prm.enter_subsection("Expressions");
      ExpressionSolution<dim>::declare_parameters(prm);
      prm.leave_subsection();

      prm.enter_subsection("Isentropic vortex");
      prm.declare_entry("Center",
                        "5",
                        Patterns::List(Patterns::Double(), 1, 3),
                        "Vortex centre at t = 0 (m): one value per direction "
                        "or one for all.");
      prm.declare_entry("Background velocity",
                        "1",
                        Patterns::List(Patterns::Double(), 1, 3),
                        "Free-stream velocity (m/s): one value per direction "
                        "or one for all.");
      prm.declare_entry("Strength",
                        "5",
                        Patterns::Double(0.),
                        "Vortex strength epsilon (dimensionless), >= 0.");
      prm.leave_subsection();

      prm.enter_subsection("Riemann problem");
      prm.declare_entry("Left state",
                        "1, 0, 1",
                        Patterns::List(Patterns::Double(), 3, 3),
                        "density (kg/m^3), normal velocity (m/s), pressure "
                        "(Pa) left of the interface.");
      prm.declare_entry("Right state",
                        "0.125, 0, 0.1",
                        Patterns::List(Patterns::Double(), 3, 3),
                        "density, normal velocity, pressure right of the "
                        "interface.");
      prm.declare_entry("Interface position",
                        "0.5",
                        Patterns::Double(),
                        "Coordinate of the interface along the direction (m).");
      prm.declare_entry("Direction",
                        "0",
                        Patterns::Integer(0, 2),
                        "Axis normal to the interface: 0 (x), 1 (y), 2 (z).");
      prm.leave_subsection();

      prm.enter_subsection("Noh");
      prm.declare_entry("Center",
                        "0",
                        Patterns::List(Patterns::Double(), 1, 3),
                        "Point the gas converges to (m): one value per "
                        "direction or one for all.");
      prm.declare_entry("Density",
                        "1",
                        Patterns::Double(0.),
                        "Initial density rho0 (kg/m^3), > 0.");
      prm.declare_entry("Speed",
                        "1",
                        Patterns::Double(0.),
                        "Initial inward speed u0 (m/s), > 0.");
      prm.declare_entry("Pressure",
                        "1e-6",
                        Patterns::Double(0.),
                        "Initial pressure p0 (Pa), > 0 and small against "
                        "rho0 u0^2 (the exact solution is for p0 -> 0).");
      prm.leave_subsection();

      prm.enter_subsection("Sedov blast");
      prm.declare_entry("Center",
                        "0",
                        Patterns::List(Patterns::Double(), 1, 3),
                        "Blast centre (m): one value per direction or one "
                        "for all.");
      prm.declare_entry("Energy",
                        "0.311357",
                        Patterns::Double(0.),
                        "Blast energy E (J; per unit length in 2D, per unit "
                        "area in 1D) of the whole line/plane/space, > 0; a "
                        "domain holding a quarter of the deposit box holds "
                        "E/4. In r-z (Geometry/Coordinate system = "
                        "axisymmetric) the energy of the whole sphere: a "
                        "domain z >= 0 holds E/2.");
      prm.declare_entry("Deposit half width",
                        "0.05",
                        Patterns::Double(0.),
                        "Half width a (m) of the box |x - c| < a that holds "
                        "the energy uniformly at t = 0, > 0; its faces must "
                        "lie on coarse-cell faces (or outside the domain), "
                        "so that the projection holds E exactly.");
      prm.declare_entry("Ambient density",
                        "1",
                        Patterns::Double(0.),
                        "rho0 (kg/m^3), > 0.");
      prm.declare_entry("Ambient pressure",
                        "1e-6",
                        Patterns::Double(0.),
                        "p0 (Pa), > 0 and negligible against the blast "
                        "(the similarity solution is for p0 -> 0).");
      prm.leave_subsection();
    }
    prm.leave_subsection();

    prm.enter_subsection("Boundary conditions");
    {
      prm.declare_entry(
        "Types",
        "",
        Patterns::Map(Patterns::Integer(0, 254),
                      Patterns::Selection(dg::boundary_type_names())),
        "Boundary id: type, comma separated, e.g. '0: periodic, 1: periodic, "
        "2: reflective wall, 3: outflow'. Box ids: x- 0, x+ 1, y- 2, y+ 3, "
        "z- 4, z+ 5. Unlisted boundaries are reflective walls. Periodic must "
        "be set on both faces of a direction. Ids from 6 up are those of "
        "Geometry/Box/Boundary id regions. 'inflow' uses the subsection "
        "Inflow; 'exact solution' prescribes the exact solution of a "
        "built-in case; 'outflow' is a characteristic far-field boundary "
        "whose far field is the initial state at the boundary (waves leave "
        "freely, incoming characteristics take the far-field values).");
      prm.enter_subsection("Inflow");
      ExpressionSolution<dim>::declare_parameters(prm);
      prm.leave_subsection();
    }
    prm.leave_subsection();
  }


  template <int dim>
  void
  FlowProblem<dim>::parse_parameters(
    dealii::ParameterHandler                   &prm,
    std::shared_ptr<const eos::EquationOfState> eos,
    const mesh::BoxGeometry<dim>               &geometry)
  {
    // Boundary types first: the vortex needs to know the periodic directions.
    periodic.fill(false);
    ids = geometry.boundary_ids();
    prm.enter_subsection("Boundary conditions");
    std::map<unsigned int, std::string> requested;
    for (const auto &item :
         dealii::Utilities::split_string_list(prm.get("Types"), ','))
      {
        const auto pair       = dealii::Utilities::split_string_list(item, ':');
        const unsigned int id = dealii::Utilities::string_to_int(pair[0]);
        check_input(id < 2 * dim || geometry.boundary_id_regions.count(id),
                    "Boundary conditions/Types",
                    "boundary id " + pair[0] + " does not exist in " +
                      std::to_string(dim) + "D (ids 0 to " +
                      std::to_string(2 * dim - 1) +
                      (geometry.boundary_id_regions.empty() ?
                         ")" :
                         " and those of Geometry/Box/Boundary id regions)"));
        requested[id] = pair[1];
      }
    for (unsigned int d = 0; d < dim; ++d)
      {
        const bool lo =
          requested.count(2 * d) && requested[2 * d] == "periodic";
        const bool hi =
          requested.count(2 * d + 1) && requested[2 * d + 1] == "periodic";
        check_input(lo == hi,
                    "Boundary conditions/Types",
                    std::string("periodic must be set on both ") +
                      boundary_names[2 * d] + " and " +
                      boundary_names[2 * d + 1]);
        periodic[d] = lo;
      }
    std::shared_ptr<const PrimitiveSolution<dim>> inflow;
    if (std::any_of(requested.begin(), requested.end(), [](const auto &p) {
          return p.second == "inflow";
        }))
      {
        prm.enter_subsection("Inflow");
        inflow = std::make_shared<ExpressionSolution<dim>>(
          prm,
          "Boundary conditions/Inflow",
          geometry.lower);
        prm.leave_subsection();
      }
    prm.leave_subsection();

    // Initial (and exact) solution.
    prm.enter_subsection("Initial conditions");
    type = prm.get("Type");
    if (type == "expressions")
      {
        prm.enter_subsection("Expressions");
        solution = std::make_shared<ExpressionSolution<dim>>(
          prm,
          "Initial conditions/Expressions",
          geometry.lower);
        prm.leave_subsection();
      }
    else if (type == "isentropic vortex")
      {
        const auto *ideal =
          dynamic_cast<const eos::EquationOfStateAdapter<eos::IdealGas> *>(
            eos.get());
        check_input(ideal != nullptr,
                    "Initial conditions/Type",
                    "the isentropic vortex needs Material/Equation of "
                    "state/Model = ideal gas");
        check_input(dim >= 2,
                    "Initial conditions/Type",
                    "the isentropic vortex needs Dimension = 2 or 3");
        prm.enter_subsection("Isentropic vortex");
        const auto c = parse_per_direction<dim>(
          prm.get("Center"),
          "Initial conditions/Isentropic vortex/Center");
        const auto u = parse_per_direction<dim>(
          prm.get("Background velocity"),
          "Initial conditions/Isentropic vortex/Background velocity");
        const double strength = prm.get_double("Strength");
        prm.leave_subsection();
        dealii::Point<dim>      center;
        dealii::Tensor<1, dim>  velocity;
        std::array<double, dim> periods;
        for (unsigned int d = 0; d < dim; ++d)
          {
            center[d]   = c[d];
            velocity[d] = u[d];
            periods[d] =
              periodic[d] ? geometry.upper[d] - geometry.lower[d] : 0.;
          }
        solution = std::make_shared<IsentropicVortex<dim>>(ideal->gamma,
                                                           strength,
                                                           center,
                                                           velocity,
                                                           periods);
      }
    else if (type == "Noh")
      {
        const double gamma = ideal_gas_gamma(*eos, "Noh");
        prm.enter_subsection("Noh");
        const std::string base = "Initial conditions/Noh/";
        const auto        c =
          parse_per_direction<dim>(prm.get("Center"), base + "Center");
        const double rho0 = prm.get_double("Density");
        const double u0   = prm.get_double("Speed");
        const double p0   = prm.get_double("Pressure");
        prm.leave_subsection();
        check_input(rho0 > 0., base + "Density", "must be > 0");
        check_input(u0 > 0., base + "Speed", "must be > 0");
        check_input(p0 > 0., base + "Pressure", "must be > 0");
        dealii::Point<dim> center;
        for (unsigned int d = 0; d < dim; ++d)
          center[d] = c[d];
        solution = std::make_shared<NohProblem<dim>>(gamma,
                                                     rho0,
                                                     u0,
                                                     p0,
                                                     center,
                                                     geometry.axisymmetric);
      }
    else if (type == "Sedov blast")
      {
        const double gamma = ideal_gas_gamma(*eos, "Sedov blast");
        prm.enter_subsection("Sedov blast");
        const std::string base = "Initial conditions/Sedov blast/";
        const auto        c =
          parse_per_direction<dim>(prm.get("Center"), base + "Center");
        const double energy     = prm.get_double("Energy");
        const double half_width = prm.get_double("Deposit half width");
        const double rho0       = prm.get_double("Ambient density");
        const double p0         = prm.get_double("Ambient pressure");
        prm.leave_subsection();
        check_input(energy > 0., base + "Energy", "must be > 0");
        check_input(half_width > 0.,
                    base + "Deposit half width",
                    "must be > 0");
        check_input(rho0 > 0., base + "Ambient density", "must be > 0");
        check_input(p0 > 0., base + "Ambient pressure", "must be > 0");
        dealii::Point<dim> center;
        for (unsigned int d = 0; d < dim; ++d)
          {
            center[d] = c[d];
            // Cell-aligned box faces make the projected energy exact.
            check_input(on_coarse_face(geometry, d, c[d] - half_width) &&
                          on_coarse_face(geometry, d, c[d] + half_width),
                        base + "Deposit half width",
                        "the faces of the deposit box (centre +- half width) "
                        "must lie on faces of the coarse mesh (Geometry/Box/"
                        "Subdivisions) or outside the domain");
          }
        solution = std::make_shared<SedovBlast<dim>>(gamma,
                                                     energy,
                                                     half_width,
                                                     rho0,
                                                     p0,
                                                     center,
                                                     geometry.axisymmetric);
      }
    else
      {
        prm.enter_subsection("Riemann problem");
        const std::string base = "Initial conditions/Riemann problem/";
        const auto        left =
          parse_state(prm.get("Left state"), base + "Left state");
        const auto right =
          parse_state(prm.get("Right state"), base + "Right state");
        const unsigned int direction = prm.get_integer("Direction");
        check_input(direction < dim,
                    base + "Direction",
                    "must be below the dimension " + std::to_string(dim));
        const double position = prm.get_double("Interface position");
        prm.leave_subsection();
        try
          {
            solution = std::make_shared<RiemannProblem<dim>>(left,
                                                             right,
                                                             position,
                                                             direction,
                                                             *eos);
          }
        catch (const InputError &error)
          {
            throw InputError("Parameter <" + base +
                             "Left state/Right state>: " + error.what());
          }
      }
    prm.leave_subsection();

    // The descriptor, with "exact solution" as inflow of the exact state.
    boundaries = dg::BoundaryDescriptor<dim>();
    for (const auto &[id, name] : requested)
      {
        if (name == "periodic")
          continue;
        if (name == "reflective wall")
          boundaries.types[id] = dg::BoundaryType::reflective_wall;
        else if (name == "outflow")
          {
            // The far field of a characteristic boundary is the initial
            // state at the boundary.
            boundaries.types[id] = dg::BoundaryType::outflow;
            boundaries.far_field_states[id] =
              std::make_shared<ConservedStateFunction<dim>>(solution, eos, 0.);
          }
        else
          {
            const bool exact = name == "exact solution";
            check_input(!exact || solution->is_exact(),
                        "Boundary conditions/Types",
                        "'exact solution' needs an initial condition with an "
                        "exact solution (isentropic vortex, a Riemann "
                        "problem in an ideal or stiffened gas, Noh, Sedov "
                        "blast, or expressions with Is exact solution = "
                        "true)");
            boundaries.types[id] = dg::BoundaryType::inflow;
            boundaries.inflow_states[id] =
              std::make_shared<ConservedStateFunction<dim>>(exact ? solution :
                                                                    inflow,
                                                            eos);
          }
      }
  }


  template <int dim>
  std::string
  FlowProblem<dim>::initial_condition_entry(const std::string &quantity) const
  {
    if (type == "expressions")
      return "Initial conditions/Expressions/" + quantity;
    std::string section = type;
    section[0]          = std::toupper(section[0]);
    return "Initial conditions/" + section;
  }


  template <int dim>
  std::string
  FlowProblem<dim>::describe_boundaries() const
  {
    std::string text;
    for (const unsigned int id : ids)
      {
        std::string name;
        if (id < 2 * dim && periodic[id / 2])
          name = "periodic";
        else
          switch (boundaries.type(id))
            {
              case dg::BoundaryType::reflective_wall:
                name = "reflective wall";
                break;
              case dg::BoundaryType::outflow:
                name = "outflow";
                break;
              default:
                name = "inflow";
            }
        text += std::string(text.empty() ? "" : ", ") + boundary_name(id) +
                " (" + std::to_string(id) + "): " + name;
      }
    return text;
  }

  template struct FlowProblem<1>;
  template struct FlowProblem<2>;
  template struct FlowProblem<3>;
} // namespace regolith::problem
