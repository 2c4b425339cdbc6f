// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/function_parser.h>
#include <deal.II/base/utilities.h>

#include <deal.II/distributed/shared_tria.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <regolith/base/exceptions.h>
#include <regolith/base/parameter_tools.h>
#include <regolith/mesh/box_geometry.h>

namespace regolith::mesh
{
  namespace
  {
    const std::string region_entry = "Geometry/Box/Boundary id regions";

    /// The muparser test of a boundary id region, for points of the box.
    template <int dim>
    std::unique_ptr<dealii::FunctionParser<dim>>
    region_test(const std::string &expression)
    {
      auto test = std::make_unique<dealii::FunctionParser<dim>>(1);
      try
        {
          test->initialize(dim == 1 ? "x" : (dim == 2 ? "x,y" : "x,y,z"),
                           expression,
                           {});
          // muparser parses on first use: evaluate once to catch errors.
          test->value(dealii::Point<dim>());
        }
      catch (...)
        {
          throw InputError("Parameter <" + region_entry + ">: cannot parse '" +
                           expression +
                           "' as an expression of the "
                           "coordinates");
        }
      return test;
    }
  } // namespace


  template <int dim>
  void
  BoxGeometry<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii;
    prm.enter_subsection("Geometry");
    prm.declare_entry("Type",
                      "box",
                      Patterns::Selection("box"),
                      "Shape of the domain.");
    prm.declare_entry(
      "Coordinate system",
      "cartesian",
      Patterns::Selection("cartesian|axisymmetric"),
      "cartesian, or axisymmetric (2D only): x is the radius r >= 0 and y "
      "the axis z; the equations are those of a body of revolution "
      "(radius-weighted integrals, hoop terms; doc/axisymmetric.md). A "
      "boundary on the axis (lower x corner 0, boundary id 0) must be "
      "'reflective wall' (the symmetry condition).");
    prm.declare_entry("Global refinements",
                      "0",
                      Patterns::Integer(0, 20),
                      "Number of uniform refinements of the coarse mesh, "
                      "0 to 20.");
    prm.enter_subsection("Box");
    prm.declare_entry("Lower corner",
                      "0",
                      Patterns::List(Patterns::Double(), 1, 3),
                      "Lower corner in m: one value per direction, or one "
                      "value for all directions.");
    prm.declare_entry("Upper corner",
                      "1",
                      Patterns::List(Patterns::Double(), 1, 3),
                      "Upper corner in m, each coordinate above the lower "
                      "corner's: one value per direction, or one for all.");
    prm.declare_entry("Subdivisions",
                      "1",
                      Patterns::List(Patterns::Integer(1), 1, 3),
                      "Coarse cells per direction (>= 1): one value per "
                      "direction, or one for all.");
    prm.declare_entry(
      "Boundary id regions",
      "",
      Patterns::Anything(),
      "Extra boundary ids, as 'id: expression; id: expression', id 6 to "
      "254: boundary faces of the coarse mesh whose centre makes the "
      "muparser expression of x, y, z non-zero (e.g. 'x < 1/6 && y < 0.5') "
      "get the id (where regions overlap, the larger id wins); refined "
      "faces inherit it, so a region's border must lie on coarse-cell faces "
      "(choose Subdivisions). "
      "Used to split one box face into two boundary conditions.");
    prm.leave_subsection();
    prm.declare_entry("Local refinements",
                      "0",
                      Patterns::Integer(0, 10),
                      "Extra refinements, after the global ones, of the cells "
                      "whose centre lies in the Local refinement box; gives a "
                      "mesh with hanging faces (0 to 10).");
    prm.declare_entry("Local refinement box",
                      "0; 0",
                      Patterns::Anything(),
                      "Lower and upper corner (m) of the region refined by "
                      "Local refinements, as 'x0, y0, z0; x1, y1, z1' (one "
                      "value for all directions, or one per direction).");
    prm.leave_subsection();
  }


  template <int dim>
  void
  BoxGeometry<dim>::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Geometry");
    axisymmetric = prm.get("Coordinate system") == "axisymmetric";
    check_input(!axisymmetric || dim == 2,
                "Geometry/Coordinate system",
                "'axisymmetric' is a 2D (r-z) choice; this run has "
                "Dimension = " +
                  std::to_string(dim));
    global_refinements = prm.get_integer("Global refinements");
    local_refinements  = prm.get_integer("Local refinements");
    // Measured: in 1D, deal.II 9.4's MatrixFree loses mass at faces between
    // cells of different levels (Sod with a locally refined box).
    check_input(dim > 1 || local_refinements == 0,
                "Geometry/Local refinements",
                "must be 0 in 1D: deal.II 9.4's MatrixFree gives wrong "
                "fluxes between 1D cells of different refinement levels "
                "(adaptive 1D meshes, Mesh refinement, are kept flat "
                "instead)");
    {
      const auto corners =
        dealii::Utilities::split_string_list(prm.get("Local refinement box"),
                                             ';');
      check_input(corners.size() == 2,
                  "Geometry/Local refinement box",
                  "expected 'lower corner; upper corner'");
      const auto a =
        parse_per_direction<dim>(corners[0], "Geometry/Local refinement box");
      const auto b =
        parse_per_direction<dim>(corners[1], "Geometry/Local refinement box");
      for (unsigned int d = 0; d < dim; ++d)
        {
          refinement_lower[d] = a[d];
          refinement_upper[d] = b[d];
        }
    }
    prm.enter_subsection("Box");
    const auto lo = parse_per_direction<dim>(prm.get("Lower corner"),
                                             "Geometry/Box/Lower corner");
    const auto hi = parse_per_direction<dim>(prm.get("Upper corner"),
                                             "Geometry/Box/Upper corner");
    const auto n  = parse_per_direction<dim>(prm.get("Subdivisions"),
                                            "Geometry/Box/Subdivisions");
    parse_boundary_id_regions(prm.get("Boundary id regions"));
    prm.leave_subsection();
    prm.leave_subsection();

    subdivisions.resize(dim);
    for (unsigned int d = 0; d < dim; ++d)
      {
        lower[d] = lo[d];
        upper[d] = hi[d];
        check_input(upper[d] > lower[d],
                    "Geometry/Box/Upper corner",
                    "each coordinate must exceed the lower corner's");
        subdivisions[d] = static_cast<unsigned int>(n[d]);
      }
    check_input(!axisymmetric || lower[0] >= 0.,
                "Geometry/Box/Lower corner",
                "x is the radius with Coordinate system = axisymmetric: the "
                "lower x corner must be >= 0 (0 puts the axis on boundary "
                "0)");
  }


  template <int dim>
  double
  BoxGeometry<dim>::minimum_cell_size() const
  {
    double h = std::numeric_limits<double>::max();
    for (unsigned int d = 0; d < dim; ++d)
      h = std::min(h, (upper[d] - lower[d]) / subdivisions[d]);
    return h / (1 << global_refinements);
  }


  template <int dim>
  std::unique_ptr<dealii::parallel::TriangulationBase<dim>>
  BoxGeometry<dim>::create_coarse_triangulation(
    MPI_Comm                     comm,
    const std::array<bool, dim> &periodic,
    const bool                   adaptive) const
  {
    using namespace dealii;
    // An adaptive mesh is kept 2:1 balanced across vertices, not only
    // faces, so that a cell's neighbourhood spans at most two levels.
    const auto smoothing =
      adaptive ? Triangulation<dim>::limit_level_difference_at_vertices :
                 Triangulation<dim>::none;
    std::unique_ptr<parallel::TriangulationBase<dim>> tria;
    if constexpr (dim == 1)
      tria = std::make_unique<parallel::shared::Triangulation<dim>>(
        comm,
        smoothing,
        false,
        parallel::shared::Triangulation<dim>::partition_zorder);
    else
      tria =
        std::make_unique<parallel::distributed::Triangulation<dim>>(comm,
                                                                    smoothing);

    GridGenerator::subdivided_hyper_rectangle(*tria,
                                              subdivisions,
                                              lower,
                                              upper,
                                              true);

    std::vector<
      GridTools::PeriodicFacePair<typename Triangulation<dim>::cell_iterator>>
      pairs;
    for (unsigned int d = 0; d < dim; ++d)
      if (periodic[d])
        GridTools::collect_periodic_faces(static_cast<Triangulation<dim> &>(
                                            *tria),
                                          2 * d,
                                          2 * d + 1,
                                          d,
                                          pairs);
    if (!pairs.empty())
      tria->add_periodicity(pairs);
    assign_boundary_id_regions(*tria);
    return tria;
  }


  template <int dim>
  std::unique_ptr<dealii::parallel::TriangulationBase<dim>>
  BoxGeometry<dim>::create_triangulation(MPI_Comm                     comm,
                                         const std::array<bool, dim> &periodic,
                                         const bool adaptive) const
  {
    using namespace dealii;
    auto tria = create_coarse_triangulation(comm, periodic, adaptive);
    tria->refine_global(global_refinements);
    for (unsigned int r = 0; r < local_refinements; ++r)
      {
        for (const auto &cell : tria->active_cell_iterators())
          if (cell->is_locally_owned())
            {
              bool inside = true;
              for (unsigned int d = 0; d < dim; ++d)
                inside = inside && cell->center()[d] >= refinement_lower[d] &&
                         cell->center()[d] <= refinement_upper[d];
              if (inside)
                cell->set_refine_flag();
            }
        tria->execute_coarsening_and_refinement();
      }

    // deal.II 9.4's MatrixFree gives wrong face integrals where a periodic
    // face has a finer or coarser periodic neighbour (seen here as lost
    // contact preservation in 2D and 3D): refuse such meshes.
    bool mismatch = false;
    for (const auto &cell : tria->active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int f : cell->face_indices())
          if (cell->has_periodic_neighbor(f) &&
              (cell->periodic_neighbor_is_coarser(f) ||
               cell->periodic_neighbor(f)->has_children()))
            mismatch = true;
    check_input(Utilities::MPI::max(mismatch ? 1 : 0,
                                    tria->get_communicator()) == 0,
                "Geometry/Local refinement box",
                "the refined region reaches a periodic boundary, which would "
                "put hanging faces on it; these are not supported (keep the "
                "box at least one coarse cell away from periodic boundaries)");
    return tria;
  }

  template <int dim>
  void
  BoxGeometry<dim>::parse_boundary_id_regions(const std::string &text)
  {
    boundary_id_regions.clear();
    for (const std::string &item :
         dealii::Utilities::split_string_list(text, ';'))
      {
        const auto colon = item.find(':');
        check_input(colon != std::string::npos,
                    region_entry,
                    "expected 'id: expression; id: expression', got '" + item +
                      "'");
        const std::string id_text =
          dealii::Utilities::trim(item.substr(0, colon));
        const std::string expression =
          dealii::Utilities::trim(item.substr(colon + 1));
        check_input(!id_text.empty() &&
                      id_text.find_first_not_of("0123456789") ==
                        std::string::npos &&
                      id_text.size() < 4,
                    region_entry,
                    "'" + id_text + "' is not a boundary id (6 to 254)");
        const unsigned int id = std::stoi(id_text);
        check_input(id >= 6 && id <= 254,
                    region_entry,
                    "boundary id " + id_text +
                      " is outside 6 to 254 (0 to 5 are the box faces)");
        check_input(boundary_id_regions.count(id) == 0,
                    region_entry,
                    "boundary id " + id_text + " is given twice");
        // Parse once now, so that a bad expression fails before any output.
        region_test<dim>(expression);
        boundary_id_regions[id] = expression;
      }
  }


  template <int dim>
  std::vector<unsigned int>
  BoxGeometry<dim>::boundary_ids() const
  {
    std::vector<unsigned int> ids;
    for (unsigned int id = 0; id < 2 * dim; ++id)
      ids.push_back(id);
    for (const auto &region : boundary_id_regions)
      ids.push_back(region.first);
    return ids;
  }


  template <int dim>
  void
  BoxGeometry<dim>::assign_boundary_id_regions(
    dealii::Triangulation<dim> &tria) const
  {
    // On the coarse mesh (replicated on every rank, p4est rebuilds finer
    // cells from it), so that every refinement inherits the ids.
    for (const auto &[id, expression] : boundary_id_regions)
      {
        const auto test = region_test<dim>(expression);
        for (const auto &cell : tria.cell_iterators_on_level(0))
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                !cell->has_periodic_neighbor(f) &&
                test->value(cell->face(f)->center()) != 0.)
              cell->face(f)->set_boundary_id(id);
      }
  }

  template class BoxGeometry<1>;
  template class BoxGeometry<2>;
  template class BoxGeometry<3>;
} // namespace regolith::mesh
