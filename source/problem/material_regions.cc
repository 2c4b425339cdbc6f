// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/numbers.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>

#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/full_matrix.h>

#include <regolith/base/exceptions.h>
#include <regolith/eos/library.h>
#include <regolith/material/material.h>
#include <regolith/mesh/surface_shape.h>
#include <regolith/problem/material_regions.h>

#include <cmath>
#include <sstream>

namespace regolith::problem
{
  namespace
  {
    std::string
    material_section(const unsigned int m)
    {
      return "Material " + std::to_string(m + 1);
    }

    template <int dim>
    std::string
    point_text(const dealii::Point<dim> &x)
    {
      std::ostringstream text;
      text << '(';
      for (unsigned int d = 0; d < dim; ++d)
        text << (d ? ", " : "") << x[d];
      text << ')';
      return text.str();
    }
  } // namespace


  template <int dim>
  void
  MaterialRegions<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii;
    prm.enter_subsection("Multi-material");
    prm.declare_entry(
      "Number of materials",
      "0",
      Patterns::Integer(0, max_materials),
      "0: one material (Material/Equation of state, the Euler system); 1 to "
      "3: the materials of the subsections Material 1..N in the "
      "multi-material system (doc/multimaterial.md; 1 is the Euler system "
      "through the multi-material path, equal to it to round-off).");
    prm.declare_entry("Minimum volume fraction",
                      "1e-8",
                      Patterns::Double(1e-14, 1e-2),
                      "Floor of every volume fraction (the limiter and the "
                      "relaxation keep a_k >= this).");
    prm.declare_entry("Relaxation tolerance",
                      "1e-8",
                      Patterns::Double(1e-14, 1e-2),
                      "Pressure relaxation stops when every |p_k - p*| / "
                      "(rho_k c_k^2) is below this (a relative volume "
                      "change).");
    prm.declare_entry("Relaxation iterations",
                      "50",
                      Patterns::Integer(1, 1000),
                      "Most relaxation iterations per point and step.");
    prm.declare_entry("Dual energy threshold",
                      "1e-3",
                      Patterns::Double(0., 1.),
                      "Where the mixture's internal energy rho E - |rho "
                      "u|^2/(2 rho) is below this fraction of rho E (a fast, "
                      "cold material), the materials' pressures come from "
                      "their own energies and the relaxation does not reset "
                      "them to the mixture's (Bryan et al. 1995); above it a "
                      "material alone takes the mixture's energy.");
    prm.declare_entry(
      "Energy reset",
      "isobaric",
      Patterns::Selection("isobaric|mass"),
      "How the relaxation shares the part of the mixture's internal energy "
      "that the material energies do not hold (numerical dissipation): "
      "isobaric, in proportion to a_k rho_k / (dp_k/de_k), so that every "
      "pressure moves alike (Saurel, Petitpas & Berry 2009); mass, in "
      "proportion to a_k rho_k, every material taking the same specific "
      "energy (for fast, dense materials in a tenuous gas, where the "
      "kinetic energy a dense material loses in a mixed cell would "
      "otherwise heat the gas).");
    prm.declare_entry(
      "Energy above ceiling",
      "removed",
      Patterns::Selection("removed|kept"),
      "What a material's 'Maximum specific internal energy' cuts off: "
      "removed, it leaves the mixture (reported at the end of the run); "
      "kept, it goes to the point's resolved materials below their "
      "ceilings, by mass, and only what they cannot take leaves. kept "
      "conserves the energy where the pressure relaxation squeezes a "
      "background gas with a hot solid's pressure (a standoff burst: "
      "removed there loses most of the deposit in the first ms, "
      "doc/standoff.md).");
    prm.declare_entry(
      "Relaxation",
      "linearized",
      Patterns::Selection("linearized|equilibrium"),
      "linearized: damped steps towards p* = sum(a_k p_k/K_k)/sum(a_k/K_k) "
      "(the seed paper's A7), at most 'Relaxation iterations'; equilibrium: "
      "the common pressure p with sum_k a_k(p) = 1, each material moved "
      "along e_k + p/rho_k = const (energy exact), by bracketed root "
      "finding, so that a material far from equilibrium or with a flat "
      "EOS (steel under a tension cut-off) gets there in one call.");
    prm.declare_entry("Interface sharpening",
                      "none",
                      Patterns::Selection("none|THINC"),
                      "THINC: in every cell between two materials (the only "
                      "two with a mean volume fraction above 1e-3), replace "
                      "the polynomial after each stage by the THINC profile "
                      "of the volume fraction along its gradient, each "
                      "material at its mean density and energy "
                      "(doc/multimaterial.md); degree >= 1.");
    prm.declare_entry("THINC steepness",
                      "2",
                      Patterns::Double(0.5, 50.),
                      "beta of the THINC profile (1 + tanh(beta (n.xi + "
                      "d)))/2 in the cell's unit coordinates xi: the volume "
                      "fraction goes from 0.12 to 0.88 over 2/beta of a "
                      "cell.");
    prm.declare_entry(
      "Trace density ratio",
      "2",
      Patterns::Double(1.01, 1e6),
      "An unresolved solid (volume fraction between 100 and 10^4 times the "
      "minimum volume fraction) is held at a density within [rho0/r, r "
      "rho0] of its EOS's rho0 (its volume changed to match, the resolved "
      "materials giving or taking it) before it takes the pressure of the "
      "resolved materials: its own density is a ratio of round-off-sized "
      "numbers, and pinned at a far expanded one it becomes a hot vapour "
      "that grows in volume.");
    prm.declare_entry(
      "Wave speed raise limit",
      "4",
      Patterns::Double(1., 1e300),
      "Each resolved material's sound speed is raised to its EOS's "
      "positivity wave speed |p| / (rho sqrt(2 (e - e_min))) by at most this "
      "factor (the bound diverges on a solid's cold curve, where a point "
      "of a mixed cell can sit; the limiter keeps the states admissible "
      "beyond it). Unresolved materials are not raised.");
    prm.declare_entry("Sub-cell samples",
                      "8",
                      Patterns::Integer(1, 64),
                      "Sample points per direction and cell for the initial "
                      "volume fractions (s^dim per cell).");
    for (unsigned int m = 0; m < max_materials; ++m)
      {
        prm.enter_subsection(material_section(m));
        prm.declare_entry("Name",
                          "material " + std::to_string(m + 1),
                          Patterns::Anything(),
                          "Name in output files and messages (letters, "
                          "digits, '_').");
        prm.declare_entry(
          "Region",
          m == 0 ? "1" : "-1",
          Patterns::Anything(),
          "Where the material starts: inside where this expression of x, y, "
          "z is > 0. Later materials are painted over earlier ones. "
          "Half-space y < 0: '-y'; sphere: 'r - sqrt(x^2 + y^2)' (with a "
          "constant r); box: 'min(min(x - x0, x1 - x), min(y - y0, y1 - "
          "y))'; union max(f, g), intersection min(f, g), difference min(f, "
          "-g).");
        prm.declare_entry(
          "Shape file",
          "",
          Patterns::Anything(),
          "Optional closed surface (Wavefront .obj or .stl, e.g. an "
          "asteroid shape model): the material is where Region > 0 and "
          "inside this surface (set Region = 1 for the shape alone). In 2D "
          "and 1D the plane z = 0 (and y = 0) cuts the surface.");
        prm.declare_entry("Shape scale",
                          "1",
                          Patterns::Double(0.),
                          "Factor from the file's units to metres (> 0).");
        prm.declare_entry("Shape offset",
                          "0, 0, 0",
                          Patterns::List(Patterns::Double(), 3, 3),
                          "Where the file's origin goes, x, y, z in metres "
                          "(after scaling).");
        prm.declare_entry(
          "Maximum specific internal energy",
          "0",
          Patterns::Double(0.),
          "0: none. Otherwise (J/kg) the relaxation leaves this material's "
          "specific internal energy at most this; the excess leaves the "
          "mixture (the total is reported at the end of the run and in "
          "summary.json) or, with Multi-material/Energy above ceiling = "
          "kept, goes to the other materials. For a tenuous background gas standing in for "
          "vacuum: pressed to a solid's pressure p by the relaxation (de = "
          "-p dv) it would be shock-heated to e ~ p / rho (1e12 J/kg at 1e9 "
          "Pa and 1e-3 kg/m^3), and its sound speed would set the time "
          "step.");
        prm.enter_subsection("Equation of state");
        eos::declare_parameters(prm);
        prm.leave_subsection();
        // Thermal model and Constitutive model: hydrodynamic (a fluid) or
        // von Mises (a solid with strength, doc/solids.md).
        material::declare_parameters(prm);
        prm.enter_subsection("Initial state");
        ExpressionSolution<dim>::declare_parameters(prm);
        prm.leave_subsection();
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }



