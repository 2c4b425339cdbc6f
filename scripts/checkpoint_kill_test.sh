#!/usr/bin/env bash
# Kill-and-resume test of checkpoint/restart: runs a case (2D isentropic
# vortex, degree 3, a checkpoint every step, so that kills often land while
# one is being written) once without interruption, then again killed with
# SIGKILL after a random 0.3-2 s, resumed with Checkpointing/Resume = true,
# killed again, ... (KILLS times), and finally let finish. The killed run's
# statistics.csv, line probes, field series and final checkpoint must be
# byte-identical to the uninterrupted run's.
# Usage: scripts/checkpoint_kill_test.sh [KILLS] (default 8); REGOLITH=path
# to the executable (default build/regolith).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
exe=${REGOLITH:-$top/build/regolith}
kills=${1:-8}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
cat > case.prm <<'PRM'
set Dimension = 2
subsection Geometry
  set Global refinements = 3
  subsection Box
    set Lower corner = 0, 0
    set Upper corner = 10, 10
    set Subdivisions = 2, 2
  end
end
subsection Initial conditions
  set Type = isentropic vortex
end
subsection Boundary conditions
  set Types = 0: periodic, 1: periodic, 2: periodic, 3: periodic
end
subsection Discretization
  set Polynomial degree = 3
end
subsection Time stepping
  set End time = 2
end
subsection Output
  set Screen output = quiet
  set Output interval = 0.25
  set Statistics interval = 3
  subsection Line probe
    set Number of points = 21
    set Start point = 0, 5
    set End point = 10, 5
  end
end
subsection Checkpointing
  set Interval = 1
end
PRM

start=$(date +%s.%N)
"$exe" case.prm --set "Output/Output directory=straight"
echo "uninterrupted run: $(echo "$(date +%s.%N) - $start" | bc) s"

resume=false
for ((k = 0; k < kills; ++k)); do
  delay=$(awk -v s=$RANDOM 'BEGIN { srand(s); printf "%.2f", 0.3 + 1.7 * rand() }')
  status=0
  timeout -s KILL "$delay" "$exe" case.prm \
    --set "Output/Output directory=killed" \
    --set "Checkpointing/Resume=$resume" 2> stderr.txt || status=$?
  step=$(ls killed/checkpoints 2>/dev/null | grep -v tmp | tail -1 || true)
  echo "run $k: killed after $delay s (status $status), newest checkpoint: ${step:-none}," \
       "leftover .tmp: $(ls killed/checkpoints 2>/dev/null | grep -c tmp || true)"
  if [ "$status" -eq 0 ]; then break; fi
  # Before the first complete checkpoint there is nothing to resume from.
  if [ -n "$step" ]; then resume=true; fi
done
"$exe" case.prm --set "Output/Output directory=killed" \
  --set "Checkpointing/Resume=$resume"

failed=0
final=$(ls straight/checkpoints | tail -1)
for file in statistics.csv solution.pvd $(cd straight && ls line_probe_*.csv) \
            $(cd straight/checkpoints/"$final" && ls | sed "s|^|checkpoints/$final/|"); do
  if ! cmp -s "straight/$file" "killed/$file"; then
    echo "differs: $file"
    failed=1
  fi
done
if [ "$failed" -eq 0 ]; then
  echo "killed and resumed run identical to the uninterrupted one" \
       "($(wc -l < straight/statistics.csv) statistics lines, final $final)"
fi
exit $failed
