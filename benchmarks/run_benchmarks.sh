#!/usr/bin/env bash
# Throughput of regolith against deal.II's step-67 on the same cases, same
# machine, same MPI ranks, same RK scheme (5-stage order-4 low storage) and
# number of steps:
#   vortex2d: 2D isentropic vortex, degree 5, 128^2 cells, 2,359,296 DoFs
#             (benchmarks/isentropic_vortex_p5.prm, step-67 test case 0)
#   vortex3d: 3D vortex tube, degree 3, 16^3 cells, 1,310,720 DoFs
#             (benchmarks/isentropic_vortex_3d_p3.prm)
# step-67 comes from Debian's libdeal.ii-doc, patched only in its run
# parameters (benchmarks/patch_step67.py) and built twice: as shipped and
# with the SIMD treatment regolith uses (cmake/simd.cmake), in
# build-step67-{stock,simd}-<dim>d-p<degree>/. regolith runs from build/
# (the default REGOLITH_SIMD=auto; configured and built if missing), and,
# with CODES including regolith-plain, from build-plain/ (REGOLITH_SIMD=off).
# Prints DoF*stages/s, the ratios and peak RSS/DoF; results and the table
# in benchmark_results/np<RANKS>/.
#
# Usage: benchmarks/run_benchmarks.sh            (all cases)
# Environment: RANKS (2), STEPS (20), REPEAT (1; the table shows the fastest
#              of the runs of each code), CASES ("vortex2d vortex3d"),
#              CODES ("step67 step67-simd regolith"; add regolith-plain,
#              and regolith-cell: build/ with Cell-centric stages = true),
#              APPEND (set: keep the rows of earlier calls in the table)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
ranks=${RANKS:-2}
steps=${STEPS:-20}
cases=${CASES:-"vortex2d vortex3d"}
codes=${CODES:-"step67 step67-simd regolith"}
jobs=${JOBS:-2}
repeats=${REPEAT:-1}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
step67_src=/usr/share/doc/libdeal.ii-doc/examples/step-67/step-67.cc
case " $codes " in
  *" step67"*) "$top/scripts/install_dependencies.sh" --benchmarks ;;
esac
out="$top/benchmark_results/np$ranks"
mkdir -p "$out"
table="$out/table.txt"
[ -n "${APPEND:-}" ] || : > "$out/rows.txt"

# case -> prm, step-67 dimension, degree, global refinements
case_setup() {
  case $1 in
    vortex2d) prm=isentropic_vortex_p5.prm; dim=2; degree=5; refinements=5 ;;
    vortex3d) prm=isentropic_vortex_3d_p3.prm; dim=3; degree=3; refinements=2 ;;
    *) echo "unknown case $1" >&2; exit 1 ;;
  esac
}

# ccache speeds up rebuilds where it is installed; it is not required.
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

build_regolith() { # <build dir> <REGOLITH_SIMD>: configure if new, make
  mkdir -p "$1"
  if [ ! -f "$1/CMakeCache.txt" ]; then
    cmake -S "$top" -B "$1" -DCMAKE_BUILD_TYPE=Release \
      "${launcher[@]}" -DREGOLITH_SIMD="$2" > "$1/benchmark-build.log" 2>&1
  fi
  cmake --build "$1" --target regolith -j "$jobs" >> "$1/benchmark-build.log" 2>&1 ||
    { tail -30 "$1/benchmark-build.log"; exit 1; }
}

build_step67() { # <build dir> <REGOLITH_SIMD> ; uses dim degree refinements
  if [ ! -f "$step67_src" ]; then
    echo "step-67 not found: apt-get install libdeal.ii-doc" >&2; exit 1
  fi
  mkdir -p "$1"
  python3 "$top/benchmarks/patch_step67.py" "$step67_src" "$1/step-67.cc.new" \
    "$dim" "$degree" "$refinements"
  # Keep the timestamp (and ccache) when nothing changed.
  cmp -s "$1/step-67.cc.new" "$1/step-67.cc" || mv "$1/step-67.cc.new" "$1/step-67.cc"
  rm -f "$1/step-67.cc.new"
  cmake -S "$top/benchmarks/step67" -B "$1" -DCMAKE_BUILD_TYPE=Release \
    "${launcher[@]}" -DSTEP67_SOURCE="$1/step-67.cc" \
    -DSTEP67_DIMENSION="$dim" -DREGOLITH_SIMD="$2" > "$1/benchmark-build.log" 2>&1
  cmake --build "$1" -j "$jobs" >> "$1/benchmark-build.log" 2>&1 || { tail -30 "$1/benchmark-build.log"; exit 1; }
}

