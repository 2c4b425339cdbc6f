#!/usr/bin/env bash
# Configures (Release) and builds regolith in build/.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=Release > "$top/build.log" 2>&1 || { cat "$top/build.log"; exit 1; }
cmake --build "$top/build" --target regolith -j "$jobs" >> "$top/build.log" 2>&1 || { tail -50 "$top/build.log"; exit 1; }
echo "Built $top/build/regolith"
