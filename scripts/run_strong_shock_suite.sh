#!/usr/bin/env bash
# Runs the strong-shock suite (issue 3): every case of parameter_files at
# degrees 1-3, refinement studies against the exact solutions and the fine
# references; table in ${WORK:-/tmp/regolith_strong_shocks}/results.md.
# Usage: scripts/run_strong_shock_suite.sh [options of run_strong_shock_suite.py]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
exec /usr/bin/python3 "$top/scripts/run_strong_shock_suite.py" "$@"
