// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// One model, two drivers for the paper's regolith: porous CI/CM chondrite
// with the granular breakage model (paper section 2.2, eqs. 1-13, Table 2
// defaults: phi0 = 0.4) at the paper's bulk density 1260 kg/m^3 (grain
// density 1260/(1 - phi0) = 2100 kg/m^3, issue 13), hit planarly at
// 300 m/s in the DG solver (it compacts to phi = 0.23 and breaks, B =
// 0.9); against the material-point driver's steady shock of the same model
// at the same particle velocity (solid_compaction.h). 1D, degree 1, 200
// cells on [0, 0.4] m, t = 200 us.
//
// Breakage grows with the inelastic strain, so the state behind a shock
// depends on the path through it: the single-step Hugoniot gives 4.69e8 Pa,
// the Rayleigh-line path in 20, 200, 2000 steps 4.63e8, 4.80e8, 4.82e8 Pa
// (converged), and the DG shock, whose numerical dissipation acts on
// every component and not as a viscous stress alone, 4.94e8 Pa (measured
// 2026-12-21). Checks: density, distension alpha and velocity within 1 %;
// the normal stress and the front within 4 % (2.5 % and 3.1 % measured).
#include <deal.II/base/mpi.h>

#include "solid_compaction.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  solid_compaction_test::Case              c;
  c.material_text = R"(    subsection Equation of state
      set Model = Tillotson
      subsection Tillotson
        set Parameter set     = CI/CM chondrite
        set Reference density = 2100
      end
    end
    subsection Constitutive model
      set Model = breakage
    end
)";
  c.rho_bulk      = 1260.;
  c.u_piston      = 300.;
  c.t_end         = 2e-4;
  c.length        = 0.4;
  c.cells         = 200;
  solid_compaction_test::compare(c, 0.01, 0.04);
}
