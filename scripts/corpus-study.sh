#!/usr/bin/env bash
# Runs `polycube run` with every default on the field corpus (../shared/data/corpus) and the
# bundled models (Data/), and prints the table of how each ended; extra arguments go to
# scripts/corpus-study.py (e.g. --models M1.obj,B45.obj, --timeout 300,
# --update-doc Documentation/results.md). Builds first when there is no build.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POLYCUBE_BUILD_DIR:-$here/build}"
[ -x "$build/bin/polycube" ] || POLYCUBE_BUILD_TARGETS=polycube bash "$here/scripts/build.sh"
exec /usr/bin/python3 "$here/scripts/corpus-study.py" --polycube "$build/bin/polycube" "$@"
