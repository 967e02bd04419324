#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang, ASan+UBSan) into build-fuzz/ and runs
# each: first once over its regression inputs (fuzz/regressions/<target>/), then for
# SECONDS on a copy of its seed corpus. Fails on any crash, sanitizer report, leak,
# timeout or out-of-memory; the input that caused it is left in
# build-fuzz/fuzz-run/<target>/artifacts/ (copy it to fuzz/regressions/<target>/).
# Usage: scripts/fuzz.sh [SECONDS]     (default 30 per target; build dir: $FUZZ_BUILD_DIR)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
build_dir=${FUZZ_BUILD_DIR:-build-fuzz}
targets=(fuzz_experiment fuzz_object_file fuzz_contacts_and_set)

# clang and its sanitizer/libFuzzer runtimes (Debian 12: clang 14).
scripts/install-packages.sh clang libclang-rt-14-dev

# The project's own packages, configure and build (framework and plugins with ASan+UBSan).
BUILD_DIR="$build_dir" BUILD_TYPE=RelWithDebInfo \
  CMAKE_EXTRA_ARGS="-DCMAKE_CXX_COMPILER=clang++ -DREACHGRASP_FUZZ=ON -DREACHGRASP_SANITIZE=ON -DREACHGRASP_BUILD_TESTS=OFF -DREACHGRASP_BUILD_BENCHMARKS=OFF ${CMAKE_EXTRA_ARGS:-}" \
  scripts/bootstrap.sh

export ASAN_OPTIONS="detect_leaks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
flags=(-timeout=10 -rss_limit_mb=2048 -print_final_stats=1)
dictionary() {  # the experiment keys, for the targets that read experiments
  [ "$1" = fuzz_object_file ] || echo "-dict=fuzz/experiment.dict"
}

failed=()
summary=()
for target in "${targets[@]}"; do
  binary="$build_dir/bin/$target"
  run="$build_dir/fuzz-run/$target"
  seeds="fuzz/corpus/${target#fuzz_}"
  rm -rf "$run"
  mkdir -p "$run/corpus" "$run/artifacts"
  cp -r "$seeds/." "$run/corpus/"
  if [ "$target" = fuzz_experiment ]; then  # and every experiment file of the project
    find experiments examples -name '*.ini' -exec cp {} "$run/corpus/" \;
  fi

  # Regression inputs: each file run once (no fuzzing).
  mapfile -t regressions < <(find "fuzz/regressions/$target" -type f ! -name 'README*' | sort)
  if [ ${#regressions[@]} -gt 0 ]; then
    echo "== $target: ${#regressions[@]} regression input(s)"
    if ! "$binary" "${flags[@]}" -artifact_prefix="$run/artifacts/" "${regressions[@]}" >"$run/regressions.log" 2>&1; then
      tail -n 60 "$run/regressions.log" >&2
      echo "FAIL $target: a regression input fails again (log: $run/regressions.log)" >&2
      failed+=("$target (regressions)")
      continue
    fi
  fi

  echo "== $target: fuzzing for ${seconds}s"
  status=0
  mapfile -t dict < <(dictionary "$target")
  "$binary" "${flags[@]}" "${dict[@]}" -max_total_time="$seconds" -artifact_prefix="$run/artifacts/" \
    "$run/corpus" >"$run/fuzz.log" 2>&1 || status=$?
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$run/fuzz.log" | tail -n 1)
  corpus=$(find "$run/corpus" -type f | wc -l)
  if [ "$status" -ne 0 ]; then
    tail -n 80 "$run/fuzz.log" >&2
    echo "FAIL $target: exit status $status after ${executions:-?} executions; input(s):" \
      "$(find "$run/artifacts" -type f | tr '\n' ' ')(log: $run/fuzz.log)" >&2
    failed+=("$target")
  fi
  summary+=("$(printf '%-24s %10s executions  %5s corpus inputs  %s' "$target" "${executions:-?}" "$corpus" \
    "$([ "$status" -eq 0 ] && echo ok || echo FAILED)")")
done

echo "== fuzzing summary (${seconds}s per target)"
printf '%s\n' "${summary[@]}"
if [ ${#failed[@]} -gt 0 ]; then
  echo "FAILED: ${failed[*]}" >&2
  exit 1
fi
