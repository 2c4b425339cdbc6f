#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite with ctest.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/scripts/install_dependencies.sh"
"$top/scripts/build.sh"
cd "$top/build"
# Compile the test programs first, in parallel, so that ctest's runs do not
# race to build them.
test_programs=$(make help | sed -n 's/^\.\.\. \(tests\.[^ ]*\.release\)$/\1/p')
if [ -n "$test_programs" ]; then
  make -j "$(nproc)" $test_programs > "$top/build/tests-build.log" 2>&1 || { tail -50 "$top/build/tests-build.log"; exit 1; }
fi
# MPI tests run as root in CI and on the development machines.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
ctest --output-on-failure -j "$(nproc)"
