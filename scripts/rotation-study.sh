#!/usr/bin/env bash
# The models turned away from their axes, meshed with every default (--axes auto: turned back
# into the frame a polycube fits best) and with --axes given (the turned axes kept): how each
# run ended. Usage: bash scripts/rotation-study.sh [DEGREES AX AY AZ] (default 30 about (1,2,3));
# MODELS="Data/spot.obj ..." picks the models. Outputs in build/rotation-study/.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POLYCUBE_BUILD_DIR:-$here/build}"
[ -x "$build/bin/polycube" ] || POLYCUBE_BUILD_TARGETS=polycube bash "$here/scripts/build.sh"
degrees="${1:-30}" ax="${2:-1}" ay="${3:-2}" az="${4:-3}"
corpus="$here/../shared/data/corpus"
models=${MODELS:-"$here/Data/mambo_B0.obj $here/Data/fandisk.obj $here/Data/spot.obj $here/Data/rocker-arm.obj $corpus/B45.obj $corpus/ModeleCAD4.obj $corpus/M1.obj"}
out="$build/rotation-study"
mkdir -p "$out"
echo "| model | turn | axes | exit | attempts | hexes | min / mean SJ | inverted | Hausdorff | seconds |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for model in $models; do
  [ -f "$model" ] || continue
  name="$(basename "${model%.*}")"
  turned="$out/${name}_turned.obj"
  pvpython "$here/scripts/rotation-study-turn.py" "$model" "$turned" "$degrees" "$ax" "$ay" "$az" > /dev/null 2>&1
  for axes in auto given; do
    dir="$out/${name}_$axes"
    rm -rf "$dir"
    start=$(date +%s.%N)
    status=0
    "$build/bin/polycube" run "$turned" -o "$dir" --axes "$axes" > "$dir.log" 2>&1 || status=$?
    seconds=$(echo "$(date +%s.%N) - $start" | bc)
    /usr/bin/python3 - "$dir/${name}_turned_report.json" "$name" "$degrees° about ($ax, $ay, $az)" "$axes" "$status" "$seconds" <<'PY'
import json, sys
path, name, turn, axes, status, seconds = sys.argv[1:]
try:
    r = json.load(open(path))
except (OSError, ValueError):
    r = {}
h = r.get("hexes", {})
attempts = len(r.get("search", {}).get("attempts", []))
best = r.get("search", {}).get("best_attempt", 0)
angle = r.get("axes", {}).get("angle_degrees")
turned = r.get("axes", {}).get("turned")
label = axes + (" (turned %.1f°)" % angle if turned else "")
if h:
    print("| %s | %s | %s | %s | %d of %d | %s | %.3f / %.3f | %s | %.2f %% | %.1f |" % (
        name, turn, label, status, best, attempts, format(h["count"], ","), h["min_scaled_jacobian"],
        h["mean_scaled_jacobian"], h["inverted"], 100 * h["relative_hausdorff"], float(seconds)))
else:
    print("| %s | %s | %s | %s | %d | – | – | – | – | %.1f |" % (name, turn, label, status, attempts, float(seconds)))
PY
  done
done
