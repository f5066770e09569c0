#!/usr/bin/env bash
# Pipeline benchmark: per model and stage, median wall time and peak memory of N runs.
#   bash scripts/bench-pipeline.sh [--runs N] [--models mambo_B0,spot] [--output DIR] [--plots DIR]
# Uses Debian's Python (matplotlib for the plots); see scripts/bench-pipeline.py.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exec /usr/bin/python3 "$here/scripts/bench-pipeline.py" --build "${POLYCUBE_BUILD_DIR:-$here/build}" "$@"
