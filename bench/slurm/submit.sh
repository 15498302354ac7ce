#!/usr/bin/env bash
# Submits a pegaso Monte Carlo to Slurm (docs/design.md, "Monte Carlo"): a
# job array of SHARDS tasks, task T running shard T+1 into OUT/shard-<T+1>
# (bench/slurm/mc_shard.sh), then the merge into OUT (bench/slurm/mc_merge.sh)
# as a job that starts once every task has succeeded (--dependency=afterok)
# and is cancelled when one fails (--kill-on-invalid-dep=yes). OUT then holds
# what the unsharded `pegaso mc` would have written there (mc.json,
# runs.jsonl.zst or, with --runs-format jsonl, runs.jsonl; summary.json;
# timing aside), the shard folders and logs/ (each
# job's output). Jobs run in the folder this script is called from.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

usage() {
  cat <<'EOF'
usage: bench/slurm/submit.sh --runs N --shards K --out DIR [options] SCENARIO [-- SBATCH_OPTION...]
  --runs N          the number of runs of the MC
  --shards K        array tasks; task T runs the indices i with i % K == T
  --out DIR         OUT/shard-1..K, then the merged MC in OUT itself; logs in OUT/logs
  --seed S          the MC's seed (default: the scenario's)
  --world W         physics (default) or model
  --runs-format F   zst (default: runs.jsonl.zst) or jsonl (plain runs.jsonl), for
                    the shards and the merge
  --pegaso BIN      the pegaso binary, at the same path on every node
                    (default: this repository's build/bench/pegaso, else pegaso on PATH)
  --cpus J          CPUs per shard, pegaso mc --jobs J (default 1)
  --resume          shards continue the folders of an interrupted submission of the same MC
  --min-state-accuracy X, --min-history-accuracy X, --min-goal-rate X
                    gates of the merge (exit 3 when one fails)
  --junit FILE      the merge's JUnit report of its gates (pegaso merge --junit)
  --wait            wait for the merge; exit 0 only when it completed
  SBATCH_OPTIONs (after --) go to both sbatch calls: --partition, --time, --account, ...
EOF
}

fail() {
  echo "submit.sh: $1" >&2
  [ "${2:-}" = usage ] && usage >&2
  exit 2
}

# Reads the command line into the globals below.
scenario="" runs="" shards="" out="" pegaso="" cpus=1 wait=0
mc_opts=() merge_opts=() sbatch_opts=()
parse() {
  while (($#)); do
    case "$1" in
      -h | --help) usage; exit 0 ;;
      --wait) wait=1; shift; continue ;;
      --resume) mc_opts+=(--resume); shift; continue ;;
      --) shift; sbatch_opts=("$@"); return ;;
    esac
    if [[ $1 == --* ]]; then
      (($# >= 2)) || fail "$1 needs a value" usage
      case "$1" in
        --runs) runs=$2 ;;
        --shards) shards=$2 ;;
        --out) out=$2 ;;
        --pegaso) pegaso=$2 ;;
        --cpus) cpus=$2 ;;
        --seed) [[ $2 =~ ^[0-9]+$ ]] || fail "--seed must be a number, not '$2'" usage
          mc_opts+=("$1" "$2") ;;
        --world) [[ $2 == physics || $2 == model ]] || fail "--world is physics or model, not '$2'" usage
          mc_opts+=("$1" "$2") ;;
        --runs-format) [[ $2 == zst || $2 == jsonl ]] || fail "--runs-format is zst or jsonl, not '$2'" usage
          mc_opts+=("$1" "$2") merge_opts+=("$1" "$2") ;;
        --min-state-accuracy | --min-history-accuracy | --min-goal-rate | --junit) merge_opts+=("$1" "$2") ;;
        *) fail "unknown option $1" usage ;;
      esac
      shift 2
    else
      [ -z "$scenario" ] || fail "one SCENARIO only ('$scenario', then '$1')" usage
      scenario=$1
      shift
    fi
  done
}

