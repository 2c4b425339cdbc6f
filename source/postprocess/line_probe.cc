// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/numerics/vector_tools_evaluate.h>

#include <regolith/base/exceptions.h>
#include <regolith/base/parameter_tools.h>
#include <regolith/physics/conserved_state.h>
#include <regolith/postprocess/line_probe.h>

#include <fstream>
#include <iomanip>
#include <sstream>
#include <type_traits>

namespace regolith::postprocess
{
  namespace
  {
    /// The n_components values of the solution at the points (collective).
    template <int n_components, int dim>
    std::vector<std::vector<double>>
    point_states(const dealii::Mapping<dim>            &mapping,
                 const dealii::DoFHandler<dim>         &dof_handler,
                 const dg::VectorType                  &solution,
                 const std::vector<dealii::Point<dim>> &points,
                 dealii::Utilities::MPI::RemotePointEvaluation<dim> &cache)
    {
      const auto values =
        dealii::VectorTools::point_values<n_components>(mapping,
                                                        dof_handler,
                                                        solution,
                                                        points,
                                                        cache);
      std::vector<std::vector<double>> states(values.size());
      for (unsigned int i = 0; i < values.size(); ++i)
        for (unsigned int c = 0; c < n_components; ++c)
          states[i].push_back(values[i][c]);
      return states;
    }
  } // namespace


