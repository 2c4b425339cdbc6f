// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>

#include <regolith/base/exceptions.h>
#include <regolith/sources/energy_deposition.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

namespace regolith::sources
{
  namespace
  {
    constexpr double joule_per_kiloton = 4.184e12;

    /// Mass attenuation lengths of the presets, kg/m^2 (10 x g/cm^2).
    /// 14 MeV neutrons: first-collision mass length ~20 g/cm^2 in SiO2;
    /// 1 keV X-rays: mu/rho ~ 3e3 cm^2/g in SiO2 (PHYSICS_NOTES section 6).
    double
    preset_length(const std::string &profile, const double custom)
    {
      if (profile == "neutron")
        return 200.;
      if (profile == "x-ray")
        return 10. / 3e3;
      return 10. * custom;
    }

    template <int dim>
    dealii::Point<dim>
    parse_point(const std::string &text, const std::string &entry)
    {
      const std::vector<std::string> words =
        dealii::Utilities::split_string_list(text, ',');
      check_input(words.size() == dim,
                  entry,
                  "give " + std::to_string(dim) +
                    " comma-separated "
                    "coordinates; got '" +
                    text + "'");
      dealii::Point<dim> x;
      for (unsigned int d = 0; d < dim; ++d)
        x[d] = dealii::Utilities::string_to_double(words[d]);
      return x;
    }

    template <int dim>
    std::string
    format_point(const dealii::Point<dim> &x)
    {
      std::ostringstream s;
      s << "(";
      for (unsigned int d = 0; d < dim; ++d)
        s << (d ? ", " : "") << x[d];
      s << ")";
      return s.str();
    }
  } // namespace


