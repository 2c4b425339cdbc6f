#!/usr/bin/env bash
# 2D Sedov blast on an adaptive and on the uniform fine mesh (the finest
# level of the adaptive one): prints the shock radius at t = 1 of both
# (radially averaged from the final fields, and along the diagonal line
# probe; benchmarks/sedov_radius.py), the number of cells, and the ratios.
# Usage: benchmarks/sedov_amr.sh [MPI ranks, default 1] [amr|uniform|both|none]
# ('none' only evaluates existing results in benchmark_results/).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
ranks=${1:-1}
which=${2:-both}
exe="$top/build/regolith"
[ -x "$exe" ] || "$top/scripts/build.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
cd "$top"
for case in sedov_amr sedov_uniform; do
  if [ "$which" = both ] || [ "sedov_$which" = "$case" ]; then
    mpirun -np "$ranks" "$exe" "benchmarks/$case.prm"
  fi
done
/usr/bin/python3 "$top/benchmarks/sedov_radius.py" benchmark_results
