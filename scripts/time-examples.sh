#!/usr/bin/env bash
# Median wall time of whole `reachgrasp run`s of the paper's examples (process start to
# exit, result files included), over RUNS runs each (default 21). The search alone is
# measured by build/bin/search_benchmark (Google Benchmark).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${BUILD_DIR:-build}/bin/reachgrasp
runs=${RUNS:-21}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf '%-26s %12s\n' example "median run (ms)"
for ini in experiments/paper/*.ini; do
  times=()
  for ((i = 0; i < runs; i++)); do
    begin=$(date +%s%N)
    "$bin" run "$ini" --out "$out" >/dev/null || [ $? -eq 1 ]
    times+=($(( ($(date +%s%N) - begin) / 1000 )))
  done
  median=$(printf '%s\n' "${times[@]}" | sort -n | sed -n "$(( (runs + 1) / 2 ))p")
  awk -v name="$(basename "$ini" .ini)" -v us="$median" 'BEGIN { printf "%-26s %12.2f\n", name, us / 1000 }'
done
