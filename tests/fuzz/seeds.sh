#!/usr/bin/env bash
# Builds the seed corpora of the fuzzers in $1/<fuzzer>/: the shipped
# scenarios and task libraries, the test data, the seeds/ files, and the
# hostile inputs (deep nesting, long chains), generated here rather than kept;
# run.sh runs every seed whole once, so these are regression inputs too.
set -euo pipefail
out=$1
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
here=$root/tests/fuzz
rm -rf "$out"
mkdir -p "$out"/{fuzz_scenario,fuzz_library,fuzz_formula,fuzz_state_plan}

cp "$root"/scenarios/*.yaml "$root"/tests/bench/scenario/data/*.yaml "$out/fuzz_scenario/"
cp "$root"/scenarios/tasks/*.golog "$root"/tests/controller/golog/data/*.golog "$out/fuzz_library/"
cp "$here"/seeds/*.formula "$out/fuzz_formula/"
cp "$here"/seeds/*.state "$here"/seeds/*.plan "$out/fuzz_state_plan/"

# `word` n times, joined by `sep`.
repeat() { awk -v w="$1" -v s="$2" -v n="$3" 'BEGIN { for (i = 1; i <= n; i++) printf "%s%s", w, (i < n ? s : "") }'; }

lib=$out/fuzz_library
{ echo "proc deep()"; repeat "(" "" 2000; echo -n "goTo(l0)"; repeat ")*" "" 2000; echo; echo end; } >"$lib/hostile_star_2000.golog"
{ echo -n "proc test() ?("; repeat "(" "" 11000; echo -n true; repeat ")" "" 11000; echo ") end"; } >"$lib/hostile_parens_11000.golog"
{ echo "proc long()"; repeat "nil" "; " 80000; echo; echo end; } >"$lib/hostile_nil_80000.golog"
{ echo "proc nested()"; repeat "if true then" " " 30000; echo -n " nil "; repeat "end" " " 30000; echo; echo end; } >"$lib/hostile_if_30000.golog"
{ echo "proc choice()"; repeat "goTo(l0)" " | " 45000; echo; echo end; } >"$lib/hostile_choice_45000.golog"
{ echo -n "pred all() := "; for i in $(seq 10); do echo -n "forall x$i in Place: "; done; echo "x1 = x1 | !(x1 = x1)."
  echo "proc t() ?(all()) end"; } >"$lib/hostile_forall_10.golog"

formula=$out/fuzz_formula
{ repeat "(" "" 11000; echo -n true; repeat ")" "" 11000; } >"$formula/hostile_parens_11000.formula"
repeat "true" " | " 45000 >"$formula/hostile_or_45000.formula"
repeat "!" "" 30000 >"$formula/hostile_not_30000.formula"; echo true >>"$formula/hostile_not_30000.formula"
{ for i in $(seq 10); do echo -n "forall x$i in Place: "; done; echo "x1 = x1"; } >"$formula/hostile_forall_10.formula"

# A goal formula nested deep inside an otherwise valid scenario, and YAML nested deep.
{ sed '/^goal:/,$d' "$root/scenarios/single.yaml"; echo "goal:"; echo -n "  formula: \""
  repeat "(" "" 11000; echo -n "on(p1, l2)"; repeat ")" "" 11000; echo '"'; } >"$out/fuzz_scenario/hostile_goal_parens.yaml"
{ echo -n "world: "; repeat "[" "" 20000; repeat "]" "" 20000; echo; } >"$out/fuzz_scenario/hostile_yaml_nesting.yaml"
