#!/usr/bin/env bash
# Builds the fuzzers (clang, ASan+UBSan, build-fuzz/), runs every regression
# and seed input once whole, then fuzzes each harness for a bounded time.
# Fails on any crash, leak or timeout and prints the reproducer's path.
# Environment: PEGASO_FUZZ_SECONDS (per fuzzer, default 60).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"
build=$root/build-fuzz
seconds=${PEGASO_FUZZ_SECONDS:-60}
fuzzers=(fuzz_scenario fuzz_library fuzz_formula fuzz_state_plan)
# AddressSanitizer's frames are several times a release build's; the task
# language's search bound is sized for a release build on an 8 MiB stack.
ulimit -s 65536 2>/dev/null || echo "fuzz: the stack stays at $(ulimit -s) KiB" >&2
declare -A max_len=([fuzz_scenario]=65536 [fuzz_library]=65536 [fuzz_formula]=16384
  [fuzz_state_plan]=4096)

# clang's libFuzzer runtime and llvm-symbolizer for the stack traces.
packages=(clang-14 libclang-rt-14-dev llvm-14)
installed=$(dpkg-query -W -f='${db:Status-Abbrev}\n' "${packages[@]}" 2>/dev/null | grep -c '^ii' || true)
if [ "$installed" -ne ${#packages[@]} ]; then
  echo "fuzz: installing ${packages[*]}"
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -q && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q "${packages[@]}"
fi
export ASAN_SYMBOLIZER_PATH=/usr/bin/llvm-symbolizer-14

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
start=$SECONDS
flock /tmp/pegaso-build.lock cmake -S . -B "$build" -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" "${launcher[@]}" -DPEGASO_FUZZ=ON \
  -DBUILD_TESTING=OFF -DPEGASO_BENCHMARKS=OFF -DPEGASO_PRECOMPILE=OFF >/dev/null
flock /tmp/pegaso-build.lock cmake --build "$build" -j "$(nproc)" --target "${fuzzers[@]}"
echo "fuzz: build took $((SECONDS - start)) s"

bash tests/fuzz/seeds.sh "$build/seeds"
failed=0
# A timeout flags a hang. Loading a scenario proves its goal reachable by a
# search bounded at 20000 states: half a second in a release build on a
# variant of large.yaml with its goal on an initial tower's landmark, 25 s in
# this instrumented -O1 build; a full budget is about twice that.
flags=(-timeout=120 -rss_limit_mb=2048)

# Every regression input, then every seed, once and whole (no max_len cut).
# Regressions are named <fuzzer>.<anything>.
for f in "${fuzzers[@]}"; do
  inputs=("$build/seeds/$f"/*)
  for r in tests/fuzz/regressions/"$f".*; do [ -e "$r" ] && inputs+=("$r"); done
  log=$build/$f.once.log
  if ! "$build/tests/fuzz/$f" "${flags[@]}" "${inputs[@]}" >"$log" 2>&1; then
    bad=$(grep -o "Running: .*" "$log" | tail -1 | cut -d' ' -f2- || true)
    echo "fuzz: $f FAILED on ${bad:-an input}; reproduce: $build/tests/fuzz/$f $bad" >&2
    grep -m1 -E "ERROR|runtime error|fuzz: |terminate" "$log" >&2 || tail -5 "$log" >&2
    failed=1
  fi
done

# Fuzzing: a fresh working corpus, seeded, for each harness. fuzz_one NAME
# fuzzes one for the budget and writes what it found to $build/NAME.report
# (its summary line) and $build/NAME.errors (how to reproduce a failure).
fuzz_one() {
  local f=$1 corpus=$build/corpus/$1 artifacts=$build/artifacts/$1/ log=$build/$1.log
  local status runs rate
  rm -rf "$corpus" "$artifacts"
  mkdir -p "$corpus" "$artifacts"
  if "$build/tests/fuzz/$f" "${flags[@]}" -max_len="${max_len[$f]}" -max_total_time="$seconds" \
    -print_final_stats=1 -artifact_prefix="$artifacts" "$corpus" "$build/seeds/$f" >"$log" 2>&1; then
    status=ok
  else
    status=FAILED
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  echo "fuzz: $f $status: ${runs:-?} executions, ${rate:-?} per second (log $log)" >"$build/$f.report"
  : >"$build/$f.errors"
  [ $status = ok ] && return 0
  {
    grep -m1 -E "ERROR|runtime error|fuzz: |terminate" "$log" || tail -5 "$log"
    for a in "$artifacts"*; do
      [ -e "$a" ] && echo "fuzz: reproduce: $build/tests/fuzz/$f $a"
    done
  } >"$build/$f.errors"
  return 1
}

# One harness a core at a time, each for its whole budget; reported in order.
cores=$(nproc)
for ((i = 0; i < ${#fuzzers[@]}; i += cores)); do
  pids=()
  for f in "${fuzzers[@]:i:cores}"; do
    fuzz_one "$f" &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
done
for f in "${fuzzers[@]}"; do
  cat "$build/$f.report"
  cat "$build/$f.errors" >&2
done
exit $failed
