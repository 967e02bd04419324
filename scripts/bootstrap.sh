#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages), configures and builds reachgrasp.
# Usage: scripts/bootstrap.sh            (build directory: $BUILD_DIR, default ./build)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
BUILD_TYPE=${BUILD_TYPE:-Release}

scripts/install-packages.sh g++ cmake make ccache \
  libboost-dev libboost-program-options-dev libboost-filesystem-dev \
  libeigen3-dev libqhull-dev nlohmann-json3-dev libsqlite3-dev \
  libglpk-dev libceres-dev libnlopt-cxx-dev \
  libgtest-dev libgmock-dev libbenchmark-dev libfcl-dev \
  liburdfdom-dev libassimp-dev libkdl-parser-dev zlib1g-dev \
  libjs-three chromium

echo "== configuring $BUILD_DIR ($BUILD_TYPE)"
# CMAKE_EXTRA_ARGS: more configure arguments, e.g. "-DREACHGRASP_SANITIZE=ON" (scripts/sanitize.sh).
# shellcheck disable=SC2086
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="$BUILD_TYPE" ${CMAKE_EXTRA_ARGS:-} >/dev/null
echo "== building"
cmake --build "$BUILD_DIR" -j"${JOBS:-2}"