  template <int dim>
  void
  LineProbe<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii;
    prm.enter_subsection("Line probe");
    prm.declare_entry("Number of points",
                      "0",
                      Patterns::Integer(0, 1000000),
                      "Points on the segment, 0 (off) or >= 2; written at "
                      "every field-output time.");
    prm.declare_entry("Start point",
                      "0",
                      Patterns::List(Patterns::Double(), 1, 3),
                      "First point of the segment (m): one value per "
                      "direction or one for all.");
    prm.declare_entry("End point",
                      "1",
                      Patterns::List(Patterns::Double(), 1, 3),
                      "Last point of the segment (m).");
    prm.leave_subsection();
  }


  template <int dim>
  void
  LineProbe<dim>::parse_parameters(dealii::ParameterHandler &prm,
                                   const std::string        &path,
                                   const dealii::Point<dim> &lower,
                                   const dealii::Point<dim> &upper)
  {
    prm.enter_subsection("Line probe");
    const unsigned int n = prm.get_integer("Number of points");
    const auto         a = parse_per_direction<dim>(prm.get("Start point"),
                                            path + "/Line probe/Start point");
    const auto         b = parse_per_direction<dim>(prm.get("End point"),
                                            path + "/Line probe/End point");
    prm.leave_subsection();
    check_input(n != 1,
                path + "/Line probe/Number of points",
                "must be 0 (off) or at least 2");
    if (n > 0)
      for (const auto &[name, point] :
           {std::make_pair("Start point", a), std::make_pair("End point", b)})
        {
          std::ostringstream coordinates, box_lower, box_upper;
          bool               inside = true;
          for (unsigned int d = 0; d < dim; ++d)
            {
              const double tolerance = 1e-10 * (upper[d] - lower[d]);
              inside = inside && point[d] >= lower[d] - tolerance &&
                       point[d] <= upper[d] + tolerance;
              const auto separator = d == 0 ? "" : ", ";
              coordinates << separator << point[d];
              box_lower << separator << lower[d];
              box_upper << separator << upper[d];
            }
          check_input(inside,
                      path + "/Line probe/" + name,
                      "the point (" + coordinates.str() +
                        ") lies outside the domain, the box from (" +
                        box_lower.str() + ") to (" + box_upper.str() + ")");
        }
    points.clear();
    for (unsigned int i = 0; i < n; ++i)
      {
        dealii::Point<dim> x;
        for (unsigned int d = 0; d < dim; ++d)
          x[d] = a[d] + (b[d] - a[d]) * i / (n - 1.);
        points.push_back(x);
      }
  }


  template <int dim>
  void
  LineProbe<dim>::write(const dealii::Mapping<dim>    &mapping,
                        const dealii::DoFHandler<dim> &dof_handler,
                        const dg::VectorType          &solution,
                        const eos::EquationOfState    &eos,
                        const std::string             &file_name,
                        const physics::MaterialList   *materials) const
  {
    using namespace dealii;
    solution.update_ghost_values();
    Utilities::MPI::RemotePointEvaluation<dim> cache(1e-8);
    const unsigned int n_materials = materials ? materials->size() : 0;
    const physics::MultiMaterialLayout layout{dim,
                                              n_materials,
                                              materials &&
                                                materials->has_strength()};
    // VectorTools::point_values needs the number of components at compile
    // time: the fluid systems, and those with strength (per material B'e,
    // eps_p, phi, B, G, D, eps_c: MultiMaterialLayout::n_history()).
    const auto states_of = [&](const auto n) {
      return point_states<decltype(n)::value>(mapping,
                                              dof_handler,
                                              solution,
                                              points,
                                              cache);
    };
    constexpr unsigned int           nb = physics::n_history_components(dim);
    std::vector<std::vector<double>> values;
    switch (n_materials == 0 ? dim + 2 : layout.n_components())
      {
        case dim + 2:
          values = states_of(std::integral_constant<int, dim + 2>());
          break;
        case dim + 5:
          values = states_of(std::integral_constant<int, dim + 5>());
          break;
        case dim + 8:
          values = states_of(std::integral_constant<int, dim + 8>());
          break;
        case dim + 11:
          values = states_of(std::integral_constant<int, dim + 11>());
          break;
        case dim + 5 + nb:
          values = states_of(std::integral_constant<int, dim + 5 + nb>());
          break;
        case dim + 8 + 2 * nb:
          values = states_of(std::integral_constant<int, dim + 8 + 2 * nb>());
          break;
        case dim + 11 + 3 * nb:
          values = states_of(std::integral_constant<int, dim + 11 + 3 * nb>());
          break;
        default:
          AssertThrow(false, ExcInternalError());
      }
    AssertThrow(cache.all_points_found(),
                ExcMessage("Output/Line probe: some points lie outside the "
                           "domain"));

    if (Utilities::MPI::this_mpi_process(dof_handler.get_communicator()) != 0)
      return;
    std::ofstream out(file_name);
    out << "x,y,z,density,velocity_x,velocity_y,velocity_z,pressure";
    if (materials)
      for (const auto &name : materials->names)
        out << ",volume_fraction_" << name << ",density_" << name
            << ",pressure_" << name;
    // With strength: the mixture's normal stress sigma_xx (tension
    // positive, paper A6), and per material its von Mises stress and
    // plastic strain.
    if (layout.strength)
      {
        out << ",stress_xx";
        for (const auto &name : materials->names)
          out << ",equivalent_stress_" << name << ",plastic_strain_" << name
              << ",porosity_" << name << ",breakage_" << name;
      }
    out << '\n';
    out << std::setprecision(10);
    for (unsigned int i = 0; i < points.size(); ++i)
      {
        const auto  &w    = values[i];
        const double rho  = w[0];
        double       u[3] = {0., 0., 0.};
        for (unsigned int d = 0; d < dim; ++d)
          u[d] = w[1 + d] / rho;
        const double e    = physics::specific_internal_energy<dim>(&w[0]);
        double       x[3] = {0., 0., 0.};
        for (unsigned int d = 0; d < dim; ++d)
          x[d] = points[i][d];
        out << x[0] << ',' << x[1] << ',' << x[2] << ',' << rho << ',' << u[0]
            << ',' << u[1] << ',' << u[2] << ',';
        if (!materials)
          out << eos.pressure(rho, e) << '\n';
        else
          {
            const double p =
              physics::mixture_pressure(*materials, layout, w.data());
            out << p;
            for (unsigned int m = 0; m < n_materials; ++m)
              {
                const auto s =
                  physics::material_state(*materials, layout, m, w.data());
                out << ',' << s.volume_fraction << ',' << s.density << ','
                    << (s.density > 0. ? s.pressure(*materials, m) : 0.);
              }
            if (layout.strength)
              {
                // The mixture's sigma_xx: -p + G sum_k (a_k/a_s) s_k,xx/G_k
                // over the solids carrying stress (Reuss, paper A6b;
                // physics::mixture_shear_modulus()).
                double       sigma_xx = -p, deviator[3][3], a_s = 0.;
                const double G_mix =
                  physics::mixture_shear_modulus(*materials, layout, w.data());
                for (unsigned int m = 0; m < n_materials; ++m)
                  if (materials->carries_stress(m,
                                                w[layout.volume_fraction(m)],
                                                w[layout.partial_density(m)]))
                    a_s += w[layout.volume_fraction(m)];
                std::vector<double> equivalent(n_materials);
                for (unsigned int m = 0; m < n_materials; ++m)
                  {
                    equivalent[m] = physics::material_deviator(*materials,
                                                               layout,
                                                               m,
                                                               w.data(),
                                                               deviator);
                    if (equivalent[m] > 0.)
                      sigma_xx += w[layout.volume_fraction(m)] / a_s * G_mix /
                                  physics::shear_modulus(layout, m, w.data()) *
                                  deviator[0][0];
                  }
                out << ',' << sigma_xx;
                for (unsigned int m = 0; m < n_materials; ++m)
                  {
                    const double mass = w[layout.partial_density(m)];
                    out << ',' << equivalent[m] << ','
                        << (mass > 0. && materials->shear_modulus(m) > 0. ?
                              w[layout.plastic_strain(m)] / mass :
                              0.)
                        << ','
                        << physics::porosity(*materials, layout, m, w.data())
                        << ','
                        << (mass > 0. && materials->is_porous(m) ?
                              w[layout.breakage(m)] / mass :
                              0.);
                  }
              }
            out << '\n';
          }
      }
  }

  template class LineProbe<1>;
  template class LineProbe<2>;
  template class LineProbe<3>;
} // namespace regolith::postprocess
