#!/usr/bin/env bash
# Regenerates Documentation/images/<model>_<stage>.png for every pipeline stage and the state
# Documentation/polycube_pipeline.pvsm, with pvpython under a virtual X server. Builds first when
# the build ($POLYCUBE_BUILD_DIR or ./build) has no plugin. Extra arguments go to
# scripts/pictures.py (e.g. --stages labels --model rocker-arm.obj).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POLYCUBE_BUILD_DIR:-$here/build}"
plugin="$(find "$build" -path "$build/install" -prune -o -name PolycubePlugin.so -print 2>/dev/null | head -n 1)"
if [ -z "$plugin" ]; then
  bash "$here/scripts/build.sh"
  plugin="$(find "$build" -path "$build/install" -prune -o -name PolycubePlugin.so -print | head -n 1)"
fi
package="$(dirname "$(find "$build" -path "$build/install" -prune -o -path '*/polycube/__init__.py' -print | head -n 1)")"
runner=()
if [ -z "${DISPLAY:-}" ]; then
  runner=(xvfb-run -a -s "-screen 0 1280x1024x24")
fi
export PYTHONPATH="$(dirname "$package")${PYTHONPATH:+:$PYTHONPATH}"
"${runner[@]}" pvpython "$here/scripts/pictures.py" --plugin "$plugin" --data "$here/Data" \
  --images "$here/Documentation/images" "$@"
"${runner[@]}" pvpython "$here/scripts/pictures.py" --plugin "$plugin" --data "$here/Data" \
  --state "$here/Documentation/polycube_pipeline.pvsm"
