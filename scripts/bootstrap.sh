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
  libgtest-dev libgmock-dev libbenchmark-dev libfcl-dev libcgal-dev \
  liburdfdom-dev libassimp-dev libkdl-parser-dev zlib1g-dev libmujoco-dev \
  libjs-three chromium \
  python3-dev pybind11-dev python3-numpy python3-pytest python3-pandas

echo "== configuring $BUILD_DIR ($BUILD_TYPE)"
# CMAKE_EXTRA_ARGS: more configure arguments, e.g. "-DREACHGRASP_SANITIZE=ON" (scripts/sanitize.sh).
# The Python module is built for Debian's python3, the interpreter of the packages above
# (python3-pandas is optional for the module; it is here so that the tests cover
# read_bench), not for another python3 earlier on PATH; PYTHON chooses another.
# shellcheck disable=SC2086
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="$BUILD_TYPE" -DPython3_EXECUTABLE="${PYTHON:-/usr/bin/python3}" \
  ${CMAKE_EXTRA_ARGS:-} >/dev/null
echo "== building"
cmake --build "$BUILD_DIR" -j"${JOBS:-2}"
