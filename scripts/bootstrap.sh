#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages), configures and builds reachgrasp.
# Usage: scripts/bootstrap.sh            (build directory: $BUILD_DIR, default ./build)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
BUILD_TYPE=${BUILD_TYPE:-Release}

packages=(g++ cmake make ccache
          libboost-dev libboost-program-options-dev libboost-filesystem-dev
          libeigen3-dev libqhull-dev nlohmann-json3-dev libsqlite3-dev
          libglpk-dev libceres-dev libnlopt-cxx-dev
          libgtest-dev libgmock-dev libbenchmark-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

echo "== configuring $BUILD_DIR ($BUILD_TYPE)"
# CMAKE_EXTRA_ARGS: more configure arguments, e.g. "-DREACHGRASP_SANITIZE=ON" (scripts/sanitize.sh).
# shellcheck disable=SC2086
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="$BUILD_TYPE" ${CMAKE_EXTRA_ARGS:-} >/dev/null
echo "== building"
cmake --build "$BUILD_DIR" -j"${JOBS:-2}"
