#!/usr/bin/env bash
# One shard of a pegaso Monte Carlo per task of a Slurm job array
# (docs/design.md, "Monte Carlo"): array task T runs shard T+1 of SHARDS,
# `pegaso mc SCENARIO --runs RUNS --shard T+1/SHARDS --out OUT/shard-<T+1>`,
# on the task's CPUs (--jobs SLURM_CPUS_PER_TASK, 1 when unset).
# A task Slurm requeued (SLURM_RESTART_COUNT > 0) continues its folder
# (--resume): the runs it finished are kept.
# bench/slurm/submit.sh submits it, then the merge (mc_merge.sh).
#
# Usage: sbatch --array=0-<SHARDS-1> bench/slurm/mc_shard.sh PEGASO SCENARIO RUNS SHARDS OUT [MC_OPTION...]
#   PEGASO     the pegaso binary
#   MC_OPTION  passed to pegaso mc: --seed S, --world physics|model, --resume (not --jobs, --shard, --out)
set -euo pipefail

usage() {
  echo "mc_shard.sh: $1" >&2
  echo "usage: sbatch --array=0-<SHARDS-1> mc_shard.sh PEGASO SCENARIO RUNS SHARDS OUT [MC_OPTION...]" >&2
  exit 2
}
(($# >= 5)) || usage "PEGASO, SCENARIO, RUNS, SHARDS and OUT are required"
pegaso=$1 scenario=$2 runs=$3 shards=$4 out=$5
shift 5
[[ $shards =~ ^[1-9][0-9]*$ ]] || usage "SHARDS must be a positive number, not '$shards'"
task=${SLURM_ARRAY_TASK_ID:-}
[[ $task =~ ^[0-9]+$ ]] || usage "SLURM_ARRAY_TASK_ID is not set: submit it as a job array (--array)"
((task < shards)) || usage "array task $task is past the last shard (--array=0-$((shards - 1)))"
for option in "$@"; do
  case "$option" in
    --jobs* | --shard* | --out*) usage "$option is set by the script" ;;
  esac
done

shard=$((task + 1))
resume=()
if ((${SLURM_RESTART_COUNT:-0} > 0)) && [[ " $* " != *" --resume "* ]]; then resume=(--resume); fi
echo "mc_shard.sh: array task $task: shard $shard/$shards of $scenario into $out/shard-$shard"
exec "$pegaso" mc "$scenario" --runs "$runs" --shard "$shard/$shards" --out "$out/shard-$shard" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" "${resume[@]}" "$@"