run_regolith() { # <code> <exe> [extra --set argument]
  local dir="$out/${case}_$1"
  local extra=()
  [ $# -lt 3 ] || extra=(--set "$3")
  mkdir -p "$dir"
  rm -f "$dir/rss"
  mpirun -np "$ranks" python3 "$top/benchmarks/measure_rss.py" "$dir/rss" \
    "$2" "$top/benchmarks/$prm" "${extra[@]}" \
    --set "Time stepping/Maximum number of steps=$steps" \
    --set "Output/Output directory=$dir" > "$dir/log" 2>&1 ||
    { tail -20 "$dir/log"; exit 1; }
  python3 - "$dir" "$1" "$case" "$(uptime | sed 's/.*load average: //')" \
    >> "$out/rows.txt" <<'PY'
import json, sys
d, code, case, load = sys.argv[1:5]
s = json.load(open(d + "/summary.json"))
rss = sum(int(l.split()[1]) for l in open(d + "/rss")) * 1024
print(case, code, s["n_dofs"], s["n_steps"], s["n_rk_stages"],
      s["time_stepping_time"], rss, load.replace(" ", ""))
PY
}

run_step67() { # <code> <exe>
  local dir="$out/${case}_$1"
  mkdir -p "$dir"
  rm -f "$dir/rss"
  (cd "$dir" && STEP67_STEPS=$steps mpirun -np "$ranks" -x STEP67_STEPS python3 "$top/benchmarks/measure_rss.py" \
    "$dir/rss" "$2" > "$dir/log" 2>&1) || { tail -20 "$dir/log"; exit 1; }
  python3 - "$dir" "$1" "$case" "$(uptime | sed 's/.*load average: //')" \
    >> "$out/rows.txt" <<'PY'
import re, sys
d, code, case, load = sys.argv[1:5]
log = open(d + "/log").read()
dofs = int(re.search(r"Number of degrees of freedom: ([\d,.' ]+)", log)
           .group(1).strip().replace(",", "").replace(".", "")
           .replace("'", "").replace(" ", ""))
steps = int(re.search(r"Benchmark: (\d+) steps", log).group(1))
# TimerOutput wall-time statistics: | name | calls | min | rank | avg | ...
line = next(l for l in log.splitlines() if "rk time stepping total" in l)
times = re.findall(r"(\d+(?:\.\d+)?(?:e[-+]?\d+)?)s", line)
rk_time = float(times[1])  # average over the ranks
rss = sum(int(l.split()[1]) for l in open(d + "/rss")) * 1024
print(case, code, dofs, steps, 5, rk_time, rss, load.replace(" ", ""))
PY
}

# Build everything a case needs first, then run the codes in turn, REPEAT
# times (interleaved, so that a change of the machine's load hits all).
for case in $cases; do
  case_setup "$case"
  for code in $codes; do
    case $code in
      step67) build_step67 "$top/build-step67-stock-${dim}d-p$degree" off ;;
      step67-simd) build_step67 "$top/build-step67-simd-${dim}d-p$degree" auto ;;
      regolith-plain) build_regolith "$top/build-plain" off ;;
      regolith | regolith-cell) build_regolith "$top/build" auto ;;
    esac
  done
  for repeat in $(seq "$repeats"); do
    for code in $codes; do
      echo "== $case: $code, run $repeat ($(uptime | sed 's/.*load average: /load /'))"
      case $code in
        step67) run_step67 "$code" "$top/build-step67-stock-${dim}d-p$degree/step-67" ;;
        step67-simd) run_step67 "$code" "$top/build-step67-simd-${dim}d-p$degree/step-67" ;;
        regolith-plain) run_regolith "$code" "$top/build-plain/regolith" ;;
        regolith) run_regolith "$code" "$top/build/regolith" ;;
        regolith-cell) run_regolith "$code" "$top/build/regolith" \
          "Discretization/Cell-centric stages=true" ;;
      esac
      tail -1 "$out/rows.txt"
    done
  done
done

python3 - "$out/rows.txt" "$ranks" > "$table" <<'PY'
import collections, sys
rows = [l.split() for l in open(sys.argv[1]) if l.strip()]
by_case = collections.OrderedDict()
for case, code, dofs, steps, stages, t, rss, load in rows:
    old = by_case.setdefault(case, {}).get(code)
    if old is None or float(t) < old[3]:
        n = (old[6] if old else 0) + 1
        by_case[case][code] = (int(dofs), int(steps), int(stages), float(t),
                               int(rss), load, n)
    else:
        by_case[case][code] = old[:6] + (old[6] + 1,)
print(f"{sys.argv[2]} MPI ranks; DoF*stages/s = DoFs x RK stages x steps / "
      "RK wall time (fastest of the runs); RSS = peak resident memory "
      "summed over the ranks; load = uptime's at that run")
print(f"{'case':9} {'code':15} {'DoFs':>9} {'steps':>5} {'RK time/s':>9} "
      f"{'DoF*stages/s':>12} {'regolith/it':>11} {'RSS/DoF [B]':>11} runs  load(1,5,15 min)")
for case, codes in by_case.items():
    ref = codes.get("regolith")
    for code, (dofs, steps, stages, t, rss, load, n) in codes.items():
        thr = dofs * stages * steps / t
        ratio = (ref[0] * ref[2] * ref[1] / ref[3]) / thr if ref else float("nan")
        print(f"{case:9} {code:15} {dofs:9d} {steps:5d} {t:9.3f} {thr:12.4e} "
              f"{ratio:11.2f} {rss / dofs:11.0f} {n:4d}  {load}")
PY
echo
cat "$table"
