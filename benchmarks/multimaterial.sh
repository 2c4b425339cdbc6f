#!/usr/bin/env bash
# Cost of the multi-material stage against the Euler stage (issue 12 goal:
# at most 2x per DoF*stage): the same 2D mesh and degree, the same run,
# one after the other, REPEAT times each (default 3, the fastest counts).
# Prints DoF*stages/s of both (summary.json), their ratio per DoF*stage
# (DoFs of all components), and peak RSS per DoF.
# Usage: benchmarks/multimaterial.sh   Environment: RANKS (2), REPEAT (3)
set -euo pipefail
source "$(dirname "$0")/throughput_common.sh"
read -r euler euler_rss < <(best benchmarks/euler_density_wave_p3.prm)
read -r multi multi_rss < <(best benchmarks/multimaterial_bubble_p3.prm)
/usr/bin/python3 - "$euler" "$multi" "$euler_rss" "$multi_rss" "$ranks" <<'PY'
import sys
e, m, er, mr, ranks = map(float, sys.argv[1:])
print(f"{int(ranks)} ranks, 2D, degree 3, 64 x 64 cells, low-storage RK54, 20 steps")
print(f"Euler (4 components):           {e:.3e} DoF*stages/s, peak RSS of the mpirun {er:.0f} B/DoF")
print(f"two materials (10 components):  {m:.3e} DoF*stages/s, peak RSS of the mpirun {mr:.0f} B/DoF")
print(f"cost per DoF*stage, two materials / Euler: {e / m:.2f}")
PY
