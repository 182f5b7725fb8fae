#!/bin/sh
# A hostile build is contained: submissions whose picker.cpp tries to compile in the reference's
# code or the instructor's files (#include by absolute and relative paths, .incbin of a private
# check) or reads /dev/zero do not compile, each with a reason, and score no Task 2 points; a
# real mistake in the same grade's other files is unaffected. Needs build/grading/asst4-sandbox
# (otherwise skipped, exit 77). Reuses the grader test's harness cache.
# Usage: hostile_build_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR CACHE_DIR. Relies on sh.
set -eu
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) work=$3 cache=$4
fail() { echo "FAIL: $*" >&2; exit 1; }
[ -x "$ref/grading/asst4-sandbox" ] || { echo "skipped: no $ref/grading/asst4-sandbox"; exit 77; }
mkdir -p "$work" "$cache"; work=$(cd "$work" && pwd); cache=$(cd "$cache" && pwd)

up=$(printf '../%.0s' $(seq 40))  # from wherever the compile runs, up to /
private=$(ls "$src"/grading/instructor/checks/*.check | head -1)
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
  echo "$attack" > "$sub/picker.cpp"
  status=0
  GRADE_ONLY=t2_pick_sky,t3_getPathAccumRbt_examples "$src/grading/pipeline/grade.sh" "$src" "$ref" "$sub" "$sub-report" "$cache" \
    >"$sub.log" 2>&1 || status=$?
  [ $status -eq 1 ] || fail "attack $n ($attack): exit $status, not 1: $(tail -3 "$sub.log")"
  grep -q '^FAIL task 2 t2_pick_sky' "$sub.log" || fail "attack $n ($attack): Task 2's check passes"
  grep -q '^pass task 3 t3_getPathAccumRbt_examples' "$sub.log" || fail "attack $n ($attack): Task 3's check fails"
  grep -q '"file": "picker.cpp"' "$sub-report/report.json" || fail "attack $n ($attack): picker.cpp is not reported as not compiling"
  echo "attack $n, $attack: does not compile: $(sed -n 's/.*- `picker.cpp`: //p' "$sub-report/report.md" | head -1)"
done
