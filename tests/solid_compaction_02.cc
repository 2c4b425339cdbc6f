// SPDX-License-Identifier: LGPL-2.1-or-later
// SPDX-FileCopyrightText: 2026 the regolith authors
//
// One model, two drivers: porous CI/CM chondrite hit planarly in the DG
// solver against the material-point driver's Hugoniot of the same model
// (solid_compaction.h). P-alpha (PHYSICS_NOTES §4) on the paper's CI/CM
// Tillotson with the grain density 2100 kg/m^3 and phi0 = 0.4, so that the
// bulk density is the paper's 1260 kg/m^3 (issue 13); P_e = 1 MPa, P_s =
// 0.5 GPa, n = 2; no strength. Driven at 300 m/s it compacts part of the
// way (phi2 = 0.08). 1D, degree 1, 200 cells on [0, 0.4] m, t = 200 us
// (the elastic precursor, at the grains' sound speed, leaves through the
// open end at 130 us).
//
// The material-point driver's steady shock (material::solve_steady_shock(),
// for P-alpha the single-step Hugoniot: compaction does not depend on the
// path) neglects the precursor to P_e: with P_e = 1 MPa the two-wave
// states differ from it by less than 0.2 % (Rankine-Hugoniot, computed
// offline). Checks, within 1 %: the DG compacted plateau's normal stress,
// bulk density and distension (means over its middle), its velocity (1 %
// of the piston speed), and the compaction front's position (where the
// normal stress crosses half the plateau's), against the steady shock and
// (U_s - u_p) t.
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
      set Model = P-alpha
      subsection P-alpha
        set Initial porosity         = 0.4
        set Elastic limit pressure   = 1e6
        set Full compaction pressure = 0.5e9
        set Crush curve exponent     = 2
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
