// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <deal.II/base/mpi.h>

#include <deal.II/numerics/data_out.h>

#include <regolith/postprocess/field_output.h>

#include <fstream>

namespace regolith::postprocess
{
  template <int dim>
  FieldOutput<dim>::FieldOutput(const std::string &directory,
                                std::shared_ptr<const eos::EquationOfState> eos)
    : directory(directory)
    , derived(eos)
  {}


  template <int dim>
  void
  FieldOutput<dim>::write(const dealii::Mapping<dim>    &mapping,
                          const dealii::DoFHandler<dim> &dof_handler,
                          const dg::VectorType          &solution,
                          const double                   time,
                          const dealii::Vector<float>   *blending_factors)
  {
    using namespace dealii;
    const MPI_Comm     comm   = dof_handler.get_communicator();
    const unsigned int degree = dof_handler.get_fe().degree;

    DataOut<dim>          data_out;
    DataOutBase::VtkFlags flags;
    flags.write_higher_order_cells = degree > 1;
    flags.time                     = time;
    data_out.set_flags(flags);

    solution.update_ghost_values();
    data_out.attach_dof_handler(dof_handler);
    data_out.add_data_vector(solution, derived);

    Vector<float> rank(dof_handler.get_triangulation().n_active_cells());
    rank = static_cast<float>(Utilities::MPI::this_mpi_process(comm));
    data_out.add_data_vector(rank, "mpi_rank", DataOut<dim>::type_cell_data);
    if (blending_factors)
      data_out.add_data_vector(*blending_factors,
                               "blending_factor",
                               DataOut<dim>::type_cell_data);

    data_out.build_patches(mapping,
                           std::max(1u, degree),
                           DataOut<dim>::curved_inner_cells);
    const std::string pvtu =
      data_out.write_vtu_with_pvtu_record(directory + "/",
                                          "solution",
                                          records.size(),
                                          comm,
                                          4);
    records.emplace_back(time, pvtu);

    if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        std::ofstream pvd(directory + "/solution.pvd");
        DataOutBase::write_pvd_record(pvd, records);
      }
  }

  template class FieldOutput<1>;
  template class FieldOutput<2>;
  template class FieldOutput<3>;
} // namespace regolith::postprocess