  template <int dim>
  void
  EnergyDeposition<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii;
    prm.enter_subsection("Energy deposition");
    prm.declare_entry("Model",
                      "none",
                      Patterns::Selection("none|point burst"),
                      "none, or a point burst whose energy is deposited at "
                      "t = 0 into the absorbing materials, attenuated "
                      "exponentially in areal mass along the rays "
                      "(doc/standoff.md). 3D, or r-z with the burst on the "
                      "axis.");
    prm.declare_entry("Burst position",
                      "",
                      Patterns::Anything(),
                      "The burst's coordinates (x, y[, z]; in r-z 0, z), m; "
                      "empty: at the Standoff distance from the body's "
                      "surface along the Burst direction.");
    prm.declare_entry("Standoff distance",
                      "0",
                      Patterns::Double(0.),
                      "Distance of the burst from the body's surface along "
                      "the Burst direction from the Body centre, m, > 0 "
                      "(used when Burst position is empty).");
    prm.declare_entry("Burst direction",
                      "1, 0, 0",
                      Patterns::Anything(),
                      "Direction from the Body centre to the burst (dim "
                      "components; in r-z 0, +-1).");
    prm.declare_entry("Body centre",
                      "0, 0, 0",
                      Patterns::Anything(),
                      "A point inside the body (dim components), from "
                      "which the surface is found along the Burst "
                      "direction.");
    prm.declare_entry("Energy",
                      "190",
                      Patterns::Double(0.),
                      "kt (4.184e12 J), > 0: the energy deposited in the "
                      "body, or the device's yield (Energy is).");
    prm.declare_entry("Energy is",
                      "deposited",
                      Patterns::Selection("deposited|device yield"),
                      "deposited: the body receives exactly Energy (the "
                      "paper's 190 kt); device yield: the burst emits "
                      "Coupled fraction x Energy isotropically and the "
                      "body receives what its solid angle and the "
                      "attenuation take.");
    prm.declare_entry("Coupled fraction",
                      "1",
                      Patterns::Double(0., 1.),
                      "Fraction of the yield in the deposited channel "
                      "(X-rays ~0.7-0.8, neutrons ~0.2), in (0, 1]; with "
                      "Energy is = device yield.");
    prm.declare_entry("Profile",
                      "neutron",
                      Patterns::Selection("neutron|x-ray|custom"),
                      "Mass attenuation length: neutron (14 MeV, 20 g/cm^2), "
                      "x-ray (1 keV, 3.3e-4 g/cm^2), or custom (Attenuation "
                      "length).");
    prm.declare_entry("Attenuation length",
                      "20",
                      Patterns::Double(0.),
                      "Mass attenuation length for Profile = custom, g/cm^2, "
                      "> 0: the energy falls by e per this areal mass.");
    prm.declare_entry("Absorbing materials",
                      "",
                      Patterns::Anything(),
                      "Names of the materials that absorb (comma-separated); "
                      "empty: all but the first (the background).");
    prm.declare_entry("Ray step",
                      "0.25",
                      Patterns::Double(0.),
                      "Step along a ray for its areal mass, m, > 0; "
                      "material boundaries within a step are located by "
                      "bisection, features thinner than a step may be "
                      "missed.");
    prm.leave_subsection();
  }


  template <int dim>
  void
  EnergyDeposition<dim>::parse_parameters(
    dealii::ParameterHandler            &prm,
    const problem::MaterialRegions<dim> &material_regions,
    const bool                           rz)
  {
    const std::string section = "Energy deposition/";
    prm.enter_subsection("Energy deposition");
    enable                      = prm.get("Model") == "point burst";
    const std::string position  = prm.get("Burst position");
    const double      standoff  = prm.get_double("Standoff distance");
    const std::string direction = prm.get("Burst direction");
    const std::string centre    = prm.get("Body centre");
    const double      kilotons  = prm.get_double("Energy");
    given_as_deposited          = prm.get("Energy is") == "deposited";
    coupled_fraction            = prm.get_double("Coupled fraction");
    profile                     = prm.get("Profile");
    const double      custom    = prm.get_double("Attenuation length");
    const std::string absorbers = prm.get("Absorbing materials");
    ray_step                    = prm.get_double("Ray step");
    prm.leave_subsection();
    if (!enable)
      return;

    axisymmetric = rz;
    regions      = &material_regions;
    check_input(dim == 3 || (dim == 2 && rz),
                section + "Model",
                "a point burst needs 3D or r-z (Dimension = 2 with "
                "Geometry/Coordinate system = axisymmetric)");
    check_input(material_regions.n_materials() > 0,
                section + "Model",
                "a point burst needs the Multi-material section (the body "
                "and its background)");
    check_input(kilotons > 0., section + "Energy", "must be > 0 kt");
    energy = kilotons * joule_per_kiloton;
    check_input(coupled_fraction > 0. && coupled_fraction <= 1.,
                section + "Coupled fraction",
                "must be in (0, 1]");
    check_input(profile != "custom" || custom > 0.,
                section + "Attenuation length",
                "must be > 0 g/cm^2");
    lambda = preset_length(profile, custom);
    check_input(ray_step > 0., section + "Ray step", "must be > 0 m");

    const auto &names = material_regions.material_list().names;
    absorbing.assign(names.size(), 0);
    if (absorbers.empty())
      std::fill(absorbing.begin() + 1, absorbing.end(), 1);
    else
      for (const auto &name : dealii::Utilities::split_string_list(absorbers))
        {
          const auto it = std::find(names.begin(), names.end(), name);
          check_input(it != names.end(),
                      section + "Absorbing materials",
                      "'" + name +
                        "' is not the name of a material (Multi-material/"
                        "Material N/Name)");
          absorbing[it - names.begin()] = 1;
        }

    if (!position.empty())
      burst_point = parse_point<dim>(position, section + "Burst position");
    else
      {
        check_input(standoff > 0.,
                    section + "Standoff distance",
                    "must be > 0 m when Burst position is empty");
        const dealii::Point<dim> x0 =
          parse_point<dim>(centre, section + "Body centre");
        dealii::Tensor<1, dim> n =
          parse_point<dim>(direction, section + "Burst direction");
        check_input(n.norm() > 0.,
                    section + "Burst direction",
                    "must not be zero");
        n /= n.norm();
        check_input(absorbing_density(x0) > 0.,
                    section + "Body centre",
                    format_point(x0) +
                      " is not inside an absorbing material: give a point "
                      "inside the body");
        // Out from the centre to the first point outside the absorbing
        // materials, then bisection to the surface.
        double       inside = 0., outside = ray_step;
        unsigned int steps = 0;
        while (absorbing_density(x0 + outside * n) > 0.)
          {
            inside = outside;
            outside += ray_step;
            check_input(++steps < 100000000,
                        section + "Burst direction",
                        "no surface found along it from the Body centre");
          }
        for (unsigned int i = 0; i < 60; ++i)
          {
            const double middle = 0.5 * (inside + outside);
            (absorbing_density(x0 + middle * n) > 0. ? inside : outside) =
              middle;
          }
        burst_point = x0 + (outside + standoff) * n;
      }
    if (rz)
      check_input(std::abs(burst_point[0]) <= 1e-12 * burst_point.norm(),
                  section +
                    (position.empty() ? "Burst direction" : "Burst position"),
                  "in r-z the burst must lie on the axis r = 0; it is at " +
                    format_point(burst_point));
    check_input(absorbing_density(burst_point) == 0.,
                section +
                  (position.empty() ? "Standoff distance" : "Burst position"),
                "the burst at " + format_point(burst_point) +
                  " lies inside an absorbing material");
  }


  template <int dim>
  double
  EnergyDeposition<dim>::absorbing_density(const dealii::Point<dim> &x) const
  {
    const unsigned int m = regions->material_at(x);
    return absorbing[m] ? regions->density(x, m) : 0.;
  }


  template <int dim>
  double
  EnergyDeposition<dim>::areal_mass(const dealii::Point<dim> &x,
                                    const double              limit) const
  {
    // From x back to the burst: deep points stop early.
    const dealii::Tensor<1, dim> d      = burst_point - x;
    const double                 length = d.norm();
    const unsigned int           n =
      std::max(1u, static_cast<unsigned int>(std::ceil(length / ray_step)));
    const auto at = [&](const double s) { return x + s * d; };
    // Mass over [s0, s1] within one material (midpoint density).
    const auto part = [&](const double s0, const double s1, unsigned int m) {
      return absorbing[m] ?
               (s1 - s0) * length * regions->density(at(0.5 * (s0 + s1)), m) :
               0.;
    };
    double       mass = 0.;
    unsigned int m0   = regions->material_at(x);
    for (unsigned int i = 0; i < n && mass <= limit; ++i)
      {
        const double       s0 = double(i) / n, s1 = double(i + 1) / n;
        const unsigned int m1 = regions->material_at(at(s1));
        if (m1 == m0)
          mass += part(s0, s1, m0);
        else
          {
            // One change of material within the step, by bisection.
            double a = s0, b = s1;
            for (unsigned int k = 0;
                 k < 60 && (b - a) * length > 1e-9 * ray_step;
                 ++k)
              {
                const double c                              = 0.5 * (a + b);
                (regions->material_at(at(c)) == m0 ? a : b) = c;
              }
            mass += part(s0, a, m0) + part(a, s1, m1);
          }
        m0 = m1;
      }
    return mass;
  }


  template <int dim>
  double
  EnergyDeposition<dim>::transmission(const dealii::Point<dim> &x) const
  {
    return std::exp(-areal_mass(x, 50. * lambda) / lambda);
  }


  template <int dim>
  template <typename Cell>
  double
  EnergyDeposition<dim>::face_flux(const Cell                     &cell,
                                   const unsigned int              f,
                                   std::map<unsigned int, double> &cache) const
  {
    if constexpr (dim == 1)
      {
        (void)cell, (void)f, (void)cache;
        return 0.; // parse_parameters() refuses 1D
      }
    else
      {
        using namespace dealii;
        const auto face = cell->face(f);
        // The face as a bilinear map of (s, t) in [0, 1]^(dim-1).
        std::array<Point<dim>, 4> v;
        for (unsigned int i = 0; i < face->n_vertices(); ++i)
          v[i] = face->vertex(i);
        const Point<dim> centre = cell->center();
        const auto       map    = [&](const double s, const double t) {
          if constexpr (dim == 2)
            {
              (void)t;
              return Point<dim>(v[0] + s * (v[1] - v[0]));
            }
          else
            return Point<dim>((1 - s) * (1 - t) * v[0] + s * (1 - t) * v[1] +
                              (1 - s) * t * v[2] + s * t * v[3]);
        };
        // Area vector (outward) per unit (s, t), with 2 pi r in r-z.
        const auto area = [&](const double s, const double t) {
          Tensor<1, dim> a;
          if constexpr (dim == 2)
            {
              const Tensor<1, dim> tangent = v[1] - v[0];
              a[0] = tangent[1], a[1] = -tangent[0];
              a *= 2. * numbers::PI * map(s, t)[0];
            }
          else
            {
              const Tensor<1, dim> ds =
                (1 - t) * (v[1] - v[0]) + t * (v[3] - v[2]);
              const Tensor<1, dim> dt =
                (1 - s) * (v[2] - v[0]) + s * (v[3] - v[1]);
              a = cross_product_3d(ds, dt);
            }
          return a;
        };
        // Outward from the cell: the sign of the cached face integral.
        const Tensor<1, dim> out  = map(0.5, 0.5) - centre;
        const double         sign = area(0.5, 0.5) * out >= 0. ? 1. : -1.;
        if (const auto known = cache.find(face->index()); known != cache.end())
          return sign * known->second;
        // -T (r_hat . dA) / (4 pi r^2) at (s, t).
        const auto integrand = [&](const double s, const double t) {
          const Point<dim>     x        = map(s, t);
          const Tensor<1, dim> r        = x - burst_point;
          const double         distance = r.norm();
          const double         geometric =
            -(r * area(s, t)) /
            (4. * numbers::PI * distance * distance * distance);
          const double transmitted = transmission(x);
          return std::make_pair(geometric * transmitted, transmitted);
        };
        // Two-point Gauss per direction on a sub-face, with the range of T
        // over its Gauss points and corners: a sub-face is halved where T
        // varies by more than 0.05 over it (T jumps at the body's surface
        // and at the edges of shadows, which the Gauss points alone may
        // miss) or where its children disagree with it.
        struct Estimate
        {
          double value, t_min, t_max;
        };
        const double g0 = 0.5 - 0.5 / std::sqrt(3.),
                     g1 = 0.5 + 0.5 / std::sqrt(3.);
        const auto rule = [&](const double s0,
                              const double s1,
                              const double t0,
                              const double t1) {
          Estimate   e{0., 1., 0.};
          const auto sample = [&](const double s, const double t) {
            const auto [value, transmitted] = integrand(s, t);
            e.t_min                         = std::min(e.t_min, transmitted);
            e.t_max                         = std::max(e.t_max, transmitted);
            return value;
          };
          for (const double gs : {g0, g1})
            {
              const double s = s0 + gs * (s1 - s0);
              if constexpr (dim == 2)
                e.value += 0.5 * sample(s, 0.);
              else
                for (const double gt : {g0, g1})
                  e.value += 0.25 * sample(s, t0 + gt * (t1 - t0));
            }
          for (const double s : {s0, s1})
            for (const double t : {t0, t1})
              {
                sample(s, t);
                if (dim == 2)
                  break;
              }
          e.value *= (s1 - s0) * (dim == 3 ? (t1 - t0) : 1.);
          return e;
        };
        const unsigned int max_level = dim == 2 ? 40 : 6;
        // The face's flux scale with T = 1 sets the tolerance.
        double scale = 0.;
        for (const double s : {0.25, 0.75})
          for (const double t : {0.25, 0.75})
            {
              const Tensor<1, dim> r = map(s, t) - burst_point;
              scale += std::abs(r * area(s, t)) /
                       (4. * numbers::PI * std::pow(r.norm(), 3)) / 4.;
            }
        const double tolerance = 1e-9 * scale;
        std::function<
          double(double, double, double, double, const Estimate &, unsigned)>
          adapt = [&](const double    s0,
                      const double    s1,
                      const double    t0,
                      const double    t1,
                      const Estimate &whole,
                      const unsigned  level) -> double {
          const double sm = 0.5 * (s0 + s1), tm = 0.5 * (t0 + t1);
          std::vector<std::array<double, 4>> children;
          if constexpr (dim == 2)
            children = {{{s0, sm, 0., 1.}}, {{sm, s1, 0., 1.}}};
          else
            children = {{{s0, sm, t0, tm}},
                        {{sm, s1, t0, tm}},
                        {{s0, sm, tm, t1}},
                        {{sm, s1, tm, t1}}};
          std::vector<Estimate> parts;
          double                sum = 0.;
          for (const auto &c : children)
            sum += parts.emplace_back(rule(c[0], c[1], c[2], c[3])).value;
          const double area_share = (s1 - s0) * (dim == 3 ? (t1 - t0) : 1.);
          if (level >= max_level ||
              (std::abs(sum - whole.value) <= tolerance * area_share &&
               whole.t_max - whole.t_min <= 0.05))
            return sum;
          double refined = 0.;
          for (unsigned int i = 0; i < children.size(); ++i)
            refined += adapt(children[i][0],
                             children[i][1],
                             children[i][2],
                             children[i][3],
                             parts[i],
                             level + 1);
          return refined;
        };
        // Start from a 4^(dim-1) split so that a thin feature is not missed
        // by the first comparison.
        double       flux = 0.;
        const double n0   = 4.;
        for (unsigned int i = 0; i < n0; ++i)
          for (unsigned int j = 0; j < (dim == 3 ? n0 : 1); ++j)
            {
              const double s0 = i / n0, s1 = (i + 1) / n0;
              const double t0 = dim == 3 ? j / n0 : 0.,
                           t1 = dim == 3 ? (j + 1) / n0 : 1.;
              flux += adapt(s0, s1, t0, t1, rule(s0, s1, t0, t1), 1);
            }
        cache.emplace(face->index(), flux);
        flux *= sign;
        return flux;
      }
  }


  template <int dim>
  DepositionReport
  EnergyDeposition<dim>::deposit(const dealii::Mapping<dim>    &mapping,
                                 const dealii::DoFHandler<dim> &dof_handler,
                                 dg::VectorType                &solution) const
  {
    using namespace dealii;
    DepositionReport report;
    if (!enable)
      return report;
    const MPI_Comm     comm   = dof_handler.get_communicator();
    const auto        &fe     = dof_handler.get_fe();
    const auto        &base   = fe.base_element(0);
    const auto         layout = regions->layout();
    const unsigned int n      = regions->n_materials();
    const double floor = 10. * regions->material_list().minimum_volume_fraction;

    // Gauss values <-> nodal values, and Gauss values -> Gauss-Lobatto
    // check points (problem::MaterialRegions::interpolate()).
    const QGauss<dim>        gauss(base.degree + 1);
    const QGaussLobatto<dim> lobatto(base.degree + 2);
    const unsigned int       n_q  = gauss.size();
    const double             n_1d = base.degree + 1;
    FullMatrix<double>       shape(n_q, n_q), to_nodes(n_q, n_q);
    for (unsigned int q = 0; q < n_q; ++q)
      for (unsigned int j = 0; j < n_q; ++j)
        shape(q, j) = base.shape_value(j, gauss.point(q));
    to_nodes.invert(shape);
    FullMatrix<double> lobatto_shape(lobatto.size(), n_q),
      to_check(lobatto.size(), n_q);
    for (unsigned int p = 0; p < lobatto.size(); ++p)
      for (unsigned int j = 0; j < n_q; ++j)
        lobatto_shape(p, j) = base.shape_value(j, lobatto.point(p));
    lobatto_shape.mmult(to_check, to_nodes);

    FEValues<dim>                        values(mapping,
                         fe,
                         gauss,
                         update_quadrature_points | update_JxW_values);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    const auto                           nodal = [&](const unsigned int c) {
      std::vector<unsigned int> list;
      for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
        if (fe.system_to_component_index(i).first == c)
          list.push_back(i);
      return list; // ordered by node
    };

    // Pass 1: each cell's energy per unit emitted energy (face fluxes).
    // The face integrals in their own orientation, for the cell on the
    // other side (face index, value).
    std::map<unsigned int, double> face_cache;
    std::vector<double>            cell_share(
      dof_handler.get_triangulation().n_active_cells(),
      0.);
    double absorbed = 0., clipped = 0.;
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        cell->get_dof_indices(dofs);
        bool holds_absorber = false;
        for (unsigned int m = 0; m < n && !holds_absorber; ++m)
          if (absorbing[m])
            for (const unsigned int i : nodal(layout.volume_fraction(m)))
              holds_absorber |= solution(dofs[i]) > floor;
        if (!holds_absorber || cell->point_inside(burst_point))
          continue;
        double share = 0.;
        for (const unsigned int f : cell->face_indices())
          share += face_flux(cell, f, face_cache);
        if (share <= 0.)
          {
            clipped -= share;
            continue;
          }
        cell_share[cell->active_cell_index()] = share;
        absorbed += share;
      }
    absorbed = Utilities::MPI::sum(absorbed, comm);
    clipped  = Utilities::MPI::sum(clipped, comm);
    check_input(absorbed > 0.,
                "Energy deposition/Burst position",
                "no energy reaches an absorbing material from the burst at " +
                  format_point(burst_point));
    const double emitted =
      given_as_deposited ? energy / absorbed : coupled_fraction * energy;

    // Pass 2: the cell's energy shaped by q at its Gauss points.
    const unsigned int  i_energy = dim + 1;
    std::vector<double> q_values(n_q), weights(n_q), check(lobatto.size()),
      absorber(n_q);
    std::vector<std::vector<double>> partial(n, std::vector<double>(n_q));
    double       deposited = 0., min_cell = std::numeric_limits<double>::max();
    double       densest = 0.;
    unsigned int n_cells = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned() ||
            cell_share[cell->active_cell_index()] == 0.)
          continue;
        const double cell_energy =
          emitted * cell_share[cell->active_cell_index()];
        values.reinit(cell);
        cell->get_dof_indices(dofs);
        // The absorbing materials' partial densities at the Gauss points:
        // the energy goes to their mass, so that a point where an absorber
        // is only a trace (a cell cut by the surface) takes no more than
        // its share.
        for (unsigned int m = 0; m < n; ++m)
          {
            const auto list = nodal(layout.partial_density(m));
            for (unsigned int q = 0; q < n_q; ++q)
              {
                double v = 0.;
                for (unsigned int j = 0; j < n_q; ++j)
                  v += shape(q, j) * solution(dofs[list[j]]);
                partial[m][q] = absorbing[m] ? std::max(v, 0.) : 0.;
              }
          }
        double total = 0., mass = 0., cell_density = 0.;
        std::fill(absorber.begin(), absorber.end(), 0.);
        for (unsigned int q = 0; q < n_q; ++q)
          {
            const Point<dim> &x = values.quadrature_point(q);
            weights[q] =
              values.JxW(q) * (axisymmetric ? 2. * numbers::PI * x[0] : 1.);
            const double rho = absorbing_density(x);
            densest          = std::max(densest, rho);
            cell_density     = std::max(cell_density, rho);
            for (unsigned int m = 0; m < n; ++m)
              absorber[q] += partial[m][q];
            q_values[q] =
              absorber[q] * transmission(x) / (x - burst_point).norm_square();
            total += weights[q] * q_values[q];
            mass += weights[q] * absorber[q];
          }
        if (!(mass > 0.))
          continue; // (then report.deposited falls short and says so)
        // A layer thinner than the Gauss points' spacing is not resolved
        // by the cell's polynomial: its energy is spread uniformly over the
        // absorbing mass (a steep in-cell profile of an unresolved layer
        // only makes the first steps fragile).
        const double spacing = cell->minimum_vertex_distance() / n_1d;
        const bool   resolved =
          total > 0. && std::isfinite(total) && lambda / cell_density > spacing;
        for (unsigned int q = 0; q < n_q; ++q)
          q_values[q] = resolved ? q_values[q] * cell_energy / total :
                                   absorber[q] * cell_energy / mass;
        double volume = 0.;
        for (unsigned int q = 0; q < n_q; ++q)
          volume += weights[q];
        const double mean = cell_energy / volume;
        // Non-negative at the Gauss-Lobatto points (Zhang & Shu 2010 form).
        double lowest = 0.;
        for (unsigned int p = 0; p < lobatto.size(); ++p)
          {
            double v = 0.;
            for (unsigned int q = 0; q < n_q; ++q)
              v += to_check(p, q) * q_values[q];
            lowest = std::min(lowest, v);
          }
        if (lowest < 0.)
          {
            const double theta = mean / (mean - lowest);
            for (auto &v : q_values)
              v = mean + theta * (v - mean);
          }
        const auto add = [&](const unsigned int         component,
                             const std::vector<double> &point_values) {
          const auto list = nodal(component);
          for (unsigned int j = 0; j < n_q; ++j)
            {
              double v = 0.;
              for (unsigned int q = 0; q < n_q; ++q)
                v += to_nodes(j, q) * point_values[q];
              solution(dofs[list[j]]) += v;
            }
        };
        add(i_energy, q_values);
        std::vector<double> share(n_q);
        for (unsigned int m = 0; m < n; ++m)
          if (absorbing[m])
            {
              for (unsigned int q = 0; q < n_q; ++q)
                {
                  double sum = 0.;
                  for (unsigned int a = 0; a < n; ++a)
                    sum += partial[a][q];
                  share[q] =
                    q_values[q] * (sum > 0. ? partial[m][q] / sum : 0.);
                }
              add(layout.partial_energy(m), share);
            }
        deposited += cell_energy;
        min_cell = std::min(min_cell, cell->minimum_vertex_distance());
        ++n_cells;
      }
    solution.update_ghost_values();
    report.deposited = Utilities::MPI::sum(deposited, comm);
    report.emitted   = emitted;
    report.clipped   = emitted * clipped;
    report.n_cells   = Utilities::MPI::sum(n_cells, comm);
    report.min_cell  = Utilities::MPI::min(min_cell, comm);
    densest          = Utilities::MPI::max(densest, comm);
    report.efold_depth =
      densest > 0. ? lambda / densest : std::numeric_limits<double>::max();
    return report;
  }


  template <int dim>
  std::string
  EnergyDeposition<dim>::describe(const DepositionReport &report) const
  {
    std::ostringstream s;
    s.precision(4);
    s << "Energy deposition: " << report.deposited << " J ("
      << report.deposited / joule_per_kiloton << " kt) into " << report.n_cells
      << " cells from the burst at " << format_point(burst_point)
      << "; the burst emits " << report.emitted << " J in the channel, the "
      << "body absorbs " << report.deposited / report.emitted
      << " of it. Attenuation: " << lambda / 10. << " g/cm^2 (" << profile
      << ")";
    if (report.clipped > 0.)
      s << "; " << report.clipped << " J of negative cell energies set to 0";
    if (report.efold_depth < report.min_cell)
      s << ". The e-fold depth " << report.efold_depth
        << " m is below the smallest lit cell (" << report.min_cell
        << " m): the heated layer is unresolved (the cells' energies are "
           "exact, their profiles are not)";
    s << ".";
    return s.str();
  }

  template class EnergyDeposition<1>;
  template class EnergyDeposition<2>;
  template class EnergyDeposition<3>;
} // namespace regolith::sources
