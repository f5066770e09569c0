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
export PYTHONPATH="$(dirname "$package")${PYTHONPATH:+:$PYTHONPATH}"
export POLYCUBE_HERE="$here" POLYCUBE_PLUGIN="$plugin"
# Each pvpython run is tried up to 3 times: on this kind of VM about 1 in 5 pvpython launches
# fails to open the virtual display inside VTK ("bad X server connection"; a plain XOpenDisplay
# from Python never does), and the pictures are idempotent.
render='tries() { for attempt in 1 2 3; do "$@" && return 0; done; return 1; }
  pictures() { pvpython "$POLYCUBE_HERE/scripts/pictures.py" --plugin "$POLYCUBE_PLUGIN" --data "$POLYCUBE_HERE/Data" "$@"; }
  tries pictures --images "$POLYCUBE_HERE/Documentation/images" "$@" &&
  tries pictures --state "$POLYCUBE_HERE/Documentation/polycube_pipeline.pvsm"'
if [ -n "${DISPLAY:-}" ]; then
  bash -c "$render" render "$@"
else
  xvfb-run -a -s "-screen 0 1280x1024x24" bash -c "$render" render "$@"
fi
