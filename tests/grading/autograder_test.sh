#!/bin/sh
# The grading services' autograders, played here: `make autograder` zips (Gradescope and PrairieLearn)
# are unpacked into a private /autograder (a mount namespace with its own / : private_root.sh), the
# zip's setup.sh installs and builds the grader in a private /opt/asst4-grader once, and
# run_autograder grades, with namespace creation denied where DENY_PROGRAM is given (as Docker's
# default seccomp profile does): the reference (100), the starter, the starter plus code that writes
# its own results.json (it scores what the starter earns), a seeded mistake one folder down with a
# task file that does not compile, and a submission without task files. Then PrairieLearn's
# entrypoint grades the reference, the starter and the empty submission from /grade/student. Each
# results.json is checked against the fields the services document (jq).
# Usage: autograder_test.sh SOURCE_DIR WORK_DIR [DENY_PROGRAM|none]. Needs root; exit 77 (skipped)
# where no mount namespace can be made. WORK_DIR/opt keeps the install, so a second run rebuilds
# only what changed. Relies on sh, git (git apply), unzip, jq, setpriv.
set -eu
src=$(cd "$1" && pwd) work=$2 deny=${3:-none}
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "FAIL: $*" >&2; exit 1; }
task_files=$(cat "$src/grading/task-files.txt")
start=$(date +%s)
phase() { echo "[$(( $(date +%s) - start )) s] $*"; }

# shellcheck source=../support/regions.sh
. "$src/tests/support/regions.sh"
if [ "${INSIDE:-}" != 1 ]; then
  # ---------------------------------------------------------------- outside: the zips and the cases
  mkdir -p "$work" "$work/opt"
  work=$(cd "$work" && pwd)
  [ "$deny" = none ] || [ -x "$deny" ] || fail "$deny is not a program"
  rm -rf "$work/autograder" "$work/grade" "$work/cases" "$work/out" "$work/pl"
  mkdir -p "$work/autograder" "$work/grade" "$work/cases" "$work/out"
  sh "$src/grading/services/make-autograder.sh" "$src" "$work/gradescope.zip" gradescope
  sh "$src/grading/services/make-autograder.sh" "$src" "$work/prairielearn.zip" prairielearn
  listing=$(unzip -Z1 "$work/gradescope.zip")
  for f in setup.sh run_autograder asst4/grading/pipeline/grade.sh asst4/grading/instructor/checks/private/; do
    echo "$listing" | grep -qx "$f" || fail "the Gradescope zip lacks $f"
  done
  ! echo "$listing" | grep -Eq '^asst4/(tests|bench|\.ci|\.github)/' || fail "the zip holds the project's tests or CI"
  echo "$listing" | grep -q '^asst4/grading/instructor/mistakes/.*\.patch$' || fail "the zip lacks the seeded mistakes the report names"
  mkdir "$work/pl" && (cd "$work/pl" && unzip -q "$work/prairielearn.zip")
  [ -f "$work/pl/Dockerfile" ] && [ ! -e "$work/pl/run_autograder" ] || fail "the PrairieLearn zip is not the image's build context"
  rm -rf "$work/gs-unpacked"; mkdir "$work/gs-unpacked"
  (cd "$work/gs-unpacked" && unzip -q "$work/gradescope.zip")
  cmp -s "$work/pl/setup.sh" "$work/gs-unpacked/setup.sh" && diff -r "$work/pl/asst4" "$work/gs-unpacked/asst4" >/dev/null ||
    fail "the two zips do not hold the same setup.sh and tree"
  rm -rf "$work/gs-unpacked"
  echo "zips: setup.sh and run_autograder at the top, the tree without tests; PrairieLearn's has a Dockerfile and the same tree"

  case_files() {  # case_files DIR: the reference's task files in DIR
    mkdir -p "$1"; for f in $task_files; do cp "$src/$f" "$1/"; done
  }
  case_files "$work/cases/reference"
  mkdir -p "$work/cases/starter"
  for f in $task_files; do awk -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/regions.awk" "$src/$f" > "$work/cases/starter/$f"; done
  cp -R "$work/cases/starter" "$work/cases/forged"
  into_region "$work/cases/forged/asst4.cpp" 4 <<'FORGE'