  template <int dim>
  void
  MaterialRegions<dim>::parse_parameters(dealii::ParameterHandler &prm,
                                         const dealii::Point<dim> &probe)
  {
    using namespace dealii;
    const std::string section = "Multi-material";
    prm.enter_subsection(section);
    const unsigned int n = prm.get_integer("Number of materials");
    materials            = physics::MaterialList();
    materials.minimum_volume_fraction =
      prm.get_double("Minimum volume fraction");
    materials.relaxation_tolerance = prm.get_double("Relaxation tolerance");
    materials.max_relaxation_iterations =
      prm.get_integer("Relaxation iterations");
    samples_per_direction            = prm.get_integer("Sub-cell samples");
    materials.dual_energy_threshold  = prm.get_double("Dual energy threshold");
    materials.trace_density_ratio    = prm.get_double("Trace density ratio");
    materials.wave_speed_raise_limit = prm.get_double("Wave speed raise limit");
    materials.exact_relaxation       = prm.get("Relaxation") == "equilibrium";
    materials.ceiling_energy_kept = prm.get("Energy above ceiling") == "kept";
    materials.energy_reset        = prm.get("Energy reset") == "mass" ?
                                      physics::MaterialList::EnergyReset::mass :
                                      physics::MaterialList::EnergyReset::isobaric;
    materials.interface_steepness = prm.get("Interface sharpening") == "THINC" ?
                                      prm.get_double("THINC steepness") :
                                      0.;
    regions.clear();
    states.clear();
    shapes.clear();
    const std::string variables = dim == 1 ? "x" : (dim == 2 ? "x,y" : "x,y,z");
    for (unsigned int m = 0; m < n; ++m)
      {
        const std::string path = section + "/" + material_section(m);
        prm.enter_subsection(material_section(m));
        const std::string name = Utilities::trim(prm.get("Name"));
        check_input(!name.empty() &&
                      name.find_first_not_of(
                        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                        "0123456789_") == std::string::npos,
                    path + "/Name",
                    "letters, digits and '_' (got '" + name + "')");
        for (const auto &other : materials.names)
          check_input(other != name,
                      path + "/Name",
                      "'" + name + "' names two materials");
        materials.names.push_back(name);

        auto region = std::make_unique<FunctionParser<dim>>(1);
        try
          {
            region->initialize(variables,
                               prm.get("Region"),
                               {{"pi", numbers::PI}});
            check_input(std::isfinite(region->value(probe)),
                        path + "/Region",
                        "the expression is not finite at the lower corner");
          }
        catch (const InputError &)
          {
            throw;
          }
        catch (const ExceptionBase &error)
          {
            std::ostringstream info;
            error.print_info(info);
            throw InputError("Parameter <" + path + "/Region>: cannot parse '" +
                             prm.get("Region") + "' as an expression of " +
                             variables + ": " + Utilities::trim(info.str()));
          }
        regions.push_back(std::move(region));

        const std::string shape_file = Utilities::trim(prm.get("Shape file"));
        check_input(m == 0 ? shape_file.empty() : true,
                    path + "/Shape file",
                    "Material 1 fills what the others leave (the "
                    "background); give the shape to a later material");
        if (shape_file.empty())
          shapes.push_back(nullptr);
        else
          {
            const double scale = prm.get_double("Shape scale");
            check_input(scale > 0., path + "/Shape scale", "must be > 0");
            const auto offset = Utilities::string_to_double(
              Utilities::split_string_list(prm.get("Shape offset")));
            shapes.push_back(std::make_shared<const mesh::SurfaceShape>(
              shape_file,
              scale,
              Point<3>(offset[0], offset[1], offset[2]),
              path + "/Shape file"));
          }

        materials.energy_ceilings.push_back(
          prm.get_double("Maximum specific internal energy"));
        prm.enter_subsection("Equation of state");
        materials.eos.push_back(eos::create(prm, path + "/Equation of state"));
        prm.leave_subsection();
        prm.enter_subsection("Constitutive model");
        const std::string model = prm.get("Model");
        prm.leave_subsection();
        materials.solids.emplace_back();
        materials.shear_moduli.push_back(0.);
        materials.porous.push_back(false);
        materials.initial_porosities.push_back(0.);
        materials.initial_breakages.push_back(0.);
        if (model != "hydrodynamic")
          {

            check_input(materials.eos.back()->is_condensed(),
                        path + "/Constitutive model/Model",
                        "hydrodynamic for a gas: " + model +
                          " needs a condensed equation of state "
                          "(Mie-Gruneisen, Tillotson, stiffened gas), got '" +
                          materials.eos.back()->name() + "'");
            std::shared_ptr<const material::Material> solid =
              material::create(prm, path);
            const auto &c     = solid->constitutive_model();
            const auto  state = c.initial_state(293., false);
            // The porous models have P = P_s(alpha rho, e)/alpha
            // (MaterialList::pressure()); the initial G, phi0 and B0 are the
            // model's initial state's.
            materials.porous.back() = model == "P-alpha" ||
                                      model == "epsilon-alpha" ||
                                      model == "breakage";
            materials.initial_porosities.back() = state.porosity;
            materials.initial_breakages.back()  = state.breakage;
            materials.shear_moduli.back() = c.response(state).shear_modulus;
            // The system's EOS is the solid's own (the same parameters).
            materials.eos.back() = std::shared_ptr<const eos::EquationOfState>(
              solid,
              &solid->equation_of_state());
            materials.solids.back() = solid;
          }
        prm.enter_subsection("Initial state");
        states.push_back(
          std::make_unique<ExpressionSolution<dim>>(prm,
                                                    path + "/Initial state",
                                                    probe));
        prm.leave_subsection();
        prm.leave_subsection();
      }
    materials.set_energy_floors();
    prm.leave_subsection();
  }



