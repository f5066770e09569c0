#!/usr/bin/env bash
# Installs the Debian 12 packages Polycube needs, only those missing. Idempotent, non-interactive.
# The list is the one verified to configure, build and load a ParaView 5.11 plugin on a minimal
# Debian 12 system. Do not add libvtk9-dev: it pulls python3-vtk9, which conflicts with
# python3-paraview.
#   bash scripts/setup.sh          the build and test packages (what CI needs)
#   bash scripts/setup.sh --fuzz   only the fuzzing toolchain (clang 14 and its libFuzzer runtime),
#                                  used by scripts/fuzz.sh; not needed by CI
set -euo pipefail

PACKAGES=(
  build-essential cmake git pkg-config
  paraview-dev python3-paraview
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5opengl5-dev qtxmlpatterns5-dev-tools
  libhdf5-dev libeigen3-dev libtet1.5-dev libmaxflow-dev libgtest-dev xvfb xauth
  libxml2-dev zlib1g-dev libtiff-dev libtheora-dev libpng-dev libgl-dev libglu1-mesa-dev
  libnetcdf-dev libopenmpi-dev liblzma-dev liblz4-dev libjpeg-dev libglew-dev libgl2ps-dev
  libgdal-dev libfreetype-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libexpat1-dev libboost-dev libdouble-conversion-dev libutfcpp-dev libx11-dev libxt-dev
)

# libclang-rt-14-dev holds libclang_rt.fuzzer and the clang sanitizer runtimes.
FUZZ_PACKAGES=(clang clang-14 libclang-rt-14-dev)
if [ "${1:-}" = "--fuzz" ]; then
  PACKAGES=("${FUZZ_PACKAGES[@]}")
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive

# Package lists older than this are refreshed before installing or upgrading.
LISTS_MAX_AGE_MINUTES=360
lists_fresh() {
  [ -n "$(find /var/lib/apt/lists -maxdepth 1 -name '*_InRelease' -mmin -"$LISTS_MAX_AGE_MINUTES" 2>/dev/null | head -n 1)" ]
}
refresh_lists() {
  lists_fresh || $SUDO apt-get update -q || echo "setup: warning: apt-get update failed; using the package lists there are"
}

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} missing packages: ${missing[*]}"
  refresh_lists
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#PACKAGES[@]} packages present"
fi

# Users run Debian 12 with its current security updates, and those change behaviour the project
# depends on (libexpat1 2.5.0-1+deb12u5 changed how ParaView's XML reader sees appended data).
# Bring what is installed up to date so that this machine sees what users see.
refresh_lists
upgradable=$(apt-get -s -q upgrade 2>/dev/null | grep -c '^Inst ' || true)
if [ "$upgradable" -gt 0 ]; then
  echo "setup: upgrading $upgradable installed packages to their current Debian 12 versions"
  $SUDO apt-get -y -q -o Dpkg::Options::=--force-confdef -o Dpkg::Options::=--force-confold upgrade
fi
echo "setup: libexpat1 $(dpkg-query -W -f='${Version}' libexpat1 2>/dev/null || echo 'not installed')"
