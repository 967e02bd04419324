#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (GoogleTest suites through CTest).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
cd "${BUILD_DIR:-build}"
ctest --output-on-failure -j"${JOBS:-2}"
