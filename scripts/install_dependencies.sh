#!/usr/bin/env bash
# Installs the Debian 12 packages regolith needs (run as root). Does nothing
# if they are all present. With --benchmarks also libdeal.ii-doc, whose
# step-67 benchmarks/run_benchmarks.sh builds.
set -euo pipefail
packages="libdeal.ii-dev cmake g++ make numdiff openmpi-bin python3-numpy python3-matplotlib"
if [ "${1:-}" = "--benchmarks" ]; then
  packages="$packages libdeal.ii-doc"
fi
missing=""
for p in $packages; do
  dpkg -s "$p" > /dev/null 2>&1 || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "Installing:$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends $missing
fi
