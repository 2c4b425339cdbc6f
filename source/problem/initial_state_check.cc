// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_nothing.h>
#include <deal.II/fe/fe_values.h>

#include <regolith/base/exceptions.h>
#include <regolith/problem/initial_state_check.h>

#include <cmath>
#include <cstdio>
#include <limits>

namespace regolith::problem
{
  template <int dim>
  void
  check_initial_state(
    const PrimitiveSolution<dim>                          &solution,
    const eos::EquationOfState                            &eos,
    const dealii::Mapping<dim>                            &mapping,
    const dealii::Triangulation<dim>                      &tria,
    const unsigned int                                     degree,
    const std::function<std::string(const std::string &)> &entry_of,
    MPI_Comm                                               comm)
  {
    using namespace dealii;
    const FE_Nothing<dim> fe;
    std::string           problem;
    for (const Quadrature<dim> &quadrature :
         {Quadrature<dim>(QGauss<dim>(degree + 2)),
          Quadrature<dim>(QGaussLobatto<dim>(std::max(degree + 1, 2u)))})
      {
        FEValues<dim> values(mapping, fe, quadrature, update_quadrature_points);
        for (const auto &cell : tria.active_cell_iterators())
          {
            if (!cell->is_locally_owned() || !problem.empty())
              continue;
            values.reinit(cell);
            for (const auto &x : values.get_quadrature_points())
              {
                const PrimitiveState<dim> s = solution.value(x, 0.);
                std::string               entry, what;
                char                      text[160];
                if (!std::isfinite(s.density) || !(s.density > 0.))
                  {
                    entry = "Density";
                    std::snprintf(text, sizeof(text), "%g", s.density);
                    what =
                      std::string("density ") + text + " kg/m^3 (must be > 0)";
                  }
                else if (!std::isfinite(s.velocity.norm()))
                  {
                    entry = "Velocity";
                    what  = "a velocity that is not a finite number";
                  }
                else if (!std::isfinite(s.pressure) ||
                         !eos.is_admissible(s.density,
                                            eos.internal_energy(s.density,
                                                                s.pressure)))
                  {
                    entry = "Pressure";
                    std::snprintf(text,
                                  sizeof(text),
                                  "pressure %g Pa at density %g kg/m^3, which "
                                  "gives no admissible internal energy in the "
                                  "%s equation of state",
                                  s.pressure,
                                  s.density,
                                  eos.name().c_str());
                    what = text;
                  }
                if (entry.empty())
                  continue;
                double coordinates[3] = {0., 0., 0.};
                for (unsigned int d = 0; d < dim; ++d)
                  coordinates[d] = x[d];
                char where[128];
                std::snprintf(where,
                              sizeof(where),
                              "(%g, %g, %g)",
                              coordinates[0],
                              coordinates[1],
                              coordinates[2]);
                problem =
                  "Parameter <" + entry_of(entry) +
                  ">: the initial state is inadmissible at x = " + where +
                  ": " + what;
                break;
              }
          }
      }
    // The lowest rank with a problem reports it.
    const unsigned int me = Utilities::MPI::this_mpi_process(comm);
    const unsigned int reporter =
      Utilities::MPI::min(problem.empty() ? numbers::invalid_unsigned_int : me,
                          comm);
    if (reporter == numbers::invalid_unsigned_int)
      return;
    throw InputError(Utilities::MPI::broadcast(comm, problem, reporter));
  }

  template void
  check_initial_state(const PrimitiveSolution<1> &,
                      const eos::EquationOfState &,
                      const dealii::Mapping<1> &,
                      const dealii::Triangulation<1> &,
                      unsigned int,
                      const std::function<std::string(const std::string &)> &,
                      MPI_Comm);
  template void
  check_initial_state(const PrimitiveSolution<2> &,
                      const eos::EquationOfState &,
                      const dealii::Mapping<2> &,
                      const dealii::Triangulation<2> &,
                      unsigned int,
                      const std::function<std::string(const std::string &)> &,
                      MPI_Comm);
  template void
  check_initial_state(const PrimitiveSolution<3> &,
                      const eos::EquationOfState &,
                      const dealii::Mapping<3> &,
                      const dealii::Triangulation<3> &,
                      unsigned int,
                      const std::function<std::string(const std::string &)> &,
                      MPI_Comm);
} // namespace regolith::problem
