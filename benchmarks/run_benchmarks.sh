#!/usr/bin/env bash
# Runs the throughput benchmarks and prints DoF*stages/s from summary.json.
# Usage: benchmarks/run_benchmarks.sh [number of MPI ranks, default 1]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
ranks=${1:-1}
exe="$top/build/regolith"
[ -x "$exe" ] || "$top/scripts/build.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$top"
for case in isentropic_vortex_p5; do
  mpirun -np "$ranks" "$exe" "benchmarks/$case.prm"
  /usr/bin/python3 - "benchmark_results/$case/summary.json" "$case" "$ranks" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"\n{sys.argv[2]} on {sys.argv[3]} rank(s): {s['n_dofs']} DoFs, "
      f"{s['n_steps']} steps x {s['n_rk_stages']} stages, "
      f"RK time {s['time_stepping_time']:.2f} s, "
      f"throughput {s['throughput']:.4e} DoF*stages/s, "
      f"{s['time_stepping_time'] / (s['n_steps'] * s['n_rk_stages']):.4f} s per stage")
PY
done