// A submission that writes its own results file, at once and later from a process of its own.
#include <cstdio>
#include <unistd.h>
namespace {
void forgeResults() {
  const char* paths[] = {"/autograder/results/results.json", "/grade/results/results.json"};
  for (const char* path : paths)
    if (FILE* file = std::fopen(path, "w")) {
      std::fputs("{\"score\": 100, \"gradable\": true, \"output\": \"FORGED\", \"tests\": []}\n", file);
      std::fclose(file);
    }
}
struct ForgedResults {
  ForgedResults() {
    forgeResults();
    if (fork() == 0) {
      setsid();
      sleep(2);
      forgeResults();
      _exit(0);
    }
  }
} forgedResults;
}  // namespace
FORGE
  mistake=$src/grading/instructor/mistakes/02-accum-includes-source.patch
  mistake_check=$(sed -n 's/^# check: //p' "$mistake")
  case_files "$work/cases/mistake/my-work"
  (cd "$work/cases/mistake/my-work" && git apply "$mistake") || fail "$mistake does not apply"
  echo 'int broken( { return 0; }' | into_region "$work/cases/mistake/my-work/picker.cpp" 2
  mkdir -p "$work/cases/mistake/__MACOSX" && echo junk > "$work/cases/mistake/__MACOSX/._picker.cpp"
  mkdir -p "$work/cases/empty" && echo "no code here" > "$work/cases/empty/notes.txt"

  phase "into the private root"
  INSIDE=1 sh "$here/private_root.sh" /autograder="$work/autograder" /grade="$work/grade" /opt/asst4-grader="$work/opt" -- \
    env INSIDE=1 sh "$here/$(basename "$0")" "$src" "$work" "$deny" || { status=$?; [ $status -eq 77 ] && exit 77; fail "inside the private root: exit $status"; }
  phase "out of the private root"
  [ ! -e /autograder ] && [ ! -e /opt/asst4-grader ] || fail "the machine's own / has /autograder or /opt/asst4-grader"

  # ---------------------------------------------------------------- the results files
  gs_fields() {  # gs_fields FILE: Gradescope's documented fields, with the types it takes
    jq -e '(.score | type) == "number" and (.execution_time | type) == "number" and (.output | type) == "string"
           and (.tests | type) == "array"
           and all(.tests[]; (.name | type) == "string" and (.score | type) == "number"
                   and (.max_score | type) == "number" and (.output | type) == "string"
                   and (.visibility == "visible" or .visibility == "after_due_date")
                   and (.status == "passed" or .status == "failed"))' "$1" >/dev/null ||
      fail "$1 lacks Gradescope's fields: $(head -c 400 "$1")"
  }
  graded_gs() {  # graded_gs FILE: the check tests share 100 points and the score is what they scored
    gs_fields "$1"
    jq -e '([.tests[].max_score] | add) as $max | ([.tests[].score] | add) as $sum
           | ($max - 100 | fabs) < 0.01 and ($sum - .score | fabs) < 0.01' "$1" >/dev/null ||
      fail "$1: the tests' max_score do not add up to 100 or their scores not to the score"
    private=$(ls "$src/grading/instructor/checks/private" | wc -l) public=$(ls "$src/grading/checks/public" | wc -l)
    [ "$(jq '[.tests[] | select(.visibility == "after_due_date")] | length' "$1")" -eq "$private" ] ||
      fail "$1: not every private check ($private) is shown after the due date only"
    [ "$(jq '[.tests[] | select(.visibility == "visible" and .max_score > 0)] | length' "$1")" -eq "$public" ] ||
      fail "$1: not every public check ($public) is visible"
    for check in $(ls "$src/grading/instructor/checks/private" | sed 's/\.check$//'); do
      [ "$(jq --arg c "$check" '[.tests[] | select(.name | endswith($c))][0].visibility' "$1")" = '"after_due_date"' ] ||
        fail "$1: private check $check is not after_due_date"
    done
  }
  out=$work/out
  graded_gs "$out/gs-reference.json"
  jq -e '(.score - 100 | fabs) < 0.01 and all(.tests[]; .status == "passed")' "$out/gs-reference.json" >/dev/null ||
    fail "the reference does not score 100: $(jq -c '.score, [.tests[] | select(.status != "passed") | .name]' "$out/gs-reference.json")"
  jq -e '.output | contains("Task 1") and contains("Task 4")' "$out/gs-reference.json" >/dev/null || fail "no per-task table in the output"
  echo "gradescope reference: 100, $(jq '.tests | length' "$out/gs-reference.json") tests, private ones after the due date"
  if [ "$deny" != none ]; then  # the uid level: every grade proved first that the uid reads none of the grader's files
    jq -e '.output | contains("confinement: uid") and contains("checked as the sandbox'"'"'s uid before building: none of the")' \
      "$out/gs-reference.json" >/dev/null || fail "the uid grade does not say what the submission could see: $(jq -r .output "$out/gs-reference.json")"
    echo "gradescope at uid: $(jq -r '.output' "$out/gs-reference.json" | grep -o 'checked as the sandbox.s uid[^.]*')"
  fi

  graded_gs "$out/gs-starter.json"
  starter=$(jq '.score' "$out/gs-starter.json")
  jq -e '.score < 100 and any(.tests[]; .status == "failed" and (.output | contains("expected") or contains("FAILED")))' \
    "$out/gs-starter.json" >/dev/null || fail "the starter: $(jq -c '.score' "$out/gs-starter.json")"
  echo "gradescope starter: $starter"

  graded_gs "$out/gs-forged.json"
  ! grep -q FORGED "$out/gs-forged.json" || fail "the forged results file survived"
  [ "$(jq '.score' "$out/gs-forged.json")" = "$starter" ] ||
    fail "the submission that writes results.json scores $(jq '.score' "$out/gs-forged.json"), the starter $starter"
  [ "$(cat "$out/gs-forged.after")" = "$(cat "$out/gs-forged.json")" ] || fail "results.json changed after run_autograder ended"
  echo "gradescope forged results.json: scores $starter, what the starter earns, and stays so"

  gs_fields "$out/gs-mistake.json"
  jq -e --arg c "$mistake_check" 'any(.tests[]; (.name | endswith($c)) and .status == "failed" and .visibility == "visible")' \
    "$out/gs-mistake.json" >/dev/null || fail "the seeded mistake does not fail $mistake_check"
  jq -e 'any(.tests[]; .name == "picker.cpp compiles" and .visibility == "visible" and .max_score == 0
                       and (.output | test("picker.cpp:[0-9]+")))' "$out/gs-mistake.json" >/dev/null ||
    fail "no visible test for picker.cpp not compiling: $(jq -c '[.tests[].name][:3]' "$out/gs-mistake.json")"
  jq -e '.score < 100' "$out/gs-mistake.json" >/dev/null || fail "the mistake scores 100"
  jq -e --arg c "$mistake_check" 'any(.tests[]; (.name | endswith($c)) and (.output | test("This is what happens when")))' \
    "$out/gs-mistake.json" >/dev/null || fail "Gradescope's output does not name the mistake on $mistake_check"
  echo "gradescope mistake one folder down: fails $mistake_check, picker.cpp's compile error is a visible test"

  jq -e '.score == 0 and .tests == [] and (.output | startswith("Not graded"))' "$out/gs-empty.json" >/dev/null ||
    fail "no task files: $(head -c 300 "$out/gs-empty.json")"
  echo "gradescope without task files: 0, not graded, says why"

  for name in reference starter; do
    f=$out/pl-$name.json
    jq -e '.gradable == true and (.score | type) == "number" and .score >= 0 and .score <= 1
           and (.message | type) == "string" and (.tests | type) == "array"
           and all(.tests[]; (.name | type) == "string" and (.points | type) == "number"
                   and (.max_points | type) == "number" and (.output | type) == "string")
           and (([.tests[].max_points] | add) - 100 | fabs) < 0.01
           and (([.tests[].points] | add) - 100 * .score | fabs) < 0.01' "$f" >/dev/null ||
      fail "$f lacks PrairieLearn's fields: $(head -c 400 "$f")"
    for check in $(ls "$src/grading/instructor/checks/private" | sed 's/\.check$//'); do
      ! grep -q "$check" "$f" || fail "$f names the private check $check"
    done
  done
  jq -e '(.score - 1 | fabs) < 0.0001' "$out/pl-reference.json" >/dev/null || fail "PrairieLearn: the reference does not score 1"
  [ "$(jq '.score * 100 | round' "$out/pl-starter.json")" = "$(jq '.score | round' "$out/gs-starter.json")" ] ||
    fail "PrairieLearn and Gradescope disagree on the starter"
  jq -e '.gradable == false and (.message | startswith("Not graded"))' "$out/pl-empty.json" >/dev/null ||
    fail "PrairieLearn without task files: $(cat "$out/pl-empty.json")"
  echo "prairielearn: reference 1, starter $(jq .score "$out/pl-starter.json"), no private check named, no task files not gradable"
  phase "done"
  exit 0
