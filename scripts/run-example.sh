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
bash "$here/scripts/build.sh"
mkdir -p "$out"
name="$(basename "${model%.*}")"
"$build/bin/polycube" run "$model" -o "$out"
runner=()
if [ -z "${DISPLAY:-}" ]; then
  runner=(xvfb-run -a -s "-screen 0 1280x1024x24")
fi
"${runner[@]}" pvpython "$here/scripts/render.py" "$out/${name}_hexes.vtu" "$out/${name}_hexes.png" \
  --array ScaledJacobian --edges
"${runner[@]}" pvpython "$here/scripts/render.py" "$out/${name}_optimized.vtp" "$out/${name}_labels.png"
echo "outputs in $out: ${name}_*.vtp/.vtu, ${name}_report.json, ${name}_hexes.png (hex mesh by scaled Jacobian), ${name}_labels.png"
