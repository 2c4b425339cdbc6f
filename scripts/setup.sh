#!/usr/bin/env bash
# Fresh Debian 12 machine: install what is missing, build, run the default.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/scripts/install_dependencies.sh"
"$top/scripts/build.sh"
cd "$top"
build/regolith parameter_files/default.prm
echo "Open $top/output/solution.pvd in ParaView."