  template <int dim>
  double
  MaterialRegions<dim>::density(const dealii::Point<dim> &x,
                                const unsigned int        m) const
  {
    return states[m]->value(x, 0.).density;
  }


  template <int dim>
  void
  MaterialRegions<dim>::mixture_state(const dealii::Point<dim>  &x,
                                      const std::vector<double> &fraction,
                                      std::vector<double>       &w) const
  {
    using namespace dealii;
    const unsigned int n        = n_materials();
    const unsigned int i_rho    = dim + 2;
    const unsigned int i_energy = dim + 2 + n;
    const unsigned int i_alpha  = dim + 2 + 2 * n;
    const auto         where    = layout();
    std::fill(w.begin(), w.end(), 0.);
    std::vector<double> a(n);
    double              a_sum = 0.;
    for (unsigned int m = 0; m < n; ++m)
      a_sum +=
        (a[m] = std::max(fraction[m], materials.minimum_volume_fraction));
    // Materials absent here (traces at the floor) take the pressure of
    // those present, so that every point starts in pressure equilibrium
    // unless its own materials differ.
    std::vector<PrimitiveState<dim>> state(n);
    double                           p_present = 0., f_present = 0.;
    for (unsigned int m = 0; m < n; ++m)
      {
        state[m] = states[m]->value(x, 0.);
        if (fraction[m] > 0.)
          {
            p_present += fraction[m] * state[m].pressure;
            f_present += fraction[m];
          }
      }
    // One velocity: the mass average of the materials present here, so that
    // a trace (at its own density, which for steel in a tenuous gas may
    // exceed the gas's partial density) does not set the gas in motion.
    Tensor<1, dim> u_present;
    double         m_present = 0.;
    for (unsigned int m = 0; m < n; ++m)
      if (fraction[m] > 0. || !(f_present > 0.))
        {
          u_present += fraction[m] * state[m].density * state[m].velocity;
          m_present += fraction[m] * state[m].density;
        }
    if (m_present > 0.)
      u_present /= m_present;
    Tensor<1, dim> momentum;
    double         rho = 0., rho_e = 0.;
    for (unsigned int m = 0; m < n; ++m)
      {
        a[m] /= a_sum;
        if (!(fraction[m] > 0.) && f_present > 0.)
          state[m].pressure = p_present / f_present;
        // A porous material starts at its initial porosity phi0.
        const double phi0 =
          materials.is_porous(m) ? materials.initial_porosities[m] : 0.;
        const double alpha = 1. / (1. - phi0);
        const double e     = materials.internal_energy(m,
                                                   state[m].density,
                                                   state[m].pressure,
                                                   alpha);
        check_input(
          materials.is_admissible(m, state[m].density, e, alpha),
          "Multi-material/Material " + std::to_string(m + 1) + "/Initial state",
          "inadmissible state (density " + std::to_string(state[m].density) +
            ", pressure " + std::to_string(state[m].pressure) +
            " at x = " + point_text(x) + ") for this equation of state");
        check_input(!(fraction[m] > 0.) || e <= materials.energy_ceiling(m),
                    "Multi-material/Material " + std::to_string(m + 1) +
                      "/Maximum specific internal energy",
                    "at least the initial state's specific internal energy (" +
                      std::to_string(e) + " J/kg at x = " + point_text(x) +
                      "), or 0 for none");
        w[i_alpha + m]  = a[m];
        w[i_rho + m]    = a[m] * state[m].density;
        w[i_energy + m] = a[m] * state[m].density * e;
        // Unstrained: B'e = I, no plastic strain or dissipation; the initial
        // porosity, breakage and shear modulus.
        for (unsigned int j = 0; j < 3 && where.strength; ++j)
          w[where.distortion(m, j)] = a[m] * state[m].density;
        if (where.strength)
          {
            w[where.porosity(m)] = a[m] * state[m].density * phi0;
            w[where.breakage(m)] =
              a[m] * state[m].density * materials.initial_breakages[m];
            w[where.shear_modulus(m)] =
              a[m] * state[m].density * materials.shear_modulus(m);
          }
        rho += w[i_rho + m];
        rho_e += w[i_energy + m];
      }
    momentum = rho * u_present;
    w[0]     = rho;
    for (unsigned int d = 0; d < dim; ++d)
      w[1 + d] = momentum[d];
    w[dim + 1] = rho_e + 0.5 * momentum.norm_square() / rho;
  }



