// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// HDF5 + XDMF field output (Output/Field format = hdf5), also on 2 ranks
// (same expected output): a 2D Riemann problem, density 1 | 0.125 with the
// interface on the cell faces at x = 0.5, degree 1, 4 x 4 cells, so the
// projected initial density is exact and discontinuous there. The HDF5 file
// of t = 0 is read back: every cell must have its own 4 vertices (64 nodes,
// 16 cells: duplicates not merged), the density must be exactly 1 left and
// 0.125 right of x = 0.5, and the 16 nodes on x = 0.5 must carry both
// values, 8 each (merged vertices would carry an average). The time series
// solution.xdmf, which ParaView opens, is printed.
#include <deal.II/base/hdf5.h>
#include <deal.II/base/mpi.h>

#include <deal.II/lac/full_matrix.h>

#include <regolith/base/application.h>

#include <fstream>
#include <iostream>
#include <sstream>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool                               root =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  if (root)
    std::ofstream("case.prm") << R"(set Dimension = 2
subsection Geometry
  subsection Box
    set Subdivisions = 4
  end
end
subsection Initial conditions
  set Type = Riemann problem
end
subsection Boundary conditions
  set Types = 0: outflow, 1: outflow
end
subsection Discretization
  set Polynomial degree = 1
end
subsection Time stepping
  set Maximum number of steps = 1
end
subsection Output
  set Output directory = results
  set Screen output = quiet
  set Field format = hdf5
end
)";
  MPI_Barrier(MPI_COMM_WORLD);
  const int status = regolith::run_application({"case.prm"});
  if (!root)
    return 0;
  std::cout << "exit status " << status << std::endl;

  using namespace dealii;
  HDF5::File file("results/solution_0000.h5", HDF5::File::FileAccessMode::open);
  auto       nodes_set = file.open_dataset("nodes");
  const auto dims      = nodes_set.get_dimensions();
  const auto nodes     = nodes_set.read<FullMatrix<double>>();
  const auto cells     = file.open_dataset("cells").get_dimensions();
  const auto density = file.open_dataset("density").read<std::vector<double>>();
  std::cout << "nodes " << dims[0] << " x " << dims[1] << ", cells " << cells[0]
            << " x " << cells[1] << ", density values " << density.size()
            << std::endl;

  bool         exact = density.size() == dims[0];
  unsigned int left = 0, right = 0;
  for (unsigned int i = 0; i < density.size() && exact; ++i)
    {
      const double x = nodes(i, 0);
      if (x < 0.5)
        exact = exact && density[i] == 1.;
      else if (x > 0.5)
        exact = exact && density[i] == 0.125;
      else
        {
          left += density[i] == 1.;
          right += density[i] == 0.125;
          exact = exact && (density[i] == 1. || density[i] == 0.125);
        }
    }
  std::cout << "density exact on both sides: " << (exact ? "yes" : "no")
            << ", on x = 0.5: " << left << " nodes with 1, " << right
            << " with 0.125" << std::endl;

  std::ifstream      xdmf("results/solution.xdmf");
  std::ostringstream text;
  text << xdmf.rdbuf();
  std::cout << "solution.xdmf:\n" << text.str();
}
