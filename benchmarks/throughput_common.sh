# Shared by benchmarks/multimaterial.sh and benchmarks/solids.sh (sourced):
# best <prm> runs a case REPEAT times on RANKS ranks and prints the fastest
# throughput (summary.json) and that run's peak RSS per DoF.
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
