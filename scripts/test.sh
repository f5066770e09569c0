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
"${runner[@]}" ctest --test-dir "$build" --output-on-failure -j "$(nproc)" --timeout 1200
if [ "${POLYCUBE_SKIP_SANITIZERS:-0}" != 1 ]; then
  bash "$here/scripts/sanitize.sh"
fi
