#!/usr/bin/env bash
# bench/slurm on a real Slurm cluster: a private single-node cluster (munged
# with its own key and socket, slurmctld and slurmd with their own
# slurm.conf, free ports, everything in one temporary folder) runs
# bench/slurm/submit.sh: a job array of 3 shards of an MC of
# scenarios/express_pallet.yaml in the model world, then the merge job after
# it. The merged mc.json is the unsharded MC's, and its runs.jsonl.zst
# (decoded) and summary.json are too once timing is dropped (each line's `seconds`, the
# summary's `timing`: docs/scenario-format.md, "Outputs of mc and merge").
# With --runs-format jsonl, the shards and the merge write plain runs.jsonl.
# A shard that fails cancels the merge, and submit.sh --wait fails.
# Every daemon is stopped by its PID and the folder removed on exit, failure
# included. bench/quickstart.sh test installs slurm-wlm, munge and
# python3-zstandard (read by Debian's python3): a missing one fails the test.
#
# Usage: tests/bench/slurm/slurm_test.sh PEGASO SOURCE_DIR
set -euo pipefail
if (($# != 2)); then
  echo "usage: tests/bench/slurm/slurm_test.sh PEGASO SOURCE_DIR" >&2
  exit 2
fi
pegaso=$(realpath "$1") src=$(realpath "$2")
scenario=$src/scenarios/express_pallet.yaml runs=3000 shards=3 seed=11
start_time=$SECONDS

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
for tool in munged munge unmunge slurmctld slurmd sbatch squeue sinfo scontrol scancel python3; do
  command -v "$tool" >/dev/null ||
    fail "$tool not found: bench/quickstart.sh test installs slurm-wlm, munge and python3"
done
/usr/bin/python3 -c 'import zstandard' 2>/dev/null ||
  fail "/usr/bin/python3 cannot import zstandard: bench/quickstart.sh test installs python3-zstandard"
# The private cluster only: nothing of a Slurm job this test might run inside.
while IFS= read -r name; do unset "$name"; done < <(compgen -e | grep -E '^(SLURM|SBATCH)_' || true)

tmp=$(mktemp -d "${TMPDIR:-/tmp}/pegaso-slurm.XXXXXX")
chmod 0755 "$tmp" # munged wants every folder above its socket searchable
mkdir -p "$tmp"/{munge,state,spool,log,work}
cd "$tmp/work"
pids=() names=()

# Whether process $1 runs (a zombie does not).
alive() {
  local stat
  stat=$(cat "/proc/$1/stat" 2>/dev/null) || return 1
  [[ ${stat##*) } != Z* ]]
}

# Stops process $1 with SIGTERM, then SIGKILL after 15 s.
stop() {
  local pid=$1 i
  kill "$pid" 2>/dev/null
  for ((i = 0; i < 150; i++)); do alive "$pid" || break; sleep 0.1; done
  alive "$pid" && kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
}

# Any job left: cancelled, then the daemons stopped (last started first), then
# whatever still works in the folder (a job step), then the folder removed.
cleanup() {
  local status=$? i pid dir
  set +e
  if ((status)); then
    for f in "$tmp"/log/* "$tmp"/work/*/logs/*; do
      [ -f "$f" ] && { echo "---- ${f#"$tmp"/}"; tail -n 20 "$f"; }
    done
  fi
  if [ -n "${SLURM_CONF:-}" ] && ((${#pids[@]} >= 2)) && alive "${pids[1]}"; then
    scancel --quiet --user=root 2>/dev/null
    for ((i = 0; i < 100; i++)); do
      [ -z "$(timeout 5 squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do stop "${pids[i]}"; done
  for dir in /proc/[0-9]*; do
    pid=${dir#/proc/}
    [[ $pid == "$$" || $pid == "$BASHPID" ]] && continue
    [[ $(readlink "$dir/cwd" 2>/dev/null) == "$tmp"* ]] && kill -9 "$pid" 2>/dev/null
  done
  cd /
  rm -rf "$tmp"
  echo "slurm_test: $((SECONDS - start_time)) s"
  exit "$status"
}
trap cleanup EXIT

# Starts a daemon in the foreground, in the background of this shell.
daemon() {
  local name=$1
  shift
  "$@" </dev/null >"$tmp/log/$name.out" 2>&1 &
  pids+=($!) names+=("$name")
}

# Polls `$@` for $1 seconds; fails, naming $2, when it never succeeds or a daemon dies.
await() {
  local seconds=$1 what=$2 i j
  shift 2
  for ((i = 0; i < seconds * 4; i++)); do
    "$@" >/dev/null 2>&1 && return 0
    for j in "${!pids[@]}"; do alive "${pids[j]}" || fail "${names[j]} exited (log/${names[j]}.out)"; done
    sleep 0.25
  done
  fail "$what: not after $seconds s"
}

start_munge() {
  local m=$tmp/munge
  dd if=/dev/urandom of="$m/munge.key" bs=1024 count=1 status=none
  chmod 0400 "$m/munge.key"
  daemon munged munged --foreground --socket="$m/munge.socket" --key-file="$m/munge.key" \
    --pid-file="$m/munged.pid" --log-file="$m/munged.log" --seed-file="$m/munged.seed"
  await 30 "munged answering on $m/munge.socket" munge_answers "$m/munge.socket"
}

munge_answers() { munge -n -S "$1" | unmunge -S "$1"; }

# slurm.conf for one node, localhost, with this machine's CPUs and memory.
write_conf() {
  local ports node
  ports=$(python3 -c 'import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))')
  node=$(slurmd -C | head -n 1 | sed -E 's/^NodeName=[^ ]+/NodeName=localhost/')
  [[ $node == *RealMemory=* ]] || fail "slurmd -C printed no node: $node"
  cat >"$tmp/slurm.conf" <<EOF
ClusterName=pegasotest
SlurmctldHost=localhost
SlurmctldPort=${ports% *}
SlurmdPort=${ports#* }
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/log/slurmctld.pid
SlurmdPidFile=$tmp/log/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MailProg=/bin/true
$node
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$tmp/slurm.conf
}

start_slurm() {
  write_conf
  daemon slurmctld slurmctld -D -f "$SLURM_CONF"
  daemon slurmd slurmd -D -N localhost -f "$SLURM_CONF"
  await 120 "sinfo showing node localhost idle" node_idle
}

node_idle() { [ "$(sinfo -h -n localhost -o %T)" = idle ]; }

# The MC's files in $1 and $2 agree: mc.json byte for byte; each line of
# runs.jsonl.zst, decoded, byte for byte before its last key, `seconds`;
# summary.json but for its last key, `timing`.
compare() {
  /usr/bin/python3 - "$1" "$2" "$runs" <<'EOF'
import json, sys, zstandard
a, b, runs = sys.argv[1], sys.argv[2], int(sys.argv[3])
def read(path):
    with open(path) as f:
        return f.read()
def decoded(path):
    with open(path, "rb") as f:
        return zstandard.ZstdDecompressor().stream_reader(f, read_across_frames=True).read().decode()
def untimed_lines(folder):
    lines = decoded(folder + "/runs.jsonl.zst").splitlines()
    out = []
    for n, line in enumerate(lines):
        rec = json.loads(line)
        assert list(rec)[-1] == "seconds", "%s/runs.jsonl.zst:%d: last key %s" % (folder, n + 1, list(rec)[-1])
        assert rec["run"] == n, "%s/runs.jsonl.zst:%d: run %s" % (folder, n + 1, rec["run"])
        head = line[:line.rindex(',"seconds":')]
        del rec["seconds"]
        assert json.loads(head + "}") == rec, "%s/runs.jsonl.zst:%d: seconds cut badly" % (folder, n + 1)
        out.append(head)
    assert len(out) == runs, "%s/runs.jsonl.zst: %d runs, not %d" % (folder, len(out), runs)
    return out
def untimed_summary(folder):
    s = json.loads(read(folder + "/summary.json"))
    assert list(s)[-1] == "timing", folder + "/summary.json: last key " + list(s)[-1]
    del s["timing"]
    return json.dumps(s)
assert read(a + "/mc.json") == read(b + "/mc.json"), "mc.json differs"
la, lb = untimed_lines(a), untimed_lines(b)
differ = [i for i in range(runs) if la[i] != lb[i]]
assert not differ, "runs.jsonl.zst: %d lines differ, the first run %d" % (len(differ), differ[0])
assert untimed_summary(a) == untimed_summary(b), "summary.json differs (timing aside)"
print("slurm_test: %d runs, summary and mc.json agree" % runs)
EOF
}

# Shard k's folder holds shard k/N of the MC, and its array task's log says so.
check_shards() {
  local k out=$1
  for ((k = 1; k <= shards; k++)); do
    grep -q "\"shard\": \"$k/$shards\"" "$out/shard-$k/mc.json" ||
      fail "$out/shard-$k/mc.json is not shard $k/$shards: $(cat "$out/shard-$k/mc.json")"
    grep -q "array task $((k - 1)): shard $k/$shards" "$out/logs/shard-$((k - 1)).out" ||
      fail "$out/logs/shard-$((k - 1)).out does not show array task $((k - 1))"
    [ -f "$out/shard-$k/summary.json" ] || fail "shard $k has no summary.json"
  done
  grep -q "\"shard\": \"1/1\"" "$out/mc.json" || fail "the merged mc.json is not shard 1/1"
}

# --runs-format jsonl: plain runs files in every shard and in the merge.
check_plain_runs() {
  local out=$tmp/work/plain k d
  timeout 180 bash "$src/bench/slurm/submit.sh" --runs 30 --shards "$shards" --seed "$seed" \
    --world model --runs-format jsonl --out "$out" --pegaso "$pegaso" --wait "$scenario" \
    >"$tmp/log/plain.out" 2>&1 || fail "submit.sh --runs-format jsonl failed: $(cat "$tmp/log/plain.out")"
  for ((k = 0; k <= shards; k++)); do
    d=$out/shard-$k
    ((k)) || d=$out
    [ -f "$d/runs.jsonl" ] && [ ! -e "$d/runs.jsonl.zst" ] || fail "$d: not a plain runs.jsonl alone"
  done
  (($(wc -l <"$out/runs.jsonl") == 30)) || fail "the merged runs.jsonl holds $(wc -l <"$out/runs.jsonl") lines, not 30"
  echo "slurm_test: --runs-format jsonl: plain runs files in the shards and the merge"
}

# A pegaso that fails on shard 2: the merge must be cancelled, submit.sh fail.
check_failed_shard() {
  local fake=$tmp/work/failing-pegaso out=$tmp/work/failing status=0
  printf '#!/usr/bin/env bash\ncase " $* " in *" --shard 2/3 "*) echo "shard 2 fails" >&2; exit 1;; esac\nexec %q "$@"\n' \
    "$pegaso" >"$fake"
  chmod +x "$fake"
  timeout 180 bash "$src/bench/slurm/submit.sh" --runs 30 --shards "$shards" --seed "$seed" \
    --world model --out "$out" --pegaso "$fake" --wait "$scenario" >"$tmp/log/failing.out" 2>&1 ||
    status=$?
  ((status != 124)) || fail "submit.sh with a failing shard timed out"
  ((status != 0)) || fail "submit.sh --wait succeeded though shard 2 failed"
  grep -q "merge job [0-9]*: CANCELLED" "$tmp/log/failing.out" ||
    fail "the merge was not cancelled: $(cat "$tmp/log/failing.out")"
  [ ! -e "$out/summary.json" ] || fail "a merge ran over a failed shard"
  echo "slurm_test: a failing shard cancels the merge, submit.sh exit $status"
}

start_munge
start_slurm
echo "slurm_test: cluster up after $((SECONDS - start_time)) s"
timeout 120 "$pegaso" mc "$scenario" --world model --runs "$runs" --seed "$seed" --jobs 1 \
  --out "$tmp/work/whole" >/dev/null || fail "the unsharded MC failed"
sharded=$SECONDS
timeout 180 bash "$src/bench/slurm/submit.sh" --runs "$runs" --shards "$shards" --seed "$seed" \
  --world model --out "$tmp/work/sharded" --pegaso "$pegaso" --min-goal-rate 0.5 \
  --junit "$tmp/work/sharded.xml" --wait "$scenario" ||
  fail "submit.sh failed (exit $?)"
echo "slurm_test: sharded MC through Slurm in $((SECONDS - sharded)) s"
# The merge's gate, reported as JUnit XML that the schema accepts.
xmllint --noout --schema "$src/tests/bench/report/data/junit-10.xsd" "$tmp/work/sharded.xml" ||
  fail "the merge's JUnit report does not validate"
grep -q '<testcase name="goal_rate"' "$tmp/work/sharded.xml" && ! grep -q '<failure' "$tmp/work/sharded.xml" ||
  fail "the merge's JUnit report lacks its passing goal_rate gate"
check_shards "$tmp/work/sharded"
compare "$tmp/work/whole" "$tmp/work/sharded"
check_plain_runs
check_failed_shard
