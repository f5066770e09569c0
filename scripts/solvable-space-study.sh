#!/usr/bin/env bash
# Solvable-space study (traditional criterion vs validity theorem) of every bundled model;
# regenerates its table in Documentation/results.md.
#   bash scripts/solvable-space-study.sh [--models spot,mambo_B0] [--output DIR]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exec /usr/bin/python3 "$here/scripts/solvable-space-study.py" --build "${POLYCUBE_BUILD_DIR:-$here/build}" \
  --update-doc "$here/Documentation/results.md" "$@"
