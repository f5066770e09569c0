#!/usr/bin/env bash
# Bit-for-bit comparison of the pipeline's outputs before and after a change that must not
# change them (a refactoring, a speed-up):
#   bash scripts/compare-outputs.sh write DIR       runs `polycube run` with every default on the
#                                                   bundled models into DIR/<model>/
#   bash scripts/compare-outputs.sh compare REF DIR compares two such folders (labels, tets,
#                                                   hexes, every array, run tables, report
#                                                   figures; timings left out); exit 1 on any
#                                                   difference
#   bash scripts/compare-outputs.sh check REF       write into a temporary folder, then compare
# POLYCUBE_COMPARE_MODELS (default "fandisk spot rocker-arm mambo_B0") picks the models; the CLI
# is $POLYCUBE_BUILD_DIR/bin/polycube (default build/).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POLYCUBE_BUILD_DIR:-$here/build}"
models="${POLYCUBE_COMPARE_MODELS:-fandisk spot rocker-arm mambo_B0}"

write() {
  local dir="$1"
  mkdir -p "$dir"
  for model in $models; do
    rm -rf "${dir:?}/$model"
    "$build/bin/polycube" run "$here/Data/$model.obj" -o "$dir/$model" > "$dir/$model.log" 2>&1 ||
      echo "compare-outputs: polycube run $model exited $? (see $dir/$model.log)"
    tail -n 1 "$dir/$model.log"
  done
}

case "${1:-}" in
  write) write "$2" ;;
  compare) pvpython "$here/scripts/compare-outputs.py" "$2" "$3" ;;
  check)
    tmp="$(mktemp -d)"
    write "$tmp"
    pvpython "$here/scripts/compare-outputs.py" "$2" "$tmp"
    ;;
  *) sed -n '2,13p' "${BASH_SOURCE[0]}"; exit 2 ;;
esac
