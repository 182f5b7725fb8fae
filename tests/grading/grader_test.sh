#!/bin/sh
# make grade grades: the reference's task files pass every check, the starter's fail every Task 2
# and Task 3 check; each seeded mistake
# (grading/mistakes/*.patch, a small patch to one region) fails the check its header names; a task
# file that does not compile fails only the checks that need it; a folder that is not a submission
# exits 2. All grades share one built harness (WORK_DIR/cache), so each rebuilds one file.
# Usage: grader_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR. Relies on sh, git (git apply), jq.
set -eu
src=$1 ref=$2 work=$3
cache=$work/cache
fail() { echo "FAIL: $*" >&2; exit 1; }
task_files=$(cat "$src/grading/task-files.txt")
# Confinement needs root; elsewhere these grades run with limits only (the hostile test needs it).
[ "$(id -u)" = 0 ] || export GRADE_OPTIONS="${GRADE_OPTIONS:-} --unconfined"
mkdir -p "$work"

reference_submission() {  # reference_submission DIR: the reference's task files
  rm -rf "$1"; mkdir -p "$1"
  for f in $task_files; do cp "$src/$f" "$1/"; done
}
grade() {  # grade SUBMISSION REPORT [ONLY]: the exit status in $status
  status=0
  GRADE_ONLY=${3:-} "$src/grading/grade.sh" "$src" "$ref" "$1" "$2" "$cache" >"$2.log" 2>&1 || status=$?
}
check_result() {  # check_result REPORT NAME: prints true or false, the check's "passed"
  jq -r --arg name "$2" '.checks[] | select(.name == $name) | .passed' "$1/report.json"
}

# ---- the reference passes every check
reference_submission "$work/reference"
grade "$work/reference" "$work/reference-report"
[ $status -eq 0 ] || fail "the reference does not pass every check (exit $status): $(grep FAIL "$work/reference-report.log")"
checks=$(grep -c '^pass ' "$work/reference-report.log")
echo "reference: all $checks checks pass"

# ---- the starter's task files fail every Task 2 and Task 3 check, public and private
sub=$work/starter
rm -rf "$sub"; mkdir -p "$sub"
for f in $task_files; do awk -f "$src/grading/regions.awk" "$src/$f" > "$sub/$f"; done
grade "$sub" "$sub-report"
[ $status -eq 1 ] || fail "the starter's files: exit $status, not 1"
! grep -q '^pass task [23] ' "$sub-report.log" || fail "the starter passes $(grep '^pass task [23] ' "$sub-report.log")"
echo "starter: every Task 2 and 3 check fails ($(grep -c '^FAIL task [23] ' "$sub-report.log") checks)"

# ---- each seeded mistake fails the check named in its header
mistakes=0
for patch in "$src"/grading/mistakes/*.patch; do
  name=$(basename "$patch" .patch)
  check=$(sed -n 's/^# check: //p' "$patch")
  [ -n "$check" ] || fail "$patch names no check"
  sub=$work/mistake-$name
  reference_submission "$sub"
  (cd "$sub" && git apply "$patch") || fail "$patch does not apply to the reference's task files"
  grade "$sub" "$sub-report" "$check"
  [ $status -eq 1 ] || fail "$name: grading exited $status, not 1: $(tail -3 "$sub-report.log")"
  [ "$(check_result "$sub-report" "$check")" = false ] || fail "$name: check $check does not fail"
  echo "mistake $name: fails $check"
  mistakes=$((mistakes + 1))
done
[ $mistakes -ge 10 ] || fail "only $mistakes seeded mistakes"

# ---- a file that does not compile: reported with its first error; only the checks that need it fail
sub=$work/compile-error
reference_submission "$sub"
printf '\nint broken( { return 0; }\n' >> "$sub/picker.cpp"
grade "$sub" "$sub-report" "t2_pick_sky"
[ $status -eq 1 ] || fail "compile error: exit $status, not 1"
jq -e '.compile_errors | any(.file == "picker.cpp")' "$sub-report/report.json" >/dev/null || fail "the report does not name picker.cpp as not compiling"
grep -q 'picker.cpp:[0-9]*:[0-9]*: error' "$sub-report/report.md" || fail "the report does not quote the compiler's error"
grep -q 'does not compile' "$sub-report/report.md" || fail "the Task 2 check does not say why it failed"
grade "$sub" "$sub-report-task3" "t3_getPathAccumRbt"
[ $status -eq 0 ] || fail "Task 3's probe checks do not pass while picker.cpp does not compile (exit $status)"
echo "compile error in picker.cpp: Task 2 checks fail with the error, Task 3's probes pass"

# ---- not a submission
mkdir -p "$work/empty"
grade "$work/empty" "$work/empty-report"
[ $status -eq 2 ] || fail "an empty folder: exit $status, not 2"
grade "$work/no-such-folder" "$work/none-report"
[ $status -eq 2 ] || fail "a missing folder: exit $status, not 2"
echo "not a submission: exit 2"