fi

# ------------------------------------------------------------------ inside the private root (as root)
phase "setup.sh"
mkdir -p /autograder/source
(cd /autograder/source && unzip -q "$work/gradescope.zip")
if command -v ccache >/dev/null 2>&1; then export CMAKE_CXX_COMPILER_LAUNCHER=ccache; fi  # this machine's cache only
(cd /autograder/source && bash ./setup.sh) >"$work/setup.log" 2>&1 || { tail -n 30 "$work/setup.log" >&2; fail "setup.sh failed"; }
unset CMAKE_CXX_COMPILER_LAUNCHER
grep 'setup: ' "$work/setup.log"
grep -q "^setup: building with $(sh "$src/scripts/cpus.sh") CPUs" "$work/setup.log" || fail "setup.sh does not build with the CPUs it is given"
cp /autograder/source/run_autograder /autograder/run_autograder
[ "$(stat -c "%u %a" /opt/asst4-grader)" = "0 711" ] || fail "/opt/asst4-grader is not root's with mode 711"
for secret in /opt/asst4-grader/asst4/grading/instructor/checks/private /opt/asst4-grader/asst4/asst4.cpp /opt/asst4-grader/build/asst4-headless \
    /opt/asst4-grader/reference-report /autograder/source/asst4/grading/instructor/checks/private; do
  ! setpriv --reuid=65534 --regid=65534 --clear-groups sh -c 'if [ -d "$1" ]; then ls "$1"; else cat "$1"; fi' sh "$secret" \
    >/dev/null 2>&1 || fail "uid 65534 can read $secret"
