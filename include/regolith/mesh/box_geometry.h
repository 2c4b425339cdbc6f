// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <deal.II/distributed/tria_base.h>

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace regolith::mesh
{
  /**
   * An axis-aligned box [lower, upper] with per-direction subdivisions and
   * global refinements. Boundary ids: 2d on the lower and 2d + 1 on the
   * upper face of direction d (x-: 0, x+: 1, y-: 2, y+: 3, z-: 4, z+: 5).
   * Optionally, cells in a box are refined further, which leaves hanging
   * faces (2:1 balanced by p4est).
   */
  template <int dim>
  class BoxGeometry
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// Reads subsection "Geometry" (the caller stands at the top level).
    void
    parse_parameters(dealii::ParameterHandler &prm);

    /**
     * A p4est triangulation in 2D/3D, a shared one in 1D (p4est has no 1D),
     * with the given directions periodic. If @p adaptive, the mesh is kept
     * 2:1 balanced across vertices in later refinements (mesh smoothing
     * limit_level_difference_at_vertices, which p4est enforces by its
     * corner balance).
     */
    std::unique_ptr<dealii::parallel::TriangulationBase<dim>>
    create_triangulation(MPI_Comm                     comm,
                         const std::array<bool, dim> &periodic,
                         bool                         adaptive = false) const;

    /**
     * The coarse mesh alone (subdivisions and periodicity, no refinement):
     * what a saved refinement (a checkpoint) is loaded onto.
     */
    std::unique_ptr<dealii::parallel::TriangulationBase<dim>>
    create_coarse_triangulation(MPI_Comm                     comm,
                                const std::array<bool, dim> &periodic,
                                bool adaptive = false) const;

    dealii::Point<dim>        lower, upper;
    std::vector<unsigned int> subdivisions;
    unsigned int              global_refinements = 0;
    /// Geometry/Coordinate system = axisymmetric (2D): x is the radius.
    bool               axisymmetric      = false;
    unsigned int       local_refinements = 0;
    dealii::Point<dim> refinement_lower, refinement_upper;

    /// Smallest cell size of the uniform mesh.
    double
    minimum_cell_size() const;

    /**
     * Boundary id regions ("Geometry/Box/Boundary id regions"): boundary
     * faces of the coarse mesh whose centre satisfies the expression (a
     * non-zero value of a muparser expression of x, y, z) get the id (the
     * larger id where regions overlap); refined faces inherit it. Ids are 6 to
     * 254.
     */
    std::map<unsigned int, std::string> boundary_id_regions;

    /// The ids in use: 0 to 2 dim - 1 and those of the regions.
    std::vector<unsigned int>
    boundary_ids() const;

  private:
    /// Reads and checks "Boundary id regions" (standing in "Box").
    void
    parse_boundary_id_regions(const std::string &text);

    /// Gives the coarse boundary faces in the regions their ids.
    void
    assign_boundary_id_regions(dealii::Triangulation<dim> &tria) const;
  };
} // namespace regolith::mesh
