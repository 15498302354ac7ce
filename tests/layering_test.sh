#!/usr/bin/env bash
# The layering check (.ci/layering) on a copy of the tree: it passes on the
# tree as it is, and fails, naming the file and line, on a forbidden include,
# on another folder's internal/ header and on a forbidden link.
#
# Usage: tests/layering_test.sh [ROOT]   (default: this repository)
set -euo pipefail
root=$(cd "${1:-$(dirname "$0")/..}" && pwd)
check=$root/.ci/layering
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
copy=$tmp/tree

# The tracked files (and new ones not ignored) that exist, or the folders the
# check reads when the tree is no Git work tree.
mkdir -p "$copy"
if git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  (cd "$root" && git ls-files -z --cached --others --exclude-standard |
    while IFS= read -r -d '' f; do [ -f "$f" ] && printf '%s\0' "$f"; done |
    xargs -0 cp --parents -t "$copy")
else
  (cd "$root" && cp -a README.md reasoning sim vision controller bench tests "$copy")
fi

failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
# Runs the check on the copy; $out is what it printed, $status how it ended.
run() {
  set +e
  out=$(python3 "$check" "$copy" 2>&1)
  status=$?
  set -e
}
# The check must fail and name this line.
expect_failure() {
  local what=$1 line=$2
  run
  if ((status != 1)); then
    fail "$what: the check ended with $status, not 1:"$'\n'"$out"
  elif ! grep -qxF -- "$line" <<<"$out"; then
    fail "$what: the check did not print '$line':"$'\n'"$out"
  fi
}

run
if ((status != 0)); then
  fail "the check fails on the tree as it is:"$'\n'"$out"
fi

# A forbidden include: reasoning/ includes nothing of the project.
header=$copy/reasoning/state.h
cp "$header" "$tmp/saved"
echo '#include "bench/cli/command.h"' >>"$header"
expect_failure "an include of bench/cli/ in reasoning/" \
  "reasoning/state.h:$(wc -l <"$header"): reasoning/ may not include bench/cli/command.h (README.md, Layout)"
cp "$tmp/saved" "$header"

# Another folder's internal/ header, though the row allows the folder; the
# folder's own tests may include it.
mkdir -p "$copy/reasoning/internal"
echo '#pragma once' >"$copy/reasoning/internal/no_such_detail.h"
echo '#include "reasoning/internal/no_such_detail.h"' >"$copy/tests/reasoning/no_such_internal_test.cpp"
source=$copy/controller/golog/no_such_private.cpp
printf '// a file\n#include "reasoning/internal/no_such_detail.h"\n' >"$source"
expect_failure "an include of reasoning/internal/ in controller/golog/" \
  "controller/golog/no_such_private.cpp:2: controller/golog/ may not include reasoning/internal/no_such_detail.h (README.md, Layout)"
rm "$source"
run
if grep -qF no_such_internal_test.cpp <<<"$out"; then
  fail "reasoning/'s internal/ header from tests/reasoning/:"$'\n'"$out"
fi

# A forbidden link: golog links reasoning alone.
cmake=$copy/controller/golog/CMakeLists.txt
cp "$cmake" "$tmp/saved"
sed -i 's/pegaso_library(golog /pegaso_library(golog sim /' "$cmake"
line=$(grep -n 'pegaso_library(golog sim ' "$cmake" | cut -d: -f1)
if [ -z "$line" ]; then
  fail "controller/golog/CMakeLists.txt has no 'pegaso_library(golog ' to edit"
else
  expect_failure "a link of sim from golog" \
    "controller/golog/CMakeLists.txt:$line: target golog may not link sim"
fi
cp "$tmp/saved" "$cmake"

# The same on the second line of a link list over two lines.
printf '# io\npegaso_library(io reasoning\n               mc PkgConfig::SPNG)\n' >"$copy/bench/io/CMakeLists.txt"
expect_failure "a link of mc from io on a continued line" \
  "bench/io/CMakeLists.txt:3: target io may not link mc"

if ((failures)); then
  echo "layering_test: $failures failed" >&2
  exit 1
fi
echo "layering_test: OK"