# Refuses, before anything is queued, what the jobs would fail on.
check() {
  [ -n "$scenario" ] || fail "SCENARIO is required" usage
  [[ $runs =~ ^[1-9][0-9]*$ ]] || fail "--runs must be a positive number, not '$runs'" usage
  [[ $shards =~ ^[1-9][0-9]*$ ]] || fail "--shards must be a positive number, not '$shards'" usage
  [[ $cpus =~ ^[1-9][0-9]*$ ]] || fail "--cpus must be a positive number, not '$cpus'" usage
  [ -n "$out" ] || fail "--out is required" usage
  local runs
  for runs in "$out/runs.jsonl.zst" "$out/runs.jsonl"; do
    [ ! -e "$runs" ] || fail "$runs: OUT already holds a merged MC; choose another --out"
  done
  if [ -z "$pegaso" ]; then
    pegaso=$here/../../build/bench/pegaso
    [ -x "$pegaso" ] || pegaso=$(command -v pegaso) || fail "no pegaso binary: build it or give --pegaso"
  fi
  [ -x "$pegaso" ] || fail "--pegaso $pegaso is not an executable file"
  pegaso=$(realpath "$pegaso")
  command -v sbatch >/dev/null || fail "sbatch not found: is this a Slurm submit host?"
  "$pegaso" check "$scenario" >/dev/null || exit 2
}

# Prints the array's tasks that did not complete, and where their logs are.
report_failure() {
  local array=$1
  echo "submit.sh: the merge did not complete; the array tasks that did not:" >&2
  scontrol show job -o "$array" | grep -v 'JobState=COMPLETED' |
    grep -oE 'ArrayTaskId=[0-9]+|JobState=[A-Z_]+|ExitCode=[0-9:]+' | paste -d' ' - - - >&2 || true
  echo "submit.sh: logs: $out/logs/" >&2
}

main() {
  parse "$@"
  check
  mkdir -p "$out/logs"
  local common=(--parsable --chdir "$PWD" "${sbatch_opts[@]}") array merge state status=0
  array=$(sbatch "${common[@]}" --job-name=pegaso-mc --array="0-$((shards - 1))" \
    --cpus-per-task="$cpus" --output="$out/logs/shard-%a.out" \
    "$here/mc_shard.sh" "$pegaso" "$scenario" "$runs" "$shards" "$out" "${mc_opts[@]}")
  array=${array%%;*}
  echo "submit.sh: array job $array: $shards shards of $scenario into $out/shard-1..$shards"
  local after=(--dependency="afterok:$array" --kill-on-invalid-dep=yes)
  if ((!wait)); then
    merge=$(sbatch "${common[@]}" "${after[@]}" --job-name=pegaso-merge --output="$out/logs/merge.out" \
      "$here/mc_merge.sh" "$pegaso" "$out" "$shards" "${merge_opts[@]}")
    echo "submit.sh: merge job ${merge%%;*} after it: $out/summary.json (follow: squeue -j $array,${merge%%;*})"
    return
  fi
  echo "submit.sh: waiting for the merge job, after array job $array"
  merge=$(sbatch "${common[@]}" "${after[@]}" --wait --job-name=pegaso-merge \
    --output="$out/logs/merge.out" "$here/mc_merge.sh" "$pegaso" "$out" "$shards" \
    "${merge_opts[@]}") || status=$?
  merge=${merge%%;*}
  # A merge cancelled for its dependency ends with status 0: its state says.
  state=$(scontrol show job -o "$merge" | grep -oE 'JobState=[A-Z_]+' | head -n 1)
  echo "submit.sh: merge job $merge: ${state#JobState=}"
  if [ "$state" != JobState=COMPLETED ] || ((status)); then
    report_failure "$array"
    exit $((status ? status : 1))
  fi
  echo "submit.sh: $out/summary.json"
}

main "$@"
