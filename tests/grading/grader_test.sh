#!/bin/sh
# make grade grades each task alone: the reference's task files pass every check; a submission with
# the reference's code in the regions of some tasks and the starter's in the others passes exactly
# those tasks' checks and scores their weights (within 2 points), for every single task, every task
# but one, and the subsets 1, 1+2, 1+2+3, 1+4, 1+2+4; each seeded mistake (grading/instructor/mistakes/*.patch,
# a small patch to one region) fails the check its header names and costs points only in its own
# part, and each check it fails names it; the signatures keep each failed run's reason, and are
# stale without them or from another grader; a submission whose runs end before writing anything for
# a reason of its own (it aborts at start-up) is named as no mistake, though 06's runs end early too;
# a task file that does not compile fails only its task's checks; a file that lost its region
# markers gets the starter's code in its regions, and the report says so; a change outside the regions
# (given code) is not compiled, and the report names its lines; two grades at once give the scores they give
# one at a time; a folder that is not a submission exits 2, and so does a machine without make. All
# grades share one harness and one object cache (WORK_DIR/cache), so each compiles only the files
# it changed.
# Usage: grader_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR. Relies on sh, awk, git (git apply), jq.
set -eu
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) work=$3
cache=$work/cache
fail() { echo "FAIL: $*" >&2; exit 1; }
task_files=$(cat "$src/grading/task-files.txt")
# Confinement needs root; elsewhere these grades run with limits only (the hostile test needs it).
[ "$(id -u)" = 0 ] || export GRADE_OPTIONS="${GRADE_OPTIONS:-} --unconfined"
mkdir -p "$work"
# The kept results of an earlier run of this test would answer its grades before they are made (the
# harness and the objects stay: they only save time).
rm -rf "$cache/results" "$cache/submissions"
# shellcheck source=../support/reach.sh
. "$src/tests/support/reach.sh"
# shellcheck source=../support/regions.sh
. "$src/tests/support/regions.sh"
# Where the uid level cannot reach the work folder (below /root, say), the grade must refuse and say
# what to open: proved here before the rest skips.
if [ -x "$ref/grading/asst4-sandbox" ] && [ "$(sandbox_level "$ref/grading/asst4-sandbox")" = uid ] &&
   ! (skip_unless_reachable "$work" uid >/dev/null); then
  rm -rf "$work/unreachable"; mkdir -p "$work/unreachable"; cp "$src/picker.cpp" "$work/unreachable/"
  status=0
  "$src/grading/pipeline/grade.sh" "$src" "$ref" "$work/unreachable" "$work/unreachable-report" "$cache" \
    >"$work/unreachable.log" 2>&1 || status=$?
  [ $status -eq 2 ] || fail "a grade at the uid level with an unreachable cache exited $status, not 2: $(tail -3 "$work/unreachable.log")"
  grep -q 'cannot reach the grade cache .*chmod o+x' "$work/unreachable.log" ||
    fail "the refusal does not say what to open: $(tail -3 "$work/unreachable.log")"
  echo "the uid level cannot reach $work: grade.sh refuses, saying what to open"
fi
[ ! -x "$ref/grading/asst4-sandbox" ] || skip_unless_reachable "$work" "$(sandbox_level "$ref/grading/asst4-sandbox")"

