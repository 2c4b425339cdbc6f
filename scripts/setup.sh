#!/usr/bin/env bash
# Fresh Debian 12 machine: install what is missing, build, run the default
# (a coarse version of the paper's impact, parameter_files/default.prm) on
# every core and draw its porosity change.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/scripts/install_dependencies.sh"
"$top/scripts/build.sh"
cd "$top"
# Open MPI refuses root unless told (containers, CI).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun -np "$(nproc)" build/regolith parameter_files/default.prm
/usr/bin/python3 scripts/plot_impact_rz.py --single output 0.1 \
  output/porosity_change.png
echo "Figure: $top/output/porosity_change.png; fields: $top/output/solution.pvd"
echo "(ParaView); time series: $top/output/statistics.csv"
