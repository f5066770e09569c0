#!/usr/bin/env bash
# Writes the bad-input corpus (Testing/Reliability/BadCorpus.cxx) as files, by default into
# Testing/Data/bad/ (the committed copy, for opening in ParaView) or into the given folder:
#   bash scripts/make-bad-corpus.sh [OUTDIR]
# Needs the full build (scripts/build.sh): the generator is build/bin/polycube-make-bad-corpus.
# ctest writes its own copy into the build tree (fixture bad_corpus), so tests never depend on
# the committed files being current.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${POLYCUBE_BUILD_DIR:-$here/build}"
out="${1:-$here/Testing/Data/bad}"
cmake --build "$build" --target polycube-make-bad-corpus >/dev/null
mkdir -p "$out"
"$build/bin/polycube-make-bad-corpus" "$out"
