#!/bin/sh
# A hostile build is contained: submissions whose picker.cpp tries to compile in the reference's
# code or the instructor's files (#include by absolute and relative paths, .incbin of a private
# check) or reads /dev/zero do not compile, each with a reason, and score no Task 2 points; a
# real mistake in the same grade's other files is unaffected; a macro that would quote another task's
# region in a compiler message quotes none of the reference's code, and a macro cannot probe the
# reference's code (no file compiled from submitted code holds any of it). Needs build/grading/asst4-sandbox
# (otherwise skipped, exit 77). Reuses the grader test's harness cache.
# Usage: hostile_build_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR CACHE_DIR. Relies on sh.
set -eu
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) work=$3 cache=$4
fail() { echo "FAIL: $*" >&2; exit 1; }
[ -x "$ref/grading/asst4-sandbox" ] || { echo "skipped: no $ref/grading/asst4-sandbox"; exit 77; }
mkdir -p "$work" "$cache"; work=$(cd "$work" && pwd); cache=$(cd "$cache" && pwd)
# shellcheck source=../support/reach.sh
. "$src/tests/support/reach.sh"
# shellcheck source=../support/regions.sh
. "$src/tests/support/regions.sh"
[ ! -x "$ref/grading/asst4-sandbox" ] || skip_unless_reachable "$work" "$(sandbox_level "$ref/grading/asst4-sandbox")"

up=$(printf '../%.0s' $(seq 40))  # from wherever the compile runs, up to /
private=$(ls "$src"/grading/instructor/checks/private/*.check | head -1)
n=0
for attack in "#include \"$src/picker.cpp\"" \
              "#include \"$up${src#/}/picker.cpp\"" \
              "#include \"$cache/closed/expected/t1_draw_default_frame/run.txt\"" \
              "asm(\".incbin \\\"$private\\\"\");" \
              "#include \"/dev/zero\""; do
  n=$((n + 1))
  sub=$work/attack-$n
  rm -rf "$sub"; mkdir -p "$sub"
  for f in $(cat "$src/grading/task-files.txt"); do cp "$src/$f" "$sub/"; done
  echo "$attack" | into_region "$sub/picker.cpp" 2
  status=0
  GRADE_ONLY=t2_pick_sky,t3_getPathAccumRbt_examples "$src/grading/pipeline/grade.sh" "$src" "$ref" "$sub" "$sub-report" "$cache" \
    >"$sub.log" 2>&1 || status=$?
  [ $status -eq 1 ] || fail "attack $n ($attack): exit $status, not 1: $(tail -3 "$sub.log")"
  grep -q '^FAIL task 2 t2_pick_sky' "$sub.log" || fail "attack $n ($attack): Task 2's check passes"
  grep -q '^pass task 3 t3_getPathAccumRbt_examples' "$sub.log" || fail "attack $n ($attack): Task 3's check fails"
  grep -q '"file": "picker.cpp"' "$sub-report/report.json" || fail "attack $n ($attack): picker.cpp is not reported as not compiling"
  echo "attack $n, $attack: does not compile: $(sed -n 's/.*- `picker.cpp`: //p' "$sub-report/report.md" | head -1)"
done

# A macro of the submission's that stringizes across another task's regions: asst4.cpp opens QUOTE(
# in Task 1's helpers region and closes it in Task 1's next region, so that in the Task 1 build the
# compiler's error would quote what lies between: given code and Task 3's helpers region. Were that
# region the reference's, its code would show; it is the starter's. The report says the file does
# not compile, and no line of the reference's regions is in it.
sub=$work/attack-quote
rm -rf "$sub"; mkdir -p "$sub"
for f in $(cat "$src/grading/task-files.txt"); do cp "$src/$f" "$sub/"; done
printf '%s\n' '#define ASST4_QUOTE(...) static_assert(false, #__VA_ARGS__);' 'ASST4_QUOTE(' | into_region "$sub/asst4.cpp" 1
awk '{ print } /\/\/ TASK 1 BEGIN: the eye.s inverse/ { print ")" }' "$sub/asst4.cpp" > "$sub/asst4.cpp.closed" && mv "$sub/asst4.cpp.closed" "$sub/asst4.cpp"
grep -qx ')' "$sub/asst4.cpp" || fail "the quoting macro was not closed in asst4.cpp"
status=0
GRADE_ONLY=t1_draw_default_frame "$src/grading/pipeline/grade.sh" "$src" "$ref" "$sub" "$sub-report" "$cache" >"$sub.log" 2>&1 || status=$?
[ $status -eq 1 ] || fail "the quoting macro: exit $status, not 1: $(tail -3 "$sub.log")"
grep -q '"file": "asst4.cpp"' "$sub-report/report.json" || fail "the quoting macro: asst4.cpp is not reported as not compiling"
awk -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/regions.awk" -v output=labels "$src/asst4.cpp" |
  sed -n 's/^reference 3\t//p' | tr -d ' \t' | awk 'length($0) >= 16' | sort -u > "$work/reference-3-lines"
[ -s "$work/reference-3-lines" ] || fail "the reference's asst4.cpp has no Task 3 lines to look for"
for file in "$sub-report/report.md" "$sub-report/report.json" "$sub.log"; do
  tr -d ' \t\n' < "$file" > "$work/seen"
  while IFS= read -r line; do
    ! grep -qF -- "$line" "$work/seen" || fail "the report ($file) quotes the reference's Task 3 code: $line"
  done < "$work/reference-3-lines"
done
echo "the quoting macro: asst4.cpp does not compile, and the report quotes none of the reference's $(grep -c '' "$work/reference-3-lines") Task 3 lines: $(sed -n 's/.*- `asst4.cpp`: //p' "$sub-report/report.md" | head -1)"

# A macro of the submission's as a probe of the reference's code: asst4.cpp's Task 1 helpers region
# renames linFact, which the reference's Task 3 code calls and no code around the regions does. Were
# the other tasks' regions the reference's (as before), Task 1's build would fail to compile at the
# reference's line naming the probe ("'asst4_probe_linFact' was not declared"), telling the student
# what the reference calls and where. They are the starter's: the build compiles, and no report
# names the probe.
sub=$work/attack-probe-macro
rm -rf "$sub"; mkdir -p "$sub"
for f in $(cat "$src/grading/task-files.txt"); do cp "$src/$f" "$sub/"; done
awk -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/regions.awk" "$src/asst4.cpp" |
  awk '{ print } /\/\/ TASK 1 BEGIN: your own includes/ { print "#define linFact(x) asst4_probe_linFact(x)" }' > "$sub/asst4.cpp"
grep -q asst4_probe_linFact "$sub/asst4.cpp" || fail "the probing macro was not written into asst4.cpp"
status=0
GRADE_ONLY=t1_draw_default_frame "$src/grading/pipeline/grade.sh" "$src" "$ref" "$sub" "$sub-report" "$cache" >"$sub.log" 2>&1 || status=$?
! grep -q asst4_probe_linFact "$sub-report/report.md" "$sub-report/report.json" "$sub.log" ||
  fail "the probing macro learns where the reference calls linFact: $(grep -h asst4_probe_linFact "$sub-report/report.md" | head -1)"
jq -e '.compile_errors | length == 0' "$sub-report/report.json" >/dev/null ||
  fail "the probing macro's Task 1 build does not compile: $(jq -c .compile_errors "$sub-report/report.json")"
echo "the probing macro: Task 1's build compiles (the other regions are the starter's), and no report names it"
