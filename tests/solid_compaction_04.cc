// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// One model, two drivers for epsilon-alpha (Wünnemann, Collins & Melosh
// 2006; PHYSICS_NOTES §4): the paper's CI/CM Tillotson at the grain
// density 2100 kg/m^3 and phi0 = 0.4 (bulk 1260 kg/m^3, as
// solid_compaction_02 for P-alpha), kappa = 0.98, eps_e = -1e-5, no
// strength, hit planarly at 300 m/s in the DG solver (solid_compaction.h).
// The distension is a function of the bulk volumetric strain ln(rho_ref/rho)
// alone (irreversible, never growing), so the steady shock of the
// material-point driver is its single-step Hugoniot. 1D, degree 1, 200
// cells on [0, 0.4] m, t = 200 us. Checks, within 1 %: the compacted
// plateau's normal stress, bulk density and distension, its velocity, and
// the compaction front's position against the material-point driver's
// steady shock at the same particle velocity and (U_s - u_p) t.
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
      set Model = epsilon-alpha
      subsection Epsilon-alpha
        set Initial porosity          = 0.4
        set Kappa                     = 0.98
        set Elastic volumetric strain = -1e-5
      end
    end
)";
  c.rho_bulk      = 1260.;
  c.u_piston      = 300.;
  c.t_end         = 2e-4;
  c.length        = 0.4;
  c.cells         = 200;
  solid_compaction_test::compare(c, 0.01, 0.01);
}
