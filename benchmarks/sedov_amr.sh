#!/usr/bin/env bash
# 2D Sedov blast on an adaptive and on the uniform fine mesh (the finest
# level of the adaptive one): prints the shock radius at t = 1 of both (from
# the density along the diagonal line probe), the number of cells, and the
# ratios. Usage: benchmarks/sedov_amr.sh [MPI ranks, default 1] [amr|uniform|both]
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
/usr/bin/python3 - benchmark_results <<'PY'
import csv, glob, json, math, os, sys

def shock(directory):
    """Shock radius from the last line probe: the outermost position where
    the density crosses (1 + peak)/2 beyond the peak (linear interpolation),
    and the position of the peak itself."""
    probe = sorted(glob.glob(os.path.join(directory, "line_probe_*.csv")))[-1]
    rows = list(csv.DictReader(open(probe)))
    r = [math.hypot(float(p["x"]), float(p["y"])) for p in rows]
    rho = [float(p["density"]) for p in rows]
    i = max(range(len(rho)), key=rho.__getitem__)
    half = 0.5 * (1. + rho[i])
    j = i
    while j + 1 < len(rho) and rho[j + 1] > half:
        j += 1
    r_half = r[j] + (rho[j] - half) / (rho[j] - rho[j + 1]) * (r[j + 1] - r[j])
    return r_half, r[i], rho[i]

def max_cells(directory):
    rows = list(csv.DictReader(open(os.path.join(directory, "statistics.csv"))))
    return max(int(row["n_cells"]) for row in rows)

out = {}
for case in ("sedov_amr", "sedov_uniform"):
    d = os.path.join(sys.argv[1], case)
    if not os.path.exists(os.path.join(d, "summary.json")):
        continue
    s = json.load(open(os.path.join(d, "summary.json")))
    r_half, r_peak, rho_peak = shock(d)
    out[case] = (r_half, s["n_cells"], max_cells(d))
    print(f"{case:14s} t = {s['final_time']:.4f}: shock radius {r_half:.4f} "
          f"(density peak {rho_peak:.3f} at r = {r_peak:.4f}; exact 0.75), "
          f"cells final {s['n_cells']}, max {max_cells(d)}, "
          f"{s['n_steps']} steps, wall {s['wall_time']:.1f} s")
if len(out) == 2:
    a, u = out["sedov_amr"], out["sedov_uniform"]
    print(f"radius AMR / uniform = {a[0] / u[0]:.4f} "
          f"(deviation {100 * abs(a[0] / u[0] - 1):.2f} %), "
          f"cells AMR / uniform: final {a[1] / u[1]:.3f}, max {a[2] / u[1]:.3f}")
PY
