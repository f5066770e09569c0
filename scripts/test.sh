#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs every test; then the
# sanitizer stage (scripts/sanitize.sh: core + tests under ASan/LSan/UBSan in build-asan/).
# POLYCUBE_SKIP_SANITIZERS=1 skips that stage.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POLYCUBE_BUILD_DIR:-$here/build}"
bash "$here/scripts/setup.sh"
bash "$here/scripts/build.sh"
# Rendering tests need an X display: run them under a virtual one when none is set.
runner=()
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
  runner=(xvfb-run -a -s "-screen 0 1280x1024x24")
fi
# Two phases: everything that does not render, then the ParaView tests that draw on the virtual
# display (labels python, integration). Those take turns on the display, and each may run up to
# three times: on this kind of VM about 1 in 5 pvpython/paraview launches fails to open the
# virtual display inside VTK ("bad X server connection", measured 2026-12-13: 7/10 sphere
# renders on one Xvfb, 8/10 with a fresh Xvfb each; a plain XOpenDisplay from Python succeeded
# 20/20), an infrastructure fault, not a product one. A real failure fails three times.
"${runner[@]}" ctest --test-dir "$build" --output-on-failure -j "$(nproc)" --timeout 1200 -LE "python|integration"
"${runner[@]}" ctest --test-dir "$build" --output-on-failure -j "$(nproc)" --timeout 1200 -L "python|integration" \
  --repeat until-pass:3
if [ "${POLYCUBE_SKIP_SANITIZERS:-0}" != 1 ]; then
  bash "$here/scripts/sanitize.sh"
fi
