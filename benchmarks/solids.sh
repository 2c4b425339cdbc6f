#!/usr/bin/env bash
# Cost of the full solid physics (three materials, strength, porosity,
# breakage; issue 13 goal: at most 3x the Euler stage per DoF*stage): the
# same 2D mesh, degree, scheme, flux and limiters, the same run, one after
# the other, REPEAT times each (default 3, the fastest counts).
# Prints DoF*stages/s of both (summary.json), their ratio per DoF*stage
# (DoFs of all components), and peak RSS per DoF.
# Usage: benchmarks/solids.sh   Environment: RANKS (2), REPEAT (3)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
ranks=${RANKS:-2}
repeats=${REPEAT:-3}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
exe="$top/build/regolith"
[ -x "$exe" ] || { echo "build regolith first (build/regolith)" >&2; exit 1; }
cd "$top"
best() { # <prm> -> fastest throughput and its RSS per DoF
  local prm=$1 best=0 rss=0
  for _ in $(seq "$repeats"); do
    local dir
    dir=$(sed -n 's/^ *set Output directory *= *//p' "$prm")
    rm -rf "$dir"
    /usr/bin/time -f "%M" -o /tmp/regolith_rss.$$ \
      mpirun -np "$ranks" "$exe" "$prm" > /dev/null
    local t
    t=$(/usr/bin/python3 -c "import json,sys; print(json.load(open('$dir/summary.json'))['throughput'])")
    local n
    n=$(/usr/bin/python3 -c "import json,sys; print(json.load(open('$dir/summary.json'))['n_dofs'])")
    if /usr/bin/python3 -c "import sys; sys.exit(0 if $t > $best else 1)"; then
      best=$t
      rss=$(/usr/bin/python3 -c "print($(cat /tmp/regolith_rss.$$) * 1024 / $n)")
    fi
  done
  echo "$best $rss"
}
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
