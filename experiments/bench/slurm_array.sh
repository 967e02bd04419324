#!/bin/bash
# Split a benchmark over a Slurm job array: task K of N runs every N-th cell.
#   sbatch --array=1-8 experiments/bench/slurm_array.sh experiments/bench/paper.ini
# then, when all tasks are done, merge the shards:
#   reachgrasp bench merge bench/paper.db bench/paper-shard-*/bench.db
#SBATCH --job-name=reachgrasp-bench
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=bench/slurm-%A_%a.out
set -euo pipefail
bench_file=${1:?usage: sbatch --array=1-N slurm_array.sh BENCH.ini}
name=$(basename "$bench_file" .ini)
reachgrasp bench "$bench_file" --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "bench/${name}-shard-${SLURM_ARRAY_TASK_ID}"
