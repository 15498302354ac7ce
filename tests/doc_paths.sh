#!/usr/bin/env bash
# Fails when a comment, README or doc names a repository path that does not
# exist. A named path is a token that starts with a top-level folder (also
# right after a quote, ${PROJECT_SOURCE_DIR} or $PWD and a slash, as code
# builds paths), a path ending in README.md or CMakeLists.txt, or a bare
# Markdown name (looked for beside its file, then at the root). `*` and
# `<placeholder>` are globs. Names with no_such in them, and lines marked
# `doc_paths: ignore` (a file name a test gives text it never reads), are
# meant not to exist, as are the bare names of the files commands write
# (`outputs` below). The theory, the task language, the scenario format and
# the design are docs/*.md: a path into a `spec` folder, or an upper-case
# design file at the root, is reported wherever it appears.
#
# Usage: tests/doc_paths.sh [FILE...]   (FILEs from the root; default: every
# tracked text file)
set -euo pipefail
cd "$(dirname "$0")/.."

top='(?:reasoning|sim|vision|controller|bench|scenarios|tests|assets|docs|\.ci)'
char='(?:[\w.*-]|<[\w .-]*>)'
# shellcheck disable=SC2016  # the $ here are regular-expression text
start='(?:(?<![\w./<>*$-])|(?<="/)|(?<=PROJECT_SOURCE_DIR}/)|(?<=\$PWD/))'
banned_spec="spec"'/' banned_design="DESIGN"'.md'  # split, so that this file names neither
pattern="$start(?:$top(?:/$char*)+|(?:$char|/)*\\b(?:README\\.md|CMakeLists\\.txt)|$banned_spec$char+|$char+\\.md)"

if (($#)); then
  files=("$@")
else
  mapfile -t files < <(git ls-files -- '*.h' '*.cpp' '*.md' '*.sh' '*.txt' '*.yaml' '*.golog' \
    '*.in' .ci/run)
fi

# Whether the path (a glob; a trailing / asks for a folder) names something,
# looked for from each folder given.
exists() {
  local path=$1 glob dir match
  shift
  glob=$(sed -E 's/<[^<>]*>/*/g' <<<"${path%/}")
  for dir in "$@"; do
    while IFS= read -r match; do
      [[ $path != */ || -d $match ]] && return 0
    done < <(compgen -G "$dir/$glob" || true)
  done
  return 1
}

outputs=' sweep.md '  # written by pegaso sweep into its --out folder

checked=0 missing=0
for file in "${files[@]}"; do
  [ -f "$file" ] || continue
  ignored=" $(grep -n 'doc_paths: ignore' "$file" | cut -d: -f1 | tr '\n' ' ' || true) "
  while IFS=: read -r line path; do
    while [[ $path == *. ]]; do path=${path%.}; done
    [[ -z $path || $path == *no_such* || $ignored == *" $line "* || $outputs == *" $path "* ]] &&
      continue
    checked=$((checked + 1))
    if [[ $path == "$banned_spec"* || $path == "$banned_design" ]]; then
      :  # never cited, even if such a file existed
    elif [[ $path != */* && $path == *.md ]]; then
      exists "$path" "$(dirname "$file")" . && continue
    else
      exists "$path" . && continue
    fi
    echo "$file:$line: names '$path', which does not exist"
    missing=$((missing + 1))
  done < <(grep -noP "$pattern" "$file" || true)
done

if ((missing)); then
  echo "doc_paths: $missing of $checked named paths do not exist" >&2
  exit 1
fi
echo "doc_paths: OK, $checked named paths in ${#files[@]} files exist"
