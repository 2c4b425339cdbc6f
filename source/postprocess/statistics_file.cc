// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
#include <regolith/postprocess/statistics_file.h>

namespace regolith::postprocess
{
  template <int dim>
  StatisticsFile<dim>::StatisticsFile(const std::string &file_name,
                                      MPI_Comm           comm)
  {
    if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    out.open(file_name);
    out << "step,time,dt,mass,momentum_x,momentum_y,momentum_z,energy,"
           "min_density,max_density,min_pressure,max_pressure,n_cells\n";
    out.precision(12);
  }


  template <int dim>
  void
  StatisticsFile<dim>::write(const unsigned int                step,
                             const double                      time,
                             const double                      dt,
                             const dg::SolutionIntegrals<dim> &s,
                             const unsigned long long          n_cells)
  {
    if (!out.is_open())
      return;
    out << step << ',' << time << ',' << dt << ',' << s.mass << ','
        << s.momentum[0] << ',' << s.momentum[1] << ',' << s.momentum[2] << ','
        << s.energy << ',' << s.min_density << ',' << s.max_density << ','
        << s.min_pressure << ',' << s.max_pressure << ',' << n_cells
        << std::endl;
  }

  template class StatisticsFile<1>;
  template class StatisticsFile<2>;
  template class StatisticsFile<3>;
} // namespace regolith::postprocess