weight() { case $1 in 1) echo 20;; 2) echo 35;; 3) echo 35;; 4) echo 10;; esac; }
starter_of() { awk -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/regions.awk" "$src/$1"; }
# mixed DIR "TASKS": the reference's code in the regions of TASKS, the starter's in the others
mixed() {
  rm -rf "$1"; mkdir -p "$1"
  for f in $task_files; do
    starter_of "$f" > "$1/$f.starter"
    awk -v tasks="$2" -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/splice.awk" "$src/$f" "$1/$f.starter" > "$1/$f"
    rm "$1/$f.starter"
  done
}
reference_submission() {  # reference_submission DIR: the reference's task files
  rm -rf "$1"; mkdir -p "$1"
  for f in $task_files; do cp "$src/$f" "$1/"; done
}
grade() {  # grade SUBMISSION REPORT [ONLY]: the exit status in $status, the log in REPORT.log
  status=0
  GRADE_ONLY=${3:-} "$src/grading/pipeline/grade.sh" "$src" "$ref" "$1" "$2" "$cache" >"$2.log" 2>&1 || status=$?
}
score() { sed -n 's/^score \([0-9.]*\) .*/\1/p' "$1.log"; }
near() {  # near SCORE WANT: within 2 points
  awk -v s="$1" -v w="$2" 'BEGIN { d = s - w; exit !(s != "" && d <= 2 && d >= -2) }'
}
check_result() {  # check_result REPORT NAME: prints true or false, the check's "passed"
  jq -r --arg name "$2" '.checks[] | select(.name == $name) | .passed' "$1/report.json"
}

# ---- the reference passes every check
reference_submission "$work/reference"
grade "$work/reference" "$work/reference-report"
[ $status -eq 0 ] || fail "the reference does not pass every check (exit $status): $(grep -v '^pass' "$work/reference-report.log" | tail -5)"
checks=$(grep -c '^pass ' "$work/reference-report.log")
echo "reference: all $checks checks pass"
grep -q 'Ran on the Task 2 build' "$work/reference-report/report.md" || fail "the report does not say which build the checks ran on"

# ---- graded again unchanged: the kept report at once (no compile, link or check); changed in the
# same folder (Task 2 the starter's), a new grade; as a link to the reference's file, the starter's
regrade() {  # regrade SUBMISSION REPORT: grade with the steps' clock in REPORT.clock
  : > "$2.clock"
  status=0
  GRADE_CLOCK=$2.clock "$src/grading/pipeline/grade.sh" "$src" "$ref" "$1" "$2" "$cache" >"$2.log" 2>&1 || status=$?
}
regrade "$work/reference" "$work/again-report"
[ $status -eq 0 ] || fail "the reference graded again exits $status"
grep -q '^kept-report ' "$work/again-report.clock" || fail "the unchanged reference was graded again: $(tr '\n' ' ' < "$work/again-report.clock")"
! grep -qE '^(splice|builds|compile:[^ ]*|link:[0-9]|checks) ' "$work/again-report.clock" ||
  fail "the unchanged reference was spliced, built or checked again: $(tr '\n' ' ' < "$work/again-report.clock")"
jq -S 'del(.checks[].seconds)' "$work/reference-report/report.json" > "$work/first.json"
jq -S 'del(.checks[].seconds)' "$work/again-report/report.json" > "$work/again.json"
cmp -s "$work/first.json" "$work/again.json" || fail "the kept report differs from the first grade's"
rm -rf "$work/changing"; cp -r "$work/reference" "$work/changing"
regrade "$work/changing" "$work/changing-report"
grep -q '^kept-report ' "$work/changing-report.clock" || fail "the same files in another folder were graded again"
starter_of picker.cpp > "$work/changing/picker.cpp"
regrade "$work/changing" "$work/changing-report"
near "$(score "$work/changing-report")" $((100 - $(weight 2))) ||
  fail "Task 2 made the starter's in the same folder scores $(score "$work/changing-report"), not $((100 - $(weight 2))): a stale kept report?"
grep -q '^checks ' "$work/changing-report.clock" || fail "the changed submission's checks did not run"
rm "$work/changing/picker.cpp"; ln -s "$src/picker.cpp" "$work/changing/picker.cpp"
regrade "$work/changing" "$work/linked-report"
near "$(score "$work/linked-report")" $((100 - $(weight 2))) ||
  fail "picker.cpp as a link to the reference's scores $(score "$work/linked-report"), not the starter's $((100 - $(weight 2)))"
grep -q 'picker.cpp is a symbolic link' "$work/linked-report/report.md" || fail "the report of the linked picker.cpp does not say it was a link"
echo "graded again: the kept report when nothing changed; a new grade when a file changed, or became a link"

# ---- some tasks the reference's, the others the starter's: exactly those tasks' checks pass
for tasks in 1 2 3 4 "1 2" "1 2 3" "1 4" "1 2 4" "2 3 4" "1 3 4"; do
  name=tasks-$(echo "$tasks" | tr ' ' '-')
  mixed "$work/$name" "$tasks"
  grade "$work/$name" "$work/$name-report"
  [ $status -eq 1 ] || fail "$name: exit $status, not 1: $(tail -3 "$work/$name-report.log")"
  want=0
  for t in 1 2 3 4; do
    case " $tasks " in
      *" $t "*) want=$((want + $(weight $t)))
                ! grep -q "^FAIL task $t " "$work/$name-report.log" ||
                  fail "$name: a Task $t check fails: $(grep "^FAIL task $t " "$work/$name-report.log" | head -3)";;
      *) ! grep -q "^pass task $t " "$work/$name-report.log" ||
           fail "$name: a Task $t check passes on its starter: $(grep "^pass task $t " "$work/$name-report.log" | head -3)";;
    esac
  done
  near "$(score "$work/$name-report")" $want || fail "$name: score $(score "$work/$name-report"), not $want"
  echo "reference for tasks $tasks, starter for the others: $(score "$work/$name-report") (want $want)"
