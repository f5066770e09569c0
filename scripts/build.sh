#!/usr/bin/env bash
# Configures and builds Polycube (Release) in ./build, or in $POLYCUBE_BUILD_DIR.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POLYCUBE_BUILD_DIR:-$here/build}"
jobs="${POLYCUBE_JOBS:-$(nproc)}"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON "$@"
cmake --build "$build" -j "$jobs"
