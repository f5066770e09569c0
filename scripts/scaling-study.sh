#!/usr/bin/env bash
# Scaling study: mambo_B0 remeshed to ~5k..320k triangles, seconds per stage, log-log exponents.
#   bash scripts/scaling-study.sh [--sizes 5000,20000,80000,320000] [--model mambo_B0] [--output DIR]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exec /usr/bin/python3 "$here/scripts/scaling-study.py" --build "${POLYCUBE_BUILD_DIR:-$here/build}" "$@"
