#!/usr/bin/env bash
# Runs the libFuzzer targets for SECONDS each (default 600):  bash scripts/fuzz.sh 600 [TARGET...]
# Builds the core with clang, libFuzzer, ASan and UBSan in ./build-fuzz (or $POLYCUBE_FUZZ_BUILD_DIR),
# installing clang and libclang-rt-14-dev first if they are missing (scripts/setup.sh --fuzz).
# The working corpus grows in build-fuzz/corpus/TARGET (seeded from Testing/Fuzz/corpus/TARGET);
# crashing inputs are written to build-fuzz/artifacts/. Exit status 1 when a target crashed.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POLYCUBE_FUZZ_BUILD_DIR:-$here/build-fuzz}"
jobs="${POLYCUBE_JOBS:-$(nproc)}"
seconds="${1:-600}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(FuzzMeshValidation FuzzCornerClassification)

bash "$here/scripts/setup.sh" --fuzz
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=ON \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DPOLYCUBE_CORE_ONLY=ON -DPOLYCUBE_SANITIZE=ON -DPOLYCUBE_FUZZ=ON >/dev/null
cmake --build "$build" -j "$jobs" --target "${targets[@]}"
mkdir -p "$build/artifacts"
export ASAN_OPTIONS="detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
status=0
for target in "${targets[@]}"; do
  corpus="$build/corpus/$target"
  mkdir -p "$corpus"
  cp -n "$here/Testing/Fuzz/corpus/$target/"* "$corpus/" 2>/dev/null || true
  echo "== $target for $seconds s"
  if ! "$build/bin/$target" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" "$corpus" \
      2> >(tee "$build/$target.log" | grep -E "^#[0-9]+ *(DONE|pulse)|ERROR|SUMMARY|stat::" >&2); then
    echo "$target: crashed, see $build/$target.log and $build/artifacts/" >&2
    status=1
  fi
done
exit $status