  template <int dim>
  unsigned int
  MaterialRegions<dim>::material_at(const dealii::Point<dim> &x) const
  {
    unsigned int owner = 0;
    for (unsigned int m = 1; m < n_materials(); ++m)
      if (regions[m]->value(x) > 0.)
        {
          if (shapes[m])
            {
              dealii::Point<3> x3;
              for (unsigned int d = 0; d < dim; ++d)
                x3[d] = x[d];
              if (!shapes[m]->inside(x3))
                continue;
            }
          owner = m;
        }
    return owner;
  }



  namespace
  {
    /// The pointwise state of MaterialRegions (far fields of boundaries).
    template <int dim>
    class MaterialRegionState : public dealii::Function<dim>
    {
    public:
      explicit MaterialRegionState(const MaterialRegions<dim> &regions)
        : dealii::Function<dim>(regions.n_components())
        , regions(regions)
      {}

      void
      vector_value(const dealii::Point<dim> &x,
                   dealii::Vector<double>   &value) const override
      {
        std::vector<double> fraction(regions.n_materials(), 0.),
          w(regions.n_components());
        fraction[regions.material_at(x)] = 1.;
        regions.mixture_state(x, fraction, w);
        for (unsigned int c = 0; c < w.size(); ++c)
          value[c] = w[c];
      }

