#!/usr/bin/env bash
# Configures and builds Polycube (Release) in ./build, or in $POLYCUBE_BUILD_DIR. Extra arguments
# go to the CMake configure step. POLYCUBE_BUILD_TARGETS (space-separated) builds only those
# targets and what they need; by default everything, tests and benchmarks included.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POLYCUBE_BUILD_DIR:-$here/build}"
jobs="${POLYCUBE_JOBS:-$(nproc)}"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON "$@"
targets=()
for target in ${POLYCUBE_BUILD_TARGETS:-}; do
  targets+=(--target "$target")
done
cmake --build "$build" -j "$jobs" "${targets[@]}"
