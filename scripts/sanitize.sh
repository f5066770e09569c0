#!/usr/bin/env bash
# The sanitizer stage: builds the VTK-free core, its tests and the fuzz smoke runs
# with AddressSanitizer + LeakSanitizer + UBSan (-DPOLYCUBE_CORE_ONLY=ON -DPOLYCUBE_SANITIZE=ON)
# in ./build-asan (or $POLYCUBE_ASAN_BUILD_DIR) and runs them. Called by scripts/test.sh.
# Skipped here (they run in the main stage; see Documentation/Reliability.md): tests with a
# wall-time assertion, and the few that take over 30 s under ASan while repeating code that
# other tests of this stage cover (ValidityFuzz: 1000 labelings per model; the fuzz smoke runs
# and the ground-truth tests exercise the same classifier).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POLYCUBE_ASAN_BUILD_DIR:-$here/build-asan}"
jobs="${POLYCUBE_JOBS:-$(nproc)}"
start=$(date +%s)
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=ON \
  -DPOLYCUBE_CORE_ONLY=ON -DPOLYCUBE_SANITIZE=ON -DPOLYCUBE_FUZZ_SMOKE_SECONDS=10 >/dev/null
cmake --build "$build" -j "$jobs"
built=$(date +%s)
# detect_leaks: gcc's libasan contains LeakSanitizer, nothing else to install. halt_on_error:
# the first UBSan report fails the test (the code is also built with -fno-sanitize-recover).
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
slow='SurfaceRemesher\.FandiskStaysCloseAndWellShaped|ValidityFuzz\.|SurfaceRemesher\.GenusOneOrganicModel|EndToEnd\.FandiskHexesAt12000|EndToEnd\.FandiskMapIsInjective|EndToEnd\.SpotHexMesh'
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 900 -E "$slow"
end=$(date +%s)
echo "sanitizer stage: build $((built - start)) s, tests $((end - built)) s"
