#!/bin/sh
# A right answer written differently from the reference's is a right answer: each submission in
# tests/grading/right-answers/ (the reference's task files with the regions of the tasks its
# header names rewritten, other statements, other orders, the handout's hints taken literally)
# grades 100 / 100. Shares the grader test's harness and object cache.
# Usage: right_answers_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR [CACHE_DIR]. Relies on sh, git (git apply).
set -eu
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) work=$3
cache=${4:-$work/cache}
fail() { echo "FAIL: $*" >&2; exit 1; }
[ "$(id -u)" = 0 ] || export GRADE_OPTIONS="${GRADE_OPTIONS:-} --unconfined"
mkdir -p "$work"
# shellcheck source=../support/reach.sh
. "$src/tests/support/reach.sh"
[ ! -x "$ref/grading/asst4-sandbox" ] || skip_unless_reachable "$work" "$(sandbox_level "$ref/grading/asst4-sandbox")"
count=0
for patch in "$src"/tests/grading/right-answers/*.patch; do
  name=$(basename "$patch" .patch)
  sub=$work/$name
  rm -rf "$sub" "$sub-report"; mkdir -p "$sub"
  for f in $(cat "$src/grading/task-files.txt"); do cp "$src/$f" "$sub/"; done
  (cd "$sub" && git apply "$patch") || fail "$name does not apply to the reference's task files"
  status=0
  "$src/grading/pipeline/grade.sh" "$src" "$ref" "$sub" "$sub-report" "$cache" >"$sub-report.log" 2>&1 || status=$?
  [ $status -eq 0 ] || fail "$name ($(sed -n 's/^# what: //p' "$patch")): exit $status, not 0: $(grep -v '^pass' "$sub-report.log" | tail -8)"
  grep -q '^score 100 ' "$sub-report.log" || fail "$name: $(grep '^score' "$sub-report.log")"
  jq -e '[.checks[].diagnoses[]?] | length == 0' "$sub-report/report.json" >/dev/null ||
    fail "$name: a right answer is diagnosed as a mistake: $(jq -c '[.checks[] | select((.diagnoses // []) | length > 0) | .name]' "$sub-report/report.json")"
  echo "$name: 100 / 100"
  count=$((count + 1))
done
[ $count -ge 3 ] || fail "only $count right answers"
