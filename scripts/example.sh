#!/usr/bin/env bash
# Installs what is missing, builds, and runs one experiment (default: the paper's
# Example 2, the trapezium). Output in out/<experiment name>/.
# Usage: scripts/example.sh [EXPERIMENT.ini] [reachgrasp run options...]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
experiment=${1:-experiments/paper/ex2_trapezium_open6.1.ini}
shift || true
status=0
"${BUILD_DIR:-build}/bin/reachgrasp" run "$experiment" "$@" || status=$?
# 0: found, 1: searched and not found (a result, e.g. the paper's Example 1b); 2: bad input.
[ "$status" -le 1 ]