    private:
      const MaterialRegions<dim> &regions;
    };
  } // namespace



  template <int dim>
  std::shared_ptr<dealii::Function<dim>>
  MaterialRegions<dim>::conserved_state() const
  {
    return std::make_shared<MaterialRegionState<dim>>(*this);
  }



  template <int dim>
  void
  MaterialRegions<dim>::interpolate(
    const dealii::Mapping<dim>                         &mapping,
    const dealii::DoFHandler<dim>                      &dof_handler,
    dealii::LinearAlgebra::distributed::Vector<double> &solution) const
  {
    using namespace dealii;
    const unsigned int n  = n_materials();
    const auto        &fe = dof_handler.get_fe();
    // The state at the (k+1)^dim Gauss points, turned into nodal values
    // (exact both ways): like an L2 projection, no data is taken on a cell
    // face, where a jump of the initial data may sit, and every cell mean
    // is a convex combination of admissible point states.
    const auto        &base = fe.base_element(0);
    const QGauss<dim>  gauss(base.degree + 1);
    const unsigned int n_points = gauss.size();
    FullMatrix<double> shape(n_points, n_points), to_nodes(n_points, n_points);
    for (unsigned int q = 0; q < n_points; ++q)
      for (unsigned int j = 0; j < n_points; ++j)
        shape(q, j) = base.shape_value(j, gauss.point(q));
    to_nodes.invert(shape);
    const unsigned int                   s = samples_per_direction;
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    std::vector<double>                  fraction(n);
    std::vector<std::vector<double>>     point_states(n_points,
                                                  std::vector<double>(
                                                    n_components()));

    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        // Volume fractions: the last material whose region holds a sample
        // point owns it.
        std::fill(fraction.begin(), fraction.end(), 0.);
        const unsigned int n_samples = Utilities::pow(s, dim);
        double             total     = 0.;
        for (unsigned int i = 0; i < n_samples; ++i)
          {
            Point<dim>   unit;
            unsigned int index = i;
            for (unsigned int d = 0; d < dim; ++d, index /= s)
              unit[d] = (index % s + 0.5) / s;
            const Point<dim> x =
              mapping.transform_unit_to_real_cell(cell, unit);
            const double weight = axisymmetric ? std::abs(x[0]) : 1.;
            fraction[material_at(x)] += weight;
            total += weight;
          }
        for (auto &f : fraction)
          f /= total;

        for (unsigned int q = 0; q < n_points; ++q)
          mixture_state(mapping.transform_unit_to_real_cell(cell,
                                                            gauss.point(q)),
                        fraction,
                        point_states[q]);
        cell->get_dof_indices(dofs);
        for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
          {
            const auto [component, node] = fe.system_to_component_index(i);
            if (!solution.in_local_range(dofs[i]))
              continue;
            double value = 0.;
            for (unsigned int q = 0; q < n_points; ++q)
              value += to_nodes(node, q) * point_states[q][component];
            solution(dofs[i]) = value;
          }
      }
    solution.update_ghost_values();
  }

  template class MaterialRegions<1>;
  template class MaterialRegions<2>;
  template class MaterialRegions<3>;
} // namespace regolith::problem
