#!/usr/bin/env bash
# Runs every benchmark (medians of repeated runs) of a built tree and prints their tables.
#   bash scripts/bench.sh [build-dir]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-${POLYCUBE_BUILD_DIR:-$here/build}}"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/{print $2}') GiB"
for bench in "$build"/bin/Bench*; do
  [ -x "$bench" ] || continue
  echo
  echo "== $(basename "$bench")"
  "$bench"
done
