#!/bin/bash
# Split a benchmark over N local processes (or hosts, with parallel's --sshlogin) with
# GNU parallel, then merge the shards:
#   experiments/bench/gnu_parallel.sh experiments/bench/paper.ini 4
set -euo pipefail
bench_file=${1:?usage: gnu_parallel.sh BENCH.ini N}
shards=${2:-2}
name=$(basename "$bench_file" .ini)
seq 1 "$shards" | parallel --halt now,fail=1 \
  reachgrasp bench "$bench_file" --shard "{}/$shards" --out "bench/${name}-shard-{}"
reachgrasp bench merge "bench/${name}.db" $(seq -f "bench/${name}-shard-%g/bench.db" 1 "$shards")
