#!/usr/bin/env bash
# pegaso's one-command setup: install what is missing, build, then either run
# the default scenario's closed loop (`run`: only pegaso is built) or the test suite
# (`test`). Idempotent.
# Environment: PEGASO_BUILD (build folder, default build), PEGASO_SANITIZE
# (ON or address: ASan+UBSan build; thread: ThreadSanitizer build),
# PEGASO_WERROR=ON (warnings are errors), PEGASO_TARGETS (test: the targets
# to build, default all), PEGASO_TEST_LABELS (a ctest label regex: only
# those modules' tests), PEGASO_TEST_EXCLUDE (a ctest label regex: not those),
# PEGASO_TEST_EXCLUDE_NAMES (a ctest test-name regex: not those).
set -euo pipefail
mode=${1:-}
case "$mode" in run|test) ;; *) echo "usage: bench/quickstart.sh run|test" >&2; exit 2;; esac
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

# What pegaso needs (FFmpeg's libraries encode the clips of pegaso run; libzstd
# compresses pegaso mc's runs.jsonl.zst; gnuplot draws the plots of pegaso mc's
# report.html at run time);
# the tests and benchmarks need GoogleTest and Google Benchmark too.
packages=(g++ cmake make pkg-config libmujoco-dev libosmesa6-dev libopencv-dev libfcl-dev
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libspng-dev
  libavcodec-dev libavformat-dev libswscale-dev libzstd-dev gnuplot-nox)
# report.html's test opens the page in headless Chromium and reads it with python3;
# bench/slurm's test starts a private Slurm cluster (slurm-wlm, munge); the JUnit
# reports' tests validate them with xmllint (libxml2-utils); runs.jsonl.zst's
# tests read it with pandas in Debian's python3 (python3-pandas, python3-zstandard).
[ "$mode" = test ] && packages+=(libgtest-dev libgmock-dev libbenchmark-dev chromium python3
  slurm-wlm munge libxml2-utils python3-pandas python3-zstandard)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "pegaso: installing ${missing[*]}"
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

build=${PEGASO_BUILD:-build}
sanitize=${PEGASO_SANITIZE:-OFF}
type=Release; benchmarks=ON; testing=ON
flags=()
# Sanitized: -O1 and line tables only (full debug info doubles the build).
case "$sanitize" in
  OFF|off) ;;
  *) type=RelWithDebInfo; benchmarks=OFF; flags=(-DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG");;
esac
# A run builds pegaso alone: no tests, no benchmarks.
targets=(${PEGASO_TARGETS:-all})
[ "$mode" = run ] && { testing=OFF; benchmarks=OFF; targets=(pegaso); }
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=$type -DPEGASO_SANITIZE="$sanitize" \
  -DPEGASO_WERROR="${PEGASO_WERROR:-OFF}" -DPEGASO_BENCHMARKS=$benchmarks \
  -DBUILD_TESTING=$testing "${flags[@]}" >/dev/null
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"

if [ "$mode" = run ]; then
  out=out/express_pallet
  "$build/bench/pegaso" run scenarios/express_pallet.yaml --out "$out"
  echo "pegaso: the run's report: $root/$out/report.html (report.json, frames/ and clips/ beside it)"
else
  labels=()
  [ -n "${PEGASO_TEST_LABELS:-}" ] && labels=(-L "$PEGASO_TEST_LABELS")
  [ -n "${PEGASO_TEST_EXCLUDE:-}" ] && labels+=(-LE "$PEGASO_TEST_EXCLUDE")
  [ -n "${PEGASO_TEST_EXCLUDE_NAMES:-}" ] && labels+=(-E "$PEGASO_TEST_EXCLUDE_NAMES")
  ctest --test-dir "$build" --output-on-failure -j "$(nproc)" "${labels[@]}"
fi