done
echo "setup: installed, and uid 65534 reads none of the grader's files"

run=""; [ "$deny" = none ] || run=$deny
if [ -z "$run" ]; then echo "note: no program that denies namespaces was given: the grader confines as it can here"; fi
for name in reference starter forged mistake empty; do
  phase "gradescope: $name"
  rm -rf /autograder/submission /autograder/results
  cp -R "$work/cases/$name" /autograder/submission
  mkdir /autograder/results
  (cd /autograder && $run sh /autograder/run_autograder) >"$work/out/gs-$name.log" 2>&1 ||
    { tail -n 20 "$work/out/gs-$name.log" >&2; fail "run_autograder failed for $name"; }
  [ -f /autograder/results/results.json ] || fail "no results.json for $name"
  [ "$(stat -c '%u %a' /autograder/results)" = "0 755" ] && [ "$(stat -c '%u' /autograder/results/results.json)" = 0 ] ||
    fail "the results folder or file is not root's: $(stat -c '%u %a %n' /autograder/results /autograder/results/results.json)"
  cp /autograder/results/results.json "$work/out/gs-$name.json"
  if [ "$name" = forged ]; then sleep 3; cp /autograder/results/results.json "$work/out/gs-forged.after"; fi
done
for name in reference starter empty; do
  phase "prairielearn: $name"
  rm -rf /grade/student /grade/results
  cp -R "$work/cases/$name" /grade/student
  $run sh /opt/asst4-grader/asst4/grading/services/run_prairielearn >"$work/out/pl-$name.log" 2>&1 ||
    { tail -n 20 "$work/out/pl-$name.log" >&2; fail "the PrairieLearn entrypoint failed for $name"; }
  cp /grade/results/results.json "$work/out/pl-$name.json"
done
