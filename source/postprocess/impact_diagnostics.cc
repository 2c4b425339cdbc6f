// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/vector.h>

#include <regolith/base/exceptions.h>
#include <regolith/postprocess/derived_quantities.h>
#include <regolith/postprocess/impact_diagnostics.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace regolith::postprocess
{
  namespace
  {
    /**
     * The target's volume fraction averaged over square (r, depth) bins
     * below the surface, and the crater found in them: the bins with
     * fraction < 1/2 connected (through their edges) to the axis bin at
     * the surface, the cavity the impactor opened. Cavities elsewhere
     * (a gas pocket, mixing at the free surface far out) are not the
     * crater. Each Gauss point stands for a sub-box of its cell and adds
     * its fraction to the bins the sub-box overlaps, weighted by the
     * overlap, so that the bins see the solution at the points' resolution.
     */
    class CraterBins
    {
    public:
      CraterBins(double size, const double r_max, const double depth_max)
      {
        // At most 4e6 bins: a bin size far below the mesh's is coarsened.
        const double limit = 4e6;
        if (r_max * depth_max / (size * size) > limit)
          size = std::sqrt(r_max * depth_max / limit);
        h   = size;
        n_r = std::max(1, static_cast<int>(std::ceil(r_max / h - 1e-9)));
        n_d = std::max(1, static_cast<int>(std::ceil(depth_max / h - 1e-9)));
        sums.assign(2 * n_r * n_d, 0.);
      }

      /// Adds @p fraction over [r0, r1] x [d0, d1] (0 <= r0 < r1).
      void
      add(const double r0,
          const double r1,
          const double d0,
          const double d1,
          const double fraction)
      {
        const auto range = [this](const double a, const double b, int n) {
          const auto bin = [&](const double y) {
            return static_cast<int>(std::clamp(std::floor(y / h), 0., n - 1.));
          };
          return std::make_pair(bin(a), bin(b));
        };
        const auto [i0, i1] = range(r0, r1, n_r);
        const auto [j0, j1] = range(std::max(d0, 0.), d1, n_d);
        for (int j = j0; j <= j1; ++j)
          for (int i = i0; i <= i1; ++i)
            {
              const double overlap =
                std::max(0., std::min(r1, (i + 1) * h) - std::max(r0, i * h)) *
                std::max(0., std::min(d1, (j + 1) * h) - std::max(d0, j * h));
              sums[2 * (j * n_r + i)] += overlap * fraction;
              sums[2 * (j * n_r + i) + 1] += overlap;
            }
      }

      void
      sum(const MPI_Comm comm)
      {
        dealii::Utilities::MPI::sum(dealii::ArrayView<const double>(sums),
                                    comm,
                                    dealii::ArrayView<double>(sums));
      }

      /**
       * The crater's depth and radius. The crater is the set of cavity bins
       * connected to the cavity bins of the axis column (mixed bins of the
       * impactor's smeared channel or a lid at the surface do not hide the
       * cavity below them; a cavity away from the axis is not crater). Its
       * depth: the deepest crater bin of the axis column, its radius: the
       * outermost crater bin of any row; each from the bin's index plus
       * the cavity shares (1 - fraction) of that bin and of the next one
       * outward (a volume-of-fluid estimate within a bin).
       */
      std::pair<double, double>
      crater() const
      {
        std::vector<char> in(n_r * n_d, 0);
        std::vector<int>  front;
        int               bottom = -1;
        for (int j = 0; j < n_d; ++j)
          if (cavity(0, j))
            {
              in[j * n_r] = 1;
              front.push_back(j * n_r);
              bottom = j;
            }
        if (bottom < 0)
          return {0., 0.};
        while (!front.empty())
          {
            const int k = front.back();
            front.pop_back();
            const int i = k % n_r, j = k / n_r;
            const int neighbours[4][2] = {{i - 1, j},
                                          {i + 1, j},
                                          {i, j - 1},
                                          {i, j + 1}};
            for (const auto &[a, b] : neighbours)
              if (a >= 0 && a < n_r && b >= 0 && b < n_d && !in[b * n_r + a] &&
                  cavity(a, b))
                {
                  in[b * n_r + a] = 1;
                  front.push_back(b * n_r + a);
                }
          }
        // The bin's index, its cavity share and the next one's if outside.
        const auto extent =
          [this, &in](const int last, const int n, const auto &index) {
            double e = last + 1. - fraction_at(index(last));
            if (last + 1 < n && !in[index(last + 1)])
              e += 1. - fraction_at(index(last + 1));
            return e * h;
          };
        const double depth =
          extent(bottom, n_d, [this](const int j) { return j * n_r; });
        double radius = 0.;
        for (int j = 0; j < n_d; ++j)
          for (int i = n_r - 1; i >= 0; --i)
            if (in[j * n_r + i])
              {
                radius =
                  std::max(radius, extent(i, n_r, [this, j](const int a) {
                             return j * n_r + a;
                           }));
                break;
              }
        return {depth, radius};
      }

    private:
      /// The fraction of bin @p k (j n_r + i); a bin the mesh does not
      /// cover is solid ground.
      double
      fraction_at(const int k) const
      {
        const double w = sums[2 * k + 1];
        return w > 0. ? sums[2 * k] / w : 1.;
      }

      double
      fraction(const int i, const int j) const
      {
        return fraction_at(j * n_r + i);
      }

      bool
      cavity(const int i, const int j) const
      {
        return fraction(i, j) < 0.5;
      }

      double              h   = 1.;
      int                 n_r = 1, n_d = 1;
      std::vector<double> sums; // per bin: sum of overlap * fraction, overlap
    };
  } // namespace


  template <int dim>
  void
  ImpactDiagnostics<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii;
    prm.enter_subsection("Impact diagnostics");
    prm.declare_entry("Target",
                      "",
                      Patterns::Anything(),
                      "Name of the target material (a Multi-material/"
                      "Material N/Name); empty: no impact diagnostics. "
                      "Adds compaction front, crater, target momentum, beta "
                      "escaping mass and shock pressure columns to "
                      "statistics.csv "
                      "(doc/impact.md).");
    prm.declare_entry("Surface height",
                      "0",
                      Patterns::Double(),
                      "z0 (the last coordinate) of the target's original "
                      "surface, m; the impact runs along -z.");
    prm.declare_entry("Compaction threshold",
                      "0.01",
                      Patterns::Double(0., 1.),
                      "Loss of porosity phi0 - phi that counts as "
                      "compacted, in (0, 1).");
    prm.declare_entry("Escape speed",
                      "0.2",
                      Patterns::Double(0.),
                      "Speed above which target material above the surface "
                      "moving up counts as escaping, m/s, >= 0 (Bennu: about "
                      "0.2).");
    prm.declare_entry("Axis band",
                      "0.25",
                      Patterns::Double(0.),
                      "Half width around the axis x = 0 within which the "
                      "shock pressure is measured, m, > 0; the crater's "
                      "depth is measured in the bin column at the axis.");
    prm.declare_entry("Crater bin size",
                      "0.25",
                      Patterns::Double(0.),
                      "Size of the (r, depth) bins below the surface in "
                      "which the crater (the cavity connected to the impact "
                      "point) is found, m, > 0; about the finest cell.");
    prm.declare_entry("Target boundaries",
                      "",
                      Patterns::List(Patterns::Integer(0)),
                      "Boundary ids through which the target's momentum "
                      "leaves the domain (the open sides below the surface, "
                      "the bottom): the -z momentum carried out there, less "
                      "the far field's pressure force, is the target's too "
                      "(columns target_momentum_out, beta_total).");
    prm.declare_entry("Ejecta boundaries",
                      "",
                      Patterns::List(Patterns::Integer(0)),
                      "Boundary ids above the surface through which ejecta "
                      "leave (the top): the +z momentum carried out there "
                      "counts as escaping ejecta (columns "
                      "ejecta_momentum_out, beta_ejecta_total).");
    prm.leave_subsection();
  }


  template <int dim>
  void
  ImpactDiagnostics<dim>::parse_parameters(
    dealii::ParameterHandler                   &prm,
    const physics::MaterialList                &list,
    std::shared_ptr<const eos::EquationOfState> equation_of_state,
    const bool                                  rz)
  {
    prm.enter_subsection("Impact diagnostics");
    target         = prm.get("Target");
    surface        = prm.get_double("Surface height");
    threshold      = prm.get_double("Compaction threshold");
    escape_speed   = prm.get_double("Escape speed");
    band           = prm.get_double("Axis band");
    bin_size       = prm.get_double("Crater bin size");
    const auto ids = [&](const std::string &name) {
      std::vector<dealii::types::boundary_id> list;
      for (const auto &word :
           dealii::Utilities::split_string_list(prm.get(name)))
        list.push_back(dealii::Utilities::string_to_int(word));
      return list;
    };
    target_boundaries = ids("Target boundaries");
    ejecta_boundaries = ids("Ejecta boundaries");
    prm.leave_subsection();
    enable       = !target.empty();
    axisymmetric = rz;
    if (!enable)
      return;
    const auto it = std::find(list.names.begin(), list.names.end(), target);
    check_input(it != list.names.end(),
                "Impact diagnostics/Target",
                "'" + target +
                  "' is not the name of a material (Multi-material/"
                  "Material N/Name)");
    check_input(threshold > 0. && threshold < 1.,
                "Impact diagnostics/Compaction threshold",
                "must be in (0, 1)");
    check_input(band > 0., "Impact diagnostics/Axis band", "must be > 0");
    check_input(bin_size > 0.,
                "Impact diagnostics/Crater bin size",
                "must be > 0");
    materials = std::make_shared<physics::MaterialList>(list);
    eos       = equation_of_state;
  }


  template <int dim>
  std::vector<std::string>
  ImpactDiagnostics<dim>::column_names() const
  {
    if (!enable)
      return {};
    return {"compaction_front_depth",
            "compaction_front_radius",
            "crater_depth",
            "crater_radius",
            "target_momentum",
            "beta",
            "escaping_mass",
            "ejecta_momentum",
            "beta_ejecta",
            "shock_pressure",
            "shock_depth",
            "target_momentum_out",
            "ejecta_momentum_out",
            "beta_total",
            "beta_ejecta_total"};
  }


  template <int dim>
  void
  ImpactDiagnostics<dim>::check_boundaries(
    const std::vector<dealii::types::boundary_id> &mesh_ids) const
  {
    if (!enable)
      return;
    std::string known;
    for (const auto id : mesh_ids)
      known += (known.empty() ? "" : ", ") + std::to_string(id);
    for (const auto *list : {&target_boundaries, &ejecta_boundaries})
      for (const auto id : *list)
        check_input(std::find(mesh_ids.begin(), mesh_ids.end(), id) !=
                      mesh_ids.end(),
                    std::string("Impact diagnostics/") +
                      (list == &target_boundaries ? "Target boundaries" :
                                                    "Ejecta boundaries"),
                    std::to_string(id) + " is not a boundary id of the mesh (" +
                      known + ")");
  }


  namespace
  {
    /// Adds the sub-box of @p box around the Gauss point @p x (its
    /// sub-interval per direction) to @p bins: in 2D (r, z) directly, in
    /// 3D where the sub-box meets the plane y = 0, with r = |x| (a sub-box
    /// across x = 0 folds onto r >= 0), in 1D as one column.
    template <int dim, typename SubInterval>
    void
    add_to_bins(CraterBins                     &bins,
                const dealii::BoundingBox<dim> &box,
                const dealii::Point<dim>       &x,
                const double                    fraction,
                const double                    surface,
                const SubInterval              &sub_interval)
    {
      const auto &[lower, upper] = box.get_boundary_points();
      const auto [z0, z1] =
        sub_interval(lower[dim - 1], upper[dim - 1], x[dim - 1]);
      if (dim == 3)
        {
          const auto [y0, y1] = sub_interval(lower[1], upper[1], x[1]);
          if (y0 > 0. || y1 < 0.)
            return;
        }
      const auto deposit = [&](const double r0, const double r1) {
        bins.add(r0, r1, surface - z1, surface - z0, fraction);
      };
      if (dim == 1)
        deposit(0., std::numeric_limits<double>::max());
      else
        {
          const auto [x0, x1] = sub_interval(lower[0], upper[0], x[0]);
          if (x0 >= 0.)
            deposit(x0, x1);
          else if (x1 <= 0.)
            deposit(-x1, -x0);
          else
            {
              deposit(0., -x0);
              deposit(0., x1);
            }
        }
    }
  } // namespace


  template <int dim>
  std::vector<double>
  ImpactDiagnostics<dim>::compute(
    const dealii::Mapping<dim>                    &mapping,
    const dealii::DoFHandler<dim>                 &dof_handler,
    const dg::VectorType                          &solution,
    const double                                   initial_momentum,
    const std::vector<double>                     &boundary_fluxes,
    const std::vector<dealii::types::boundary_id> &boundary_ids) const
  {
    using namespace dealii;
    if (!enable)
      return {};
    const unsigned int m =
      std::find(materials->names.begin(), materials->names.end(), target) -
      materials->names.begin();
    const double phi0 = m < materials->initial_porosities.size() ?
                          materials->initial_porosities[m] :
                          0.;
    // The derived fields by name (the output's DerivedQuantities).
    const DerivedQuantities<dim>   derived(eos, materials);
    const std::vector<std::string> names = derived.get_names();
    const auto                     index = [&](const std::string &name) {
      const auto at = std::find(names.begin(), names.end(), name);
      AssertThrow(at != names.end(), ExcMessage("no field " + name));
      return static_cast<unsigned int>(at - names.begin());
    };
    const unsigned int i_u        = index("velocity");
    const unsigned int i_fraction = index("volume_fraction_" + target);
    const unsigned int i_density  = index("density_" + target);
    const unsigned int i_pressure = index("pressure_" + target);
    const bool         porous     = phi0 > 0.;
    const unsigned int i_porosity =
      porous ? index("porosity_" + target) : numbers::invalid_unsigned_int;

    const QGauss<dim>  quadrature(dof_handler.get_fe().degree + 1);
    FEValues<dim>      values(mapping,
                         dof_handler.get_fe(),
                         quadrature,
                         update_values | update_quadrature_points |
                           update_JxW_values);
    const unsigned int n_q = quadrature.size();
    DataPostprocessorInputs::Vector<dim> inputs;
    inputs.solution_values.assign(n_q,
                                  Vector<double>(
                                    dof_handler.get_fe().n_components()));
    std::vector<Vector<double>> fields(n_q, Vector<double>(names.size()));

    double front_depth = 0., front_radius = 0., momentum = 0., escaping = 0.,
           ejecta = 0.;
    // The target's largest pressure on the axis and its depth.
    double shock_pressure = -std::numeric_limits<double>::max(),
           shock_depth    = 0.;
    // The crater's bins span the mesh below the surface: r = |x| (in 3D
    // in the plane y = 0), depth = z0 - z.
    const MPI_Comm comm      = dof_handler.get_communicator();
    double         extent[2] = {0., 0.};
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto v : cell->vertex_indices())
          {
            const Point<dim> &x = cell->vertex(v);
            extent[0] = std::max(extent[0], dim > 1 ? std::abs(x[0]) : 0.);
            extent[1] = std::max(extent[1], surface - x[dim - 1]);
          }
    Utilities::MPI::max(ArrayView<const double>(extent, 2),
                        comm,
                        ArrayView<double>(extent, 2));
    CraterBins bins(bin_size, dim > 1 ? extent[0] : bin_size, extent[1]);
    // Sub-interval edges of the Gauss points on [0, 1] (cumulative weights).
    const QGauss<1>     gauss(dof_handler.get_fe().degree + 1);
    std::vector<double> edges(1, 0.);
    for (unsigned int i = 0; i < gauss.size(); ++i)
      edges.push_back(edges.back() + gauss.weight(i));
    // The sub-interval of [lower, upper] whose Gauss point holds x.
    const auto sub_interval =
      [&](const double lower, const double upper, const double x) {
        const double s = (x - lower) / (upper - lower);
        unsigned int i = 0;
        while (i + 2 < edges.size() && s > edges[i + 1])
          ++i;
        return std::make_pair(lower + edges[i] * (upper - lower),
                              lower + edges[i + 1] * (upper - lower));
      };
    solution.update_ghost_values();
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          values.reinit(cell);
          values.get_function_values(solution, inputs.solution_values);
          inputs.evaluation_points = values.get_quadrature_points();
          derived.evaluate_vector_field(inputs, fields);
          const BoundingBox<dim> box = cell->bounding_box();
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const Point<dim> &x = values.quadrature_point(q);
              add_to_bins(bins,
                          box,
                          x,
                          fields[q][i_fraction],
                          surface,
                          sub_interval);
              const double r = std::abs(x[0]);
              const double z = x[dim - 1];
              const double weight =
                values.JxW(q) * (axisymmetric ? 2. * numbers::PI * r : 1.);
              const double fraction = fields[q][i_fraction];
              const double partial  = fraction * fields[q][i_density];
              const double u_z      = fields[q][i_u + dim - 1];
              double       speed    = 0.;
              for (unsigned int d = 0; d < dim; ++d)
                speed += fields[q][i_u + d] * fields[q][i_u + d];
              speed = std::sqrt(speed);
              // Escaping ejecta leave the target: the asteroid keeps the
              // momentum of the rest (Holsapple & Housen 2012, Icarus
              // 221:875: beta = 1 + p_ejecta / (m v)).
              if (std::isfinite(partial) && std::isfinite(u_z))
                {
                  if (z > surface && u_z > 0. && speed > escape_speed)
                    {
                      escaping += weight * partial;
                      ejecta += weight * partial * u_z;
                    }
                  else
                    momentum += weight * partial * (-u_z);
                }
              if (fraction > 0.5)
                {
                  const double p = fields[q][i_pressure];
                  if (r < band && z < surface && std::isfinite(p) &&
                      p > shock_pressure)
                    {
                      shock_pressure = p;
                      shock_depth    = surface - z;
                    }
                  if (porous && phi0 - fields[q][i_porosity] > threshold)
                    {
                      front_depth  = std::max(front_depth, surface - z);
                      front_radius = std::max(front_radius, r);
                    }
                }
            }
        }
    bins.sum(comm);
    const auto [crater_depth, crater_radius] = bins.crater();
    double maxima[4] = {front_depth, front_radius, crater_depth, crater_radius};
    double sums[3]   = {momentum, escaping, ejecta};
    Utilities::MPI::max(ArrayView<const double>(maxima, 4),
                        comm,
                        ArrayView<double>(maxima, 4));
    Utilities::MPI::sum(ArrayView<const double>(sums, 3),
                        comm,
                        ArrayView<double>(sums, 3));
    // The depth of the rank that holds the largest pressure.
    const double largest = Utilities::MPI::max(shock_pressure, comm);
    const double depth =
      Utilities::MPI::max(shock_pressure == largest ? shock_depth : -1., comm);
    // What left through the boundaries: the z momentum flux per boundary id
    // (dg::DGOperatorBase::take_boundary_fluxes(), far-field pressure
    // force removed), -z for the target's, +z for the ejecta's.
    double             target_out = 0., ejecta_out = 0.;
    const unsigned int n_components =
      boundary_fluxes.size() / (1 + boundary_ids.size());
    for (unsigned int i = 0; i < boundary_ids.size(); ++i)
      {
        const double flux_z = boundary_fluxes[n_components * (1 + i) + dim];
        const auto   listed = [&](const auto &list) {
          return std::find(list.begin(), list.end(), boundary_ids[i]) !=
                 list.end();
        };
        if (listed(target_boundaries))
          target_out -= flux_z;
        if (listed(ejecta_boundaries))
          ejecta_out += flux_z;
      }
    const auto ratio = [&](const double p) {
      return initial_momentum != 0. ? p / initial_momentum : 0.;
    };
    return {maxima[0],
            maxima[1],
            maxima[2],
            maxima[3],
            sums[0],
            ratio(sums[0]),
            sums[1],
            sums[2],
            1. + ratio(sums[2]),
            std::max(largest, 0.),
            std::max(depth, 0.),
            target_out,
            ejecta_out,
            ratio(sums[0] + target_out),
            1. + ratio(sums[2] + ejecta_out)};
  }

  template class ImpactDiagnostics<1>;
  template class ImpactDiagnostics<2>;
  template class ImpactDiagnostics<3>;
} // namespace regolith::postprocess