done

# ---- each seeded mistake fails the check named in its header and costs only its part's points (the
# rubric's part of that check: a mistake in the accumulator costs the accumulator, not the view too)
mistakes=0
public_checks=$(cd "$src/grading/checks/public" && ls ./*.check | sed 's|^\./||; s|\.check$||' | paste -sd, -)
for patch in "$src"/grading/instructor/mistakes/*.patch; do
  name=$(basename "$patch" .patch)
  check=$(sed -n 's/^# check: //p' "$patch")
  [ -n "$check" ] || fail "$patch names no check"
  header=$(cat "$src/grading/checks/public/$check.check" "$src/grading/instructor/checks/private/$check.check" 2>/dev/null || true)
  task=$(printf '%s\n' "$header" | sed -n 's/^# task: //p')
  part=$(printf '%s\n' "$header" | sed -n 's/^# part: //p')
  [ -n "$task" ] || fail "$name: no check $check"
  [ -n "$part" ] || part=$(awk -v t="$task" '$1 == "part" && $3 == t { print $2 }' "$src/grading/checks/rubric.txt")
  points=$(awk -v p="$part" '$1 == "part" && $2 == p { print $4 }' "$src/grading/checks/rubric.txt")
  [ -n "$points" ] || fail "$name: $check's part '$part' is not in the rubric"
  sub=$work/mistake-$name
  reference_submission "$sub"
  (cd "$sub" && git apply "$patch") || fail "$patch does not apply to the reference's task files"
  grade "$sub" "$sub-report"
  [ $status -eq 1 ] || fail "$name: grading exited $status, not 1: $(tail -3 "$sub-report.log")"
  [ "$(check_result "$sub-report" "$check")" = false ] || fail "$name: check $check does not fail"
  # the report names it: every check it fails says this is what happens when it is made
  undiagnosed=$(jq -r --arg m "$name" '[.checks[] | select(.passed | not) | select(any(.diagnoses[]; .mistake == $m) | not) | .name] | join(" ")' "$sub-report/report.json")
  [ -z "$undiagnosed" ] || fail "$name: failed checks that do not name it: $undiagnosed ($(jq -c '[.checks[] | select(.passed | not) | {name, diagnoses: [.diagnoses[].mistake]}]' "$sub-report/report.json"))"
  others=$(jq -r --arg p "$part" '[.checks[] | select(.passed | not) | select(.part != $p) | .name] | join(" ")' "$sub-report/report.json")
  [ -z "$others" ] || fail "$name (Task $task, part $part): checks of other parts fail: $others"
  awk -v s="$(score "$sub-report")" -v w="$points" 'BEGIN { exit !(s >= 100 - w - 0.001) }' ||
    fail "$name: score $(score "$sub-report") is below 100 - part $part's $points points"
  # make check's verdicts: the same files built as make check builds them (its code in every region,
  # the stand-ins doing the other parts' work) give every public check the grade's verdict
  GRADE_AS_SUBMITTED=1 grade "$sub" "$sub-as-submitted" "$public_checks"
  jq -r '[.checks[] | select(.public) | "\(.name) \(.passed)"] | sort | .[]' "$sub-report/report.json" > "$sub-public.grade"
  jq -r '[.checks[] | select(.public) | "\(.name) \(.passed)"] | sort | .[]' "$sub-as-submitted/report.json" > "$sub-public.check"
  [ -s "$sub-public.check" ] && cmp -s "$sub-public.grade" "$sub-public.check" ||
    fail "$name: make check's public verdicts differ from the grade's: $(diff "$sub-public.grade" "$sub-public.check" | grep '^[<>]' | tr '\n' ' ')"
  echo "mistake $name: fails $check, costs $(awk -v s="$(score "$sub-report")" 'BEGIN { print 100 - s }') of part $part's $points points (Task $task); make check gives the public checks the grade's verdicts"
  mistakes=$((mistakes + 1))
done
[ $mistakes -ge 10 ] || fail "only $mistakes seeded mistakes"
jq -e '[.checks[].diagnoses[]] | length == 0' "$work/reference-report/report.json" >/dev/null ||
  fail "the reference gets a diagnosis: $(jq -c '[.checks[] | select(.diagnoses | length > 0) | .name]' "$work/reference-report/report.json")"

# ---- each signature keeps its run's reason for failing, and is keyed by the grader that compares
# them: signatures kept without their reasons (an older grader's), or by another grader, are stale,
# and the next grade makes them again (signatures.sh)
signatures=$cache/closed/signatures
for d in "$signatures"/*/*/; do
  [ -f "$d/reason.txt" ] || fail "the signature $d keeps no reason.txt"
done
harness=$(ls -d "$cache"/harness-* | head -1)
say() {  # say SIGNATURES REFERENCE_BUILD_DIR: current or stale
  SIGNATURES_SAY=1 sh "$src/grading/pipeline/signatures.sh" "$src" "$2" "$harness" "$1" "$cache/closed/expected"
}
[ "$(say "$signatures" "$ref")" = current ] || fail "the signatures just made are not current: $(say "$signatures" "$ref")"
rm -rf "$work/old-signatures"; cp -r "$signatures" "$work/old-signatures"
find "$work/old-signatures" -name reason.txt -exec rm {} +
[ "$(say "$work/old-signatures" "$ref")" = stale ] || fail "signatures without their reasons count as current"
rm -rf "$work/other-grader"; mkdir -p "$work/other-grader/grading"
{ cat "$ref/grading/asst4-grade"; echo; } > "$work/other-grader/grading/asst4-grade"
[ "$(say "$signatures" "$work/other-grader")" = stale ] || fail "the signatures of another grader count as current"
echo "signatures keep their runs' reasons; without them, or from another grader, they are made again"

# ---- runs that end before writing anything for a reason of their own are named as no mistake,
# though mistake 06's runs (IDs from zero) end before writing anything too, at its first pick:
# a Task 2 region of picker.cpp that aborts at start-up
reason06=$signatures/06-ids-from-zero/t2_pick_first_shape_is_not_background
[ -s "$reason06/reason.txt" ] && ! ls "$reason06"/expect-* >/dev/null 2>&1 ||
  fail "mistake 06's run on t2_pick_first_shape_is_not_background is no longer one that ends before writing anything: $(ls "$reason06")"
sub=$work/aborts-at-start-up
reference_submission "$sub"
into_region "$sub/picker.cpp" 2 <<'EOF'
#include <cstdlib>
namespace {
struct AbortsAtStartUp {
  AbortsAtStartUp() { std::abort(); }
} abortsAtStartUp;
}  // namespace
EOF
task2_checks=$(grep -l '^# task: 2$' "$src"/grading/checks/public/*.check "$src"/grading/instructor/checks/private/*.check |
               sed 's|.*/||; s|\.check$||' | paste -sd, -)
grade "$sub" "$sub-report" "$task2_checks"
[ $status -eq 1 ] || fail "the submission that aborts at start-up: exit $status, not 1: $(tail -3 "$sub-report.log")"
jq -e '[.checks[] | select(.name == "t2_pick_first_shape_is_not_background")][0] | (.passed | not) and (.reason | test("SIGABRT"))' \
  "$sub-report/report.json" >/dev/null ||
  fail "the submission that aborts at start-up does not crash in t2_pick_first_shape_is_not_background: $(jq -c '[.checks[] | {name, passed, reason}]' "$sub-report/report.json")"
jq -e '[.checks[].diagnoses[]] | length == 0' "$sub-report/report.json" >/dev/null ||
  fail "the submission that aborts at start-up is named as a mistake: $(jq -c '[.checks[] | select(.diagnoses | length > 0) | {name, reason, diagnoses: [.diagnoses[].mistake]}]' "$sub-report/report.json")"
echo "a submission that aborts at start-up: its $(jq '[.checks[] | select(.passed | not)] | length' "$sub-report/report.json") Task 2 checks fail and none is named as a mistake (06's runs end early too, for their own reason)"

# ---- a mistake written otherwise, with the same effect, is named the same: the view matrix that is
# the eye's RBT itself (mistake 09 writes `return eyeRbt();`), built here by hand from its parts
sub=$work/mistake-by-hand
reference_submission "$sub"
sed 's|^  return inv(eyeRbt());$|  const RigTForm eye = eyeRbt();\n  return RigTForm(eye.getTranslation(), eye.getRotation());|' "$src/asst4.cpp" > "$sub/asst4.cpp"
grep -q 'return RigTForm(eye.getTranslation(), eye.getRotation());' "$sub/asst4.cpp" || fail "the hand-made mistake was not written"
grade "$sub" "$sub-report"
jq -e '[.checks[] | select(.passed | not)] | length > 0 and all(any(.diagnoses[]; .mistake == "09-eye-not-inverted"))' "$sub-report/report.json" >/dev/null ||
  fail "the hand-made view matrix is not named as mistake 09: $(jq -c '[.checks[] | select(.passed | not) | {name, diagnoses: [.diagnoses[].mistake]}]' "$sub-report/report.json")"
echo "a mistake written otherwise (the eye's RBT by hand as the view) is named as mistake 09 on each check it fails"

# ---- a file that does not compile: reported with its first error; only its task's checks fail
sub=$work/compile-error
reference_submission "$sub"
# inside a region (a line outside one is given code, which the grade does not compile)
awk '{ print } /\/\/ TASK 2 BEGIN: your own includes/ { print "int broken( { return 0; }" }' "$src/picker.cpp" > "$sub/picker.cpp"
grade "$sub" "$sub-report"
[ $status -eq 1 ] || fail "compile error: exit $status, not 1"
jq -e '.compile_errors | any(.file == "picker.cpp")' "$sub-report/report.json" >/dev/null || fail "the report does not name picker.cpp as not compiling"
grep -q 'picker.cpp:[0-9]*:[0-9]*: error' "$sub-report/report.md" || fail "the report does not quote the compiler's error"
grep -q 'does not compile' "$sub-report/report.md" || fail "the Task 2 checks do not say why they failed"
! grep -q "$cache" "$sub-report/report.md" || fail "the compile error names the grader's folders"
! grep '^FAIL task' "$sub-report.log" | grep -qv '^FAIL task 2 ' || fail "checks of other tasks fail: $(grep '^FAIL task [134]' "$sub-report.log" | head -3)"
echo "compile error in picker.cpp: only Task 2's checks fail, with the error"

# ---- a file without its region markers: its regions cannot be read, so the starter's code is graded
# in them (its tasks' checks fail, the others pass), and the top of the report says so
sub=$work/no-markers
reference_submission "$sub"
grep -v '// TASK [1-4] ' "$src/asst4.cpp" > "$sub/asst4.cpp"
grade "$sub" "$sub-report"
[ $status -eq 1 ] || fail "asst4.cpp without markers: exit $status, not 1: $(grep -v '^pass' "$sub-report.log" | tail -3)"
grep -q '^\*\*Note:\*\* asst4.cpp.s TASK markers do not match the starter.s' "$sub-report/report.md" ||
  fail "the top of the report does not say asst4.cpp's markers do not match: $(head -8 "$sub-report/report.md")"
jq -e '.notes | length == 1 and (.[0] | test("Task 1, 3, 4"))' "$sub-report/report.json" >/dev/null || fail "report.json's notes: $(jq -c .notes "$sub-report/report.json")"
grep -q '^FAIL task 1 ' "$sub-report.log" && grep -q '^pass task 2 ' "$sub-report.log" && grep -q '^FAIL task 4 ' "$sub-report.log" ||
  fail "asst4.cpp without markers: $(grep '^\(pass\|FAIL\)' "$sub-report.log" | head -5)"
echo "asst4.cpp without region markers: the starter's regions graded in its place, and the report says so at its top"

# ---- given code stays given: the issue's shortcut (the accumulator left a stub, the given
# getPathAccumRbt answering through the path product) earns nothing for the accumulator, and the
# report names the lines outside the regions that were not compiled
sub=$work/given-shortcut
reference_submission "$sub"
starter_of scenegraph.cpp > "$work/sg.starter"
awk '/^  RbtAccumVisitor accum\(\*destination\);$/ { print "  return pathProductRbt(findPath(source, destination), offsetFromDestination);"; skip = 3 }
     skip > 0 { skip--; next } { print }' "$work/sg.starter" > "$sub/scenegraph.cpp"
grep -q 'return pathProductRbt' "$sub/scenegraph.cpp" || fail "the shortcut was not written into scenegraph.cpp"
sed -i 's|^#include "app/oracle/standin.h"$|#include "app/oracle/standin.h"\n#include "app/graph/paths.h"\n#include "app/oracle/pathproduct.h"|' "$sub/scenegraph.cpp"
grep -q '^#include "app/oracle/pathproduct.h"$' "$sub/scenegraph.cpp" || fail "the shortcut's include was not written into scenegraph.cpp"
grade "$sub" "$sub-report"
[ $status -eq 1 ] || fail "the given-code shortcut: exit $status, not 1"
jq -e '[.parts[] | select(.part == "accumulator")][0].score == 0' "$sub-report/report.json" >/dev/null ||
  fail "the given-code shortcut keeps accumulator points: $(jq -c '.parts' "$sub-report/report.json")"
jq -e '.notes | any(test("^scenegraph.cpp: lines [0-9]+(-[0-9]+)?, [0-9]+ lie outside"))' "$sub-report/report.json" >/dev/null ||
  fail "the report does not name scenegraph.cpp's changed given lines: $(jq -c .notes "$sub-report/report.json")"
echo "given code stays given: the shortcut through getPathAccumRbt's given code scores 0 for the accumulator, and the report names its lines"

# ---- the grader's own code is not the student's: Task 3's eye through the oracles' path product
# does not link (the report names what it called); the eye through the stand-in given code calls
# answers nothing outside a check of another part. Either way the view earns nothing, and the
# accumulator (another file, judged by the probes) keeps its points.
sub=$work/oracle-shortcut
reference_submission "$sub"
awk '{ print } /\/\/ TASK 3 BEGIN: your own includes/ { print "#include \"app/oracle/pathproduct.h\""; print "#include \"app/graph/paths.h\"" }' "$src/asst4.cpp" |
  sed 's|^  return getPathAccumRbt(scene_.world, eyeNode());$|  return pathProductRbt(findPath(scene_.world, eyeNode()));|' > "$sub/asst4.cpp"
grep -q 'return pathProductRbt' "$sub/asst4.cpp" || fail "the oracle shortcut was not written into asst4.cpp"
grade "$sub" "$sub-report"
jq -e '.compile_errors | any(.file == "asst4.cpp" and (.error | test("grader.s own code.*pathProductRbt")))' "$sub-report/report.json" >/dev/null ||
  fail "a call of the path product is not refused: $(jq -c .compile_errors "$sub-report/report.json")"
jq -e '[.parts[] | select(.part == "view" or .part == "manipulate") | .score] == [0, 0] and
       ([.parts[] | select(.part == "accumulator")][0].score == [.parts[] | select(.part == "accumulator")][0].points)' \
  "$sub-report/report.json" >/dev/null || fail "the oracle shortcut: $(jq -c '[.parts[] | {part, score}]' "$sub-report/report.json")"
sub=$work/standin-shortcut
reference_submission "$sub"
sed 's|^  return getPathAccumRbt(scene_.world, eyeNode());$|  return standInEyeRbt(scene_.world, eyeNode());|' "$src/asst4.cpp" > "$sub/asst4.cpp"
grep -q 'return standInEyeRbt' "$sub/asst4.cpp" || fail "the stand-in shortcut was not written into asst4.cpp"
grade "$sub" "$sub-report" t3_v,t3_view
jq -e '[.checks[] | select(.part == "view") | .passed] | length > 0 and all(. == false)' "$sub-report/report.json" >/dev/null ||
  fail "calling the eye's stand-in passes the view's checks: $(jq -c '[.checks[] | {name, passed, reason}]' "$sub-report/report.json")"
grep -q "stand-in for another part" "$sub-report/report.md" || fail "the report does not say why the stand-in did not answer: $(grep -m3 -- '- ' "$sub-report/report.md")"
echo "the grader's own code: a call of the path product does not link (view and manipulation 0, the accumulator kept); the eye's stand-in answers nothing in the view's checks"

# ---- a task file that is a symbolic link (to the reference's own) is not used: the starter's is graded
sub=$work/symbolic-link
reference_submission "$sub"
rm "$sub/picker.cpp"; ln -s "$src/picker.cpp" "$sub/picker.cpp"
grade "$sub" "$sub-report" t2_pick_sky,t1_draw_default
[ $status -eq 1 ] || fail "a symbolically linked picker.cpp: exit $status, not 1: $(tail -3 "$sub-report.log")"
grep -q '^FAIL task 2 ' "$sub-report.log" && grep -q '^pass task 1 ' "$sub-report.log" || fail "the linked picker.cpp was used: $(grep '^\(pass\|FAIL\)' "$sub-report.log")"
grep -q 'picker.cpp is a symbolic link: it was not used' "$sub-report/report.md" || fail "the report does not say picker.cpp was not used"
echo "a symbolically linked picker.cpp: not used (the starter's is graded), and the report says so"

# ---- two grades at once (one tree, one cache) give the scores they give one at a time
GRADE_FRESH=1 "$src/grading/pipeline/grade.sh" "$src" "$ref" "$work/reference" "$work/together-reference" "$cache" \
  >"$work/together-reference.log" 2>&1 &
one=$!
GRADE_FRESH=1 "$src/grading/pipeline/grade.sh" "$src" "$ref" "$work/tasks-1-4" "$work/together-tasks-1-4" "$cache" \
  >"$work/together-tasks-1-4.log" 2>&1 &
two=$!
wait $one || true; wait $two || true
for name in reference tasks-1-4; do
  grep '^\(pass\|FAIL\|score\)' "$work/together-$name.log" > "$work/together-$name.lines" || true
  grep '^\(pass\|FAIL\|score\)' "$work/$name-report.log" | sed "s|$name-report|together-$name|" > "$work/alone-$name.lines"
  cmp -s "$work/together-$name.lines" "$work/alone-$name.lines" ||
    fail "$name graded beside another grade: $(diff "$work/alone-$name.lines" "$work/together-$name.lines" | head -5)"
done
[ -z "$(ls -A "$cache/grades")" ] || fail "grades left their work folders behind: $(ls "$cache/grades")"
echo "two grades at once: the same scores as one at a time"

# ---- not a submission
mkdir -p "$work/empty"
grade "$work/empty" "$work/empty-report"
[ $status -eq 2 ] || fail "an empty folder: exit $status, not 2"
grade "$work/no-such-folder" "$work/none-report"
[ $status -eq 2 ] || fail "a missing folder: exit $status, not 2"
echo "not a submission: exit 2"

# ---- no make: the builds' steps run through a make file, so grade.sh says make is missing (exit 2)
# before it builds anything. PATH holds only what grade.sh runs before that check (date, cat).
mkdir -p "$work/no-make-bin"
for tool in date cat; do ln -sf "$(command -v $tool)" "$work/no-make-bin/$tool"; done
status=0
PATH=$work/no-make-bin "$src/grading/pipeline/grade.sh" "$src" "$ref" "$work/changing" "$work/no-make-report" "$cache" \
  >"$work/no-make.log" 2>&1 || status=$?
[ $status -eq 2 ] || fail "a grade without make exited $status, not 2: $(tail -3 "$work/no-make.log")"
grep -q 'make is missing' "$work/no-make.log" || fail "a grade without make does not say make is missing: $(tail -3 "$work/no-make.log")"
[ ! -e "$work/no-make-report" ] || fail "a grade without make wrote a report"
echo "no make: exit 2, saying so"
