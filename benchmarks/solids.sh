#!/usr/bin/env bash
# Cost of the full solid physics (three materials, strength, porosity,
# breakage; issue 13 goal: at most 3x the Euler stage per DoF*stage): the
# same 2D mesh, degree, scheme, flux and limiters, the same run, one after
# the other, REPEAT times each (default 3, the fastest counts).
# Prints DoF*stages/s of both (summary.json), their ratio per DoF*stage
# (DoFs of all components), and peak RSS per DoF.
# Usage: benchmarks/solids.sh   Environment: RANKS (2), REPEAT (3)
set -euo pipefail
source "$(dirname "$0")/throughput_common.sh"
read -r euler euler_rss < <(best benchmarks/euler_density_wave_p1_limited.prm)
read -r multi multi_rss < <(best benchmarks/solid_impact_p1.prm)
/usr/bin/python3 - "$euler" "$multi" "$euler_rss" "$multi_rss" "$ranks" <<'PY'
import sys
e, m, er, mr, ranks = map(float, sys.argv[1:])
print(f"{int(ranks)} ranks, 2D, degree 1, 128 x 128 cells, SSP RK3, LLF, limiters on, 20 steps")
print(f"Euler (4 components):                 {e:.3e} DoF*stages/s, peak RSS of the mpirun {er:.0f} B/DoF")
print(f"steel | breakage regolith | gas (41): {m:.3e} DoF*stages/s, peak RSS of the mpirun {mr:.0f} B/DoF")
print(f"cost per DoF*stage, solids / Euler: {e / m:.2f}")
PY
