#!/usr/bin/env bash
# The merge of a sharded pegaso Monte Carlo (docs/design.md, "Monte Carlo"):
# `pegaso merge OUT OUT/shard-1 ... OUT/shard-SHARDS`, the folders
# bench/slurm/mc_shard.sh wrote, joined into OUT as the unsharded MC would
# have written it. bench/slurm/submit.sh submits it after the job array
# (--dependency=afterok).
#
# Usage: sbatch bench/slurm/mc_merge.sh PEGASO OUT SHARDS [MERGE_OPTION...]
#   MERGE_OPTION  passed to pegaso merge: the gates --min-state-accuracy X, --min-history-accuracy X, --min-goal-rate X, --junit FILE
set -euo pipefail

if (($# < 3)) || ! [[ $3 =~ ^[1-9][0-9]*$ ]]; then
  echo "mc_merge.sh: PEGASO, OUT and SHARDS (a positive number) are required" >&2
  echo "usage: sbatch mc_merge.sh PEGASO OUT SHARDS [MERGE_OPTION...]" >&2
  exit 2
fi
pegaso=$1 out=$2 shards=$3
shift 3
dirs=()
for ((k = 1; k <= shards; k++)); do dirs+=("$out/shard-$k"); done
echo "mc_merge.sh: $shards shards into $out"
exec "$pegaso" merge "$out" "${dirs[@]}" "$@"
