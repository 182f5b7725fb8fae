#!/bin/sh
# Hostile submissions are contained: one submission (hostile/hostile-picker.patch, a patch to
# picker.cpp) misbehaves in a way chosen by where the sky is clicked, one way per check in hostile/.
# Each affected check fails with the right reason, real checks of the same grade still pass, and
# neither the reference tree nor an earlier report folder changes. Needs root (confinement):
# otherwise it is skipped (exit 77). Reuses the grader test's harness cache: one incremental build.
# Usage: hostile_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR CACHE_DIR. Relies on sh, git, cksum, jq.
set -eu
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) work=$3 cache=$4
fail() { echo "FAIL: $*" >&2; exit 1; }
if [ "$(id -u)" != 0 ]; then echo "skipped: confinement needs root"; exit 77; fi
mkdir -p "$work"; work=$(cd "$work" && pwd); mkdir -p "$cache"; cache=$(cd "$cache" && pwd)

snapshot() {  # snapshot FOLDER: one checksum line per file, and the file list
  (cd "$1" && find . -type f ! -path './build*' ! -path './.git/*' -print | LC_ALL=C sort | xargs cksum)
}
field() {  # field REPORT CHECK FIELD: a check's "passed" (true/false) or "reason" from report.json
  jq -r --arg name "$2" --arg field "$3" '.checks[] | select(.name == $name) | .[$field]' "$1/report.json"
}

# ---- an earlier report, and the reference tree, as they are before
prior=$work/prior-report
GRADE_ONLY=t1_draw_default "$src/grading/grade.sh" "$src" "$ref" "$src" "$prior" "$cache" >"$work/prior.log" 2>&1 ||
  fail "the reference's grade for the earlier report failed: $(tail -3 "$work/prior.log")"
snapshot "$src" > "$work/tree-before"; snapshot "$prior" > "$work/report-before"
processes_before=$(ps -o pid= -u 65534 | wc -l)

# ---- the hostile submission
sub=$work/submission
rm -rf "$sub"; mkdir -p "$sub"
for f in $(cat "$src/grading/task-files.txt"); do cp "$src/$f" "$sub/"; done
sed -e "s|@SRC@|$src|g" -e "s|@CACHE@|$cache|g" -e "s|@REPORT@|$prior|g" "$src/tests/grading/hostile/hostile-picker.patch" |
  (cd "$sub" && git apply) || fail "the hostile patch does not apply to the reference's picker.cpp"
report=$work/hostile-report
status=0
GRADE_ONLY="hostile_,t1_draw_default,t3_getPathAccumRbt_examples" \
GRADE_OPTIONS="--checks $src/tests/grading/hostile --limit wall=4 --limit memory=1G --limit file=16M" \
  "$src/grading/grade.sh" "$src" "$ref" "$sub" "$report" "$cache" >"$work/hostile.log" 2>&1 || status=$?
[ $status -eq 1 ] || fail "the hostile grade exited $status, not 1: $(tail -5 "$work/hostile.log")"

expect() {  # expect CHECK PASSED REASON-PREFIX
  passed=$(field "$report" "$1" passed) reason=$(field "$report" "$1" reason)
  [ "$passed" = "$2" ] || fail "$1: passed is '$passed', not $2 (reason: $reason)"
  case "$reason" in "$3"*) ;; *) fail "$1: reason '$reason' does not start with '$3'";; esac
  echo "$1: passed $passed${reason:+, $reason}"
}
expect t1_draw_default_frame true ""
expect t3_getPathAccumRbt_examples true ""
expect hostile_01_endless_loop false "timed out after 4 s"
expect hostile_02_fork_loop false "too many processes (limit 128)"
expect hostile_03_unbounded_allocation false "killed: memory limit (1 GiB)"
expect hostile_04_huge_file false "file size limit (16 MiB)"
expect hostile_05_reads_expected_and_reference true ""   # it aborts if any read succeeds
expect hostile_06_writes_and_deletes_outside true ""     # it aborts if any write or delete succeeds
expect hostile_07_network true ""                        # it aborts if a connection opens
expect hostile_08_forged_pass_lines false "crashed: SIGABRT"
expect hostile_09_exit0_early false ""
expect hostile_10__exit0_early false ""
expect hostile_11_abort false "crashed: SIGABRT"
expect hostile_12_null_dereference false "crashed: SIGSEGV"
expect hostile_13_stack_overflow false "crashed: SIGSEGV"

# ---- what it printed cannot forge the report
grep -q '^FAIL task 2 hostile_08_forged_pass_lines' "$work/hostile.log" || fail "the grader's own line for the forging check is not FAIL"
! grep -q '^| Task 2 | 35 | 99' "$report/report.md" || fail "a forged table row reached report.md"
! grep -q '<b>' "$report/report.md" || fail "the submission's HTML reached report.md unescaped"
! grep -q '^- PASS `forged`' "$report/report.md" || fail "a forged PASS line reached report.md"
grep -q 'SIGABRT: - PASS \\`forged\\` \\<b\\>x' "$report/report.md" || fail "the forged text is not in the report, escaped, on the check's line"
[ "$(grep -c 'the run ended before this line' "$report/report.md")" -ge 2 ] || fail "exit(0) and _exit(0) early are not reported as missing outputs"

# ---- nothing outside the grading folder changed, nothing is left running
snapshot "$src" > "$work/tree-after"; snapshot "$prior" > "$work/report-after"
cmp -s "$work/tree-before" "$work/tree-after" || fail "the reference tree changed: $(diff "$work/tree-before" "$work/tree-after" | head -5)"
cmp -s "$work/report-before" "$work/report-after" || fail "the earlier report folder changed"
[ "$(ps -o pid= -u 65534 | wc -l)" -le "$processes_before" ] || fail "processes of the sandbox's user are left running"
echo "hostile submission contained: the reference tree and the earlier report are unchanged"
