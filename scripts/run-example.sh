#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, runs the whole pipeline on a
# bundled model and writes every stage's output, report.json and pictures to ./out
#   bash scripts/run-example.sh [MODEL [OUTDIR]]        (default: Data/mambo_B0.obj, ./out)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POLYCUBE_BUILD_DIR:-$here/build}"
model="${1:-$here/Data/mambo_B0.obj}"
out="${2:-$here/out}"
bash "$here/scripts/setup.sh"
# Only what this command runs and what a user opens next: the command-line tool and the ParaView
# plugin (the tests are built by scripts/test.sh).
POLYCUBE_BUILD_TARGETS="polycube PolycubePlugin" bash "$here/scripts/build.sh"
mkdir -p "$out"
name="$(basename "${model%.*}")"
# Exit status 3: the mesh is written but fails a quality gate (the pictures show it anyway).
status=0
"$build/bin/polycube" run "$model" -o "$out" || status=$?
if [ "$status" -ne 0 ] && [ "$status" -ne 3 ]; then
  exit "$status"
fi
runner=()
if [ -z "${DISPLAY:-}" ]; then
  runner=(xvfb-run -a -s "-screen 0 1280x1024x24")
fi
# Up to three tries per picture: on some virtual machines about 1 in 5 pvpython launches cannot
# open the virtual display ("bad X server connection"); a real failure fails three times.
render() {
  for attempt in 1 2 3; do
    "${runner[@]}" pvpython "$here/scripts/render.py" "$@" && return 0
    echo "run-example: rendering failed (attempt $attempt of 3)"
  done
  return 1
}
render "$out/${name}_hexes.vtu" "$out/${name}_hexes.png" --array ScaledJacobian --edges
render "$out/${name}_optimized.vtp" "$out/${name}_labels.png"
echo "outputs in $out: ${name}_*.vtp/.vtu, ${name}_report.json, ${name}_hexes.png (hex mesh by scaled Jacobian), ${name}_labels.png"
if [ "$status" -eq 3 ]; then
  echo "the hex mesh fails a quality gate (see ${name}_report.json, \"quality_gates\")"
fi
exit "$status"
