#!/bin/sh
# The report always arrives, whole and fresh: a program that prints bytes that are not UTF-8, a
# compile error quoting a Latin-1 file, a binary task file and a report folder reused for a new
# grade each give a report.json that parses (jq) and a report.md that is valid UTF-8, with the
# bytes shown as \xNN and no path of the grader's; the reused folder keeps no file of the old
# grade; a grader that fails after starting still writes its report and exits 3.
# Usage: report_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR CACHE_DIR. Relies on sh, jq, iconv.
# Reuses the grader test's harness cache: each grade rebuilds one task file.
set -eu
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) work=$3 cache=$4
fail() { echo "FAIL: $*" >&2; exit 1; }
[ "$(id -u)" = 0 ] || export GRADE_OPTIONS="${GRADE_OPTIONS:-} --unconfined"
rm -rf "$work"; mkdir -p "$work" "$cache"; work=$(cd "$work" && pwd); cache=$(cd "$cache" && pwd)
# shellcheck source=../support/reach.sh
. "$src/tests/support/reach.sh"
# shellcheck source=../support/regions.sh
. "$src/tests/support/regions.sh"
[ ! -x "$ref/grading/asst4-sandbox" ] || skip_unless_reachable "$work" "$(sandbox_level "$ref/grading/asst4-sandbox")"

reference_submission() {  # reference_submission DIR: the reference's task files
  rm -rf "$1"; mkdir -p "$1"
  for f in $(cat "$src/grading/task-files.txt"); do cp "$src/$f" "$1/"; done
}
grade() {  # grade SUBMISSION REPORT ONLY: the exit status in $status
  status=0
  GRADE_ONLY=$3 "$src/grading/pipeline/grade.sh" "$src" "$ref" "$1" "$2" "$cache" >"$2.log" 2>&1 || status=$?
}
valid_report() {  # valid_report REPORT WHAT: report.json parses, report.md is UTF-8, no grader path in either
  jq -e '.format == 1 and (.checks | length) > 0' "$1/report.json" >/dev/null ||
    fail "$2: report.json is missing or not JSON: $(tail -3 "$1.log")"
  iconv -f UTF-8 -t UTF-8 "$1/report.md" >/dev/null 2>&1 || fail "$2: report.md is missing or not UTF-8"
  ! grep -q "$cache" "$1/report.json" "$1/report.md" || fail "$2: the report shows the grader's folders: $(grep -h "$cache" "$1/report.md" | head -2)"
}

# ---- a program that prints bytes that are not UTF-8 (Latin-1 and stray bytes), then fails
sub=$work/prints-latin1
reference_submission "$sub"
printf '#include <cstdio>\n#include <cstdlib>\nnamespace { const int kNoise = [] { std::fputs("caf\\xe9 \\xff\\xfe\\n", stderr); std::exit(1); return 0; }(); }\n' | into_region "$sub/picker.cpp" 2
grade "$sub" "$sub-report" t2_pick_sky_activates_nothing
[ $status -eq 1 ] || fail "non-UTF-8 output: exit $status, not 1: $(tail -3 "$sub-report.log")"
valid_report "$sub-report" "non-UTF-8 output"
reason=$(jq -r '.checks[] | select(.name == "t2_pick_sky_activates_nothing") | .reason' "$sub-report/report.json")
case "$reason" in *'caf\xE9 \xFF\xFE'*) ;; *) fail "non-UTF-8 output: the reason does not show the bytes escaped: $reason";; esac
echo "non-UTF-8 program output: valid report, reason: $reason"

# ---- a compile error that quotes a Latin-1 line
sub=$work/latin1-compile-error
reference_submission "$sub"
printf '#error caf\351 cr\350me\n' | into_region "$sub/picker.cpp" 2
grade "$sub" "$sub-report" t2_pick_sky_activates_nothing
[ $status -eq 1 ] || fail "Latin-1 compile error: exit $status, not 1: $(tail -3 "$sub-report.log")"
valid_report "$sub-report" "Latin-1 compile error"
error=$(jq -r '.compile_errors[] | select(.file == "picker.cpp") | .error' "$sub-report/report.json")
case "$error" in *'caf\xE9'*) ;; *) fail "Latin-1 compile error: not quoted with the byte escaped: $error";; esac
jq -e '.checks[] | select(.name == "t2_pick_sky_activates_nothing") | .not_compiled == "picker.cpp"' \
  "$sub-report/report.json" >/dev/null || fail "Latin-1 compile error: the check does not say picker.cpp did not compile"
grep -q 'failed because `picker.cpp` does not compile' "$sub-report/report.md" || fail "report.md does not say why the check failed"
echo "Latin-1 compile error: valid report, error: $error"

# ---- a binary task file
sub=$work/binary-task-file
reference_submission "$sub"
head -c 3000 "$ref/asst4-headless" > "$sub/asst4.cpp"
grade "$sub" "$sub-report" t4_robot1_follows_the_handouts_rule  # asst4.cpp is Task 4's
[ $status -eq 1 ] || fail "binary asst4.cpp: exit $status, not 1: $(tail -3 "$sub-report.log")"
valid_report "$sub-report" "binary task file"
jq -e '.notes | any(test("^asst4.cpp.s TASK markers do not match"))' "$sub-report/report.json" >/dev/null ||
  fail "binary asst4.cpp is not reported as a file whose regions cannot be read: $(jq -c .notes "$sub-report/report.json")"
echo "binary task file: valid report, asst4.cpp's regions cannot be read (the starter's are graded)"

# ---- a report folder reused for a new grade keeps nothing of the old one
report=$work/reused-report
mkdir -p "$report/runs"
echo "Score: **100.0 / 100**" > "$report/report.md"; echo '{}' > "$report/report.json"
echo stale > "$report/t9_old_check.png"; echo stale > "$report/runs/stale.txt"
reference_submission "$work/reference"
grade "$work/reference" "$report" t1_draw_default_frame
[ $status -eq 0 ] || fail "reused report folder: exit $status, not 0: $(tail -3 "$report.log")"
valid_report "$report" "reused report folder"
[ ! -e "$report/t9_old_check.png" ] && [ ! -e "$report/runs/stale.txt" ] || fail "a file of the old grade survives"
[ "$(jq '.checks | length' "$report/report.json")" = 1 ] || fail "the reused folder's report.json is not the new grade's"
! ls -a "$work" | grep -q '\.tmp-\|\.old-' || fail "a temporary report folder is left beside the report: $(ls -a "$work")"
echo "reused report folder: only the new grade's files"

# ---- the grader fails after it started (the reference program cannot make an expected file): exit 3, report written
report=$work/grader-fails
printf '#!/bin/sh\nexit 7\n' > "$work/failing-reference"; chmod +x "$work/failing-reference"
status=0
"$ref/grading/asst4-grade" --checks "$src/grading/checks/public" --only t1_draw_default_frame,t1_view_from_moved \
  --headless "$ref/asst4-headless" --probe "$ref/grading/asst4-probe" --reference "$work/failing-reference" \
  --expected "$work/no-expected" --out "$report" --unconfined >"$report.log" 2>&1 || status=$?
[ $status -eq 3 ] || fail "a failing grader: exit $status, not 3: $(tail -3 "$report.log")"
jq -e '.complete == false and (.grader_error | test("reference program failed")) and (.checks | length) == 2' \
  "$report/report.json" >/dev/null || fail "a failing grader's report.json does not say so: $(cat "$report/report.json")"
grep -q 'The grade is incomplete' "$report/report.md" || fail "a failing grader's report.md does not say so"
echo "a failing grader: exit 3, the report says what failed"
