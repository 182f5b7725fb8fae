#!/bin/sh
# A submission that hangs at start-up in every check (an endless loop in a static initializer of
# each task file) costs a few timeouts, not one per check: once its runs that timed out took 20 s
# in a build (2 timeouts of 10 s), that build's other checks are not run, each saying so and why
# (grading/instructor/grading.md). With two builds' checks at once (the default) the grade's own budget is the
# four builds' together, so each build has exactly its 2 timeouts. And a submission that hangs
# in Tasks 2 and 3 only loses only their points: the Task 1 and Task 4 builds pass every check.
# Usage: hang_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR CACHE_DIR. Relies on sh, jq.
set -eu
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) work=$3 cache=$4
fail() { echo "FAIL: $*" >&2; exit 1; }
[ "$(id -u)" = 0 ] || export GRADE_OPTIONS="${GRADE_OPTIONS:-} --unconfined"
export GRADE_JOBS=2  # two builds at once, whatever JOBS the caller has (make test JOBS=1)
rm -rf "$work"; mkdir -p "$work" "$cache"; work=$(cd "$work" && pwd)
# shellcheck source=../support/reach.sh
. "$src/tests/support/reach.sh"
# shellcheck source=../support/regions.sh
. "$src/tests/support/regions.sh"
[ ! -x "$ref/grading/asst4-sandbox" ] || skip_unless_reachable "$work" "$(sandbox_level "$ref/grading/asst4-sandbox")"

sub=$work/hangs
mkdir -p "$sub"
# In each task's own region of each file, so that every build hangs.
for f in $(cat "$src/grading/task-files.txt"); do
  cp "$src/$f" "$sub/$f"
  for task in $(awk -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/regions.awk" -v output=tasks "$src/$f"); do
    echo "[[maybe_unused]] static const int kHang$task = [] { for (volatile int spin = 0;; spin = spin + 1) {} return 0; }();" |
      into_region "$sub/$f" "$task"
  done
done
status=0
GRADE_FRESH=1 "$src/grading/pipeline/grade.sh" "$src" "$ref" "$sub" "$work/report" "$cache" >"$work/grade.log" 2>&1 || status=$?
[ $status -eq 1 ] || fail "exit status $status, not 1: $(tail -3 "$work/grade.log")"
json=$work/report/report.json
total=$(jq '.checks | length' "$json")
timed_out=$(jq '[.checks[] | select(.reason | startswith("timed out"))] | length' "$json")
not_run=$(jq '[.checks[] | select(.reason | startswith("not run: the "))] | length' "$json")
other=$(jq -r '.checks[] | select((.reason | startswith("timed out") or startswith("not run: the ")) | not) | .name' "$json")
[ -z "$other" ] || fail "checks neither timed out nor said why they were not run: $other"
for task in 1 2 3 4; do
  n=$(jq --argjson t $task '[.checks[] | select(.task == $t and (.reason | startswith("timed out")))] | length' "$json")
  [ "$n" -eq 2 ] || fail "Task $task's build: $n runs timed out, not 2"
done
[ "$((timed_out + not_run))" -eq "$total" ] || fail "$timed_out timed out and $not_run not run of $total checks"
jq -e '[.checks[] | select(.reason | startswith("not run: the ")) | .reason | test("timed out in [0-9]+ checks")] | all' "$json" \
  >/dev/null || fail "a check not run does not say which timeouts stopped it"
[ "$(jq '.score' "$json")" = 0 ] || fail "score $(jq '.score' "$json"), not 0"
echo "a program that hangs everywhere: $timed_out runs timed out (2 a build), the other $not_run of $total checks not run, each saying why"

# ---- hangs in Tasks 2 and 3 only: picker.cpp and scenegraph.cpp are the submission's only in
# their own task's build
sub=$work/hangs-in-2-and-3
mkdir -p "$sub"
for f in $(cat "$src/grading/task-files.txt"); do cp "$src/$f" "$sub/"; done
echo '[[maybe_unused]] static const int kHang = [] { for (volatile int spin = 0;; spin = spin + 1) {} return 0; }();' | into_region "$sub/picker.cpp" 2
echo '[[maybe_unused]] static const int kHang = [] { for (volatile int spin = 0;; spin = spin + 1) {} return 0; }();' | into_region "$sub/scenegraph.cpp" 3
status=0
GRADE_FRESH=1 "$src/grading/pipeline/grade.sh" "$src" "$ref" "$sub" "$work/report-2-3" "$cache" >"$work/grade-2-3.log" 2>&1 || status=$?
[ $status -eq 1 ] || fail "hangs in 2 and 3: exit status $status, not 1: $(tail -3 "$work/grade-2-3.log")"
json=$work/report-2-3/report.json
failed=$(jq -r '.checks[] | select((.task == 1 or .task == 4) and (.passed | not)) | "\(.name): \(.reason)"' "$json")
[ -z "$failed" ] || fail "hangs in 2 and 3: checks of Tasks 1 and 4 failed: $failed"
passed=$(jq '[.checks[] | select((.task == 2 or .task == 3) and .passed)] | length' "$json")
[ "$passed" -eq 0 ] || fail "hangs in 2 and 3: $passed checks of Tasks 2 and 3 passed"
score=$(jq '.score' "$json")
weights=$(jq '[.tasks[] | select(.task == 1 or .task == 4) | .weight] | add' "$json")
[ "$score" = "$weights" ] || fail "hangs in 2 and 3: score $score, not the weights of Tasks 1 and 4 ($weights)"
echo "a program that hangs in Tasks 2 and 3: score $score, every check of Tasks 1 and 4 passed"
