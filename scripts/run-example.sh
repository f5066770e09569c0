#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, and runs the pipeline on a
# bundled model, writing its outputs and a picture to ./out (or $1 $2: model, output folder).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POLYCUBE_BUILD_DIR:-$here/build}"
model="${1:-$here/Data/fandisk.obj}"
out="${2:-$here/out}"
bash "$here/scripts/setup.sh"
bash "$here/scripts/build.sh"
mkdir -p "$out"
name="$(basename "${model%.*}")"
"$build/bin/polycube" label "$model" -o "$out/${name}_labeled.vtp"
runner=()
if [ -z "${DISPLAY:-}" ]; then
  runner=(xvfb-run -a -s "-screen 0 1280x1024x24")
fi
"${runner[@]}" pvpython "$here/scripts/render.py" --plugin "$(find "$build" -name PolycubePlugin.so | head -n 1)" \
  "$out/${name}_labeled.vtp" "$out/${name}_labels.png"
echo "outputs in $out: ${name}_labeled.vtp, ${name}_labels.png"
