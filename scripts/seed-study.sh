#!/usr/bin/env bash
# Seed study: end-to-end figures of every model for several I-GA seeds (see scripts/seed-study.py).
#   bash scripts/seed-study.sh [--seeds 1,2,3,4,5] [--models spot,fandisk] [--output DIR]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exec /usr/bin/python3 "$here/scripts/seed-study.py" --build "${POLYCUBE_BUILD_DIR:-$here/build}" "$@"
