#!/bin/sh
# The starter tree (make starter): no line of any region's reference code survives in it; it holds
# what a student needs (task files, given code, public checks and their expected files, its README)
# and no instructor's document, nor anything of the grade's sandbox, pipeline or services; it
# configures and builds (window and headless) from itself alone, its asst4-grade without the sandbox
# (a confined grade is refused); its public checks run, Task 2's and Task 3's fail. Without OSMesa, make check runs them in the window program on
# Xvfb with the same verdicts.
# Usage: starter_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR. Relies on sh, awk, cmake, git.
set -eu
src=$1 ref=$2 work=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work"; mkdir -p "$work"
out=$work/starter
# The grader test's cache, whose harness and signatures either test makes first and the other reuses.
GRADE_CACHE=${GRADE_CACHE:-$ref/grading-test/cache} "$src/grading/instructor/make-starter.sh" "$src" "$out" "$ref" >/dev/null
[ -n "$(ls "$out/grading/checks/signatures" 2>/dev/null)" ] || fail "the starter has no signatures of the seeded mistakes"
for d in "$out"/grading/checks/signatures/*/*/; do
  [ -f "$src/grading/checks/public/$(basename "$d").check" ] || fail "the starter's signatures hold a private check's outputs: $d"
done
! find "$out" -name '*.patch' | grep -q . || fail "the starter holds a patch: $(find "$out" -name '*.patch' | head -1)"

# ---- no reference code: every line of a region's reference part that does not also occur outside
# the regions or in a stub must be absent from the starter's file (blank lines, lone braces and
# comments aside).
trim() { sed -e 's/^[ \t]*//' -e 's/[ \t]*$//'; }
survivors=0
for f in $(cat "$src/grading/task-files.txt"); do
  [ -f "$out/$f" ] || fail "the starter has no $f"
  grep -q 'TODO(Task' "$out/$f" || fail "$f in the starter has no TODO"
  labels() { awk -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/regions.awk" -v output=labels "$src/$f"; }
  labels | sed -n 's/^reference [1-4]\t//p' | trim | grep -Ev '^$|^[{}();]*$|^//|^break;$|^return true;$' | sort -u > "$work/reference-lines"
  labels | sed -n 's/^out\t//p' | trim | sort -u > "$work/outside-lines"
  # The stubs' own lines (a function's signature, "return {};") are the starter text, not a leak.
  labels | sed -n 's/^starter [1-4]\t//p' | trim | sort -u > "$work/stub-lines"
  trim < "$out/$f" | sort -u > "$work/starter-lines"
  comm -23 "$work/reference-lines" "$work/outside-lines" | comm -23 - "$work/stub-lines" |
    comm -12 - "$work/starter-lines" > "$work/survived"
  if [ -s "$work/survived" ]; then
    echo "reference code of $f survives in the starter:" >&2; cat "$work/survived" >&2
    survivors=1
  fi
done
[ $survivors -eq 0 ] || fail "reference code in the starter"
for f in $(cat "$src/grading/task-files.txt"); do
  ! grep -q 'TASK [1-4] STARTER\|^//|' "$out/$f" || fail "a STARTER marker or line survives in $f"
done
[ ! -e "$out/grading/instructor/checks/private" ] || fail "the private checks are in the starter"
[ ! -e "$out/tests" ] || fail "the project's tests are in the starter"
[ ! -e "$out/grading/instructor/mistakes" ] || fail "the seeded mistakes are in the starter"
grep -q 'make check' "$out/README.md" || fail "the starter's README does not say how to run the checks"
# Not a word of "the reference" in what a student reads and builds (the grader's own sources aside;
# the handout's "pass references" and asst4-grade's --reference option are not that word), and no
# design constant of the answers' robot.
words=$(cd "$out" && find . -type f ! -path './grading/*' ! -path './build/*' -print | xargs grep -inE '\breferences?\b' 2>/dev/null |
        grep -v 'pass references to the scene graph nodes' | grep -v -- '--reference' || true)
[ -z "$words" ] || fail "the starter speaks of the reference: $(echo "$words" | head -3)"
! grep -nE 'LEG_LEN|LEG_THICK|HEAD_RADIUS' "$out"/*.cpp "$out"/*.h || fail "the starter keeps the answers' robot constants"
grep -q 'keep the markers' "$out/README.md" || fail "the starter's README does not ask to keep the task markers"
# ---- what a student needs, and nothing that describes the private checks or how grading works
for f in grading/instructor/grading.md grading/instructor/STARTER-README.md grading/instructor/make-starter.sh grading/pipeline/grade.sh grading/pipeline/build-step.sh \
         grading/pipeline/lock-check.sh grading/pipeline/regions.awk \
         grading/instructor/README.md docs/testing.md .github; do
  [ ! -e "$out/$f" ] || fail "the starter ships the instructor's $f"
done
for f in $(cat "$src/grading/task-files.txt") README.md docs/headless.md grading/checks/public; do
  [ -e "$out/$f" ] || fail "the starter lacks $f"
done
for check in "$src"/grading/checks/public/*.check; do
  [ -f "$out/grading/checks/public/$(basename "$check")" ] || fail "the starter lacks the public check $(basename "$check")"
done
[ -n "$(ls "$out/grading/checks/expected")" ] || fail "the starter has no expected files for its public checks"
# The README's map of the handout's names resolves in the starter too (the stubs keep the names).
sh "$src/tests/grading/handout_map_test.sh" "$out" "$out/README.md" >"$work/handout-map.log" 2>&1 ||
  fail "the starter README's map of the handout's names does not resolve: $(grep FAIL "$work/handout-map.log" | head -n 3)"
leaks=$(find "$out" -name '*.md' -type f -exec grep -l -i 'private check\|checks/private\|grading/instructor/mistakes\|seeded mistake' {} + || true)
[ -z "$leaks" ] || fail "documents in the starter describe the private checks or the seeded mistakes: $leaks"

# ---- it ships only what it links to: none of the instructor's folders, every link of its documents
# resolves, and every make target it has dry-runs with the scripts it names all there.
for d in grading/sandbox grading/pipeline grading/services grading/instructor tests bench .ci .github; do
  [ ! -e "$out/$d" ] || fail "the starter ships the instructor's $d"
done
# Nothing of the grade's confinement, its pipeline or its services under any name: no file of the
# starter has the content of a tracked file of grading/sandbox, grading/pipeline or grading/services
# (but the two scripts make check runs, grading/checks/given/), and no source includes the sandbox.
# make check runs the student's own code unconfined, with an asst4-grade built without the sandbox.
(cd "$src" && git ls-files -- grading/sandbox grading/pipeline grading/services | while IFS= read -r f; do
   [ -s "$f" ] && echo "$(cksum < "$f" | tr ' ' :) $f"; done) | LC_ALL=C sort > "$work/grader-only.sums"
[ -s "$work/grader-only.sums" ] || fail "no tracked file of grading/sandbox, grading/pipeline or grading/services to compare with"
(cd "$out" && find . -path ./build -prune -o -type f -print | sed 's|^\./||' | while IFS= read -r f; do
   case $f in grading/checks/given/markers.awk|grading/checks/given/given-diff.sh) continue ;; esac
   echo "$(cksum < "$f" | tr ' ' :) $f"; done) | LC_ALL=C sort > "$work/starter.sums"
shipped=$(LC_ALL=C join -o 1.2,2.2 "$work/starter.sums" "$work/grader-only.sums" | head -3)
[ -z "$shipped" ] || fail "the starter holds the grade's own sandbox, pipeline or services sources (starter file, source): $shipped"
included=$(cd "$out" && grep -rlE '#[[:space:]]*include[[:space:]]*"grading/(sandbox|pipeline|services)/' --include='*.cpp' --include='*.h' . || true)
[ -z "$included" ] || fail "sources in the starter include the sandbox: $included"
echo "starter: $(wc -l < "$work/starter.sums") files, $(cd "$out" && find . -path ./build -prune -o -type f -print | xargs cat | wc -l) lines; nothing of the sandbox, pipeline or services"
sh "$src/scripts/check-links.sh" "$out" >"$work/links.log" 2>&1 ||
  fail "links in the starter's documents lead nowhere: $(head -n 5 "$work/links.log" | tr '\n' ' ')"
targets=$(cd "$out" && make -qp 2>/dev/null | sed -n 's/^\.PHONY: //p' | tr ' ' '\n' | sort -u)
[ -n "$targets" ] || fail "the starter's Makefile lists no targets"
for t in starter grade grade-all autograder test bench; do
  ! echo "$targets" | grep -qx "$t" || fail "the starter's Makefile has the target $t, which needs what the starter leaves out"
done
for t in $targets; do
  (cd "$out" && make -n "$t" OUT=x SUBMISSION=x >"$work/dry-$t.log" 2>&1) ||
    fail "make -n $t fails in the starter: $(tail -n 2 "$work/dry-$t.log" | tr '\n' ' ')"
  for script in $(grep -oE '(scripts|grading|web)/[A-Za-z0-9_./-]+\.(sh|awk)' "$work/dry-$t.log" | sort -u); do
    [ -f "$out/$script" ] || fail "make $t in the starter runs $script, which the starter does not ship"
  done
done

# ---- it builds, window and headless, without warnings in the task files
cmake -S "$out" -B "$out/build" -DCMAKE_BUILD_TYPE=Release -DASST4_HEADLESS=ON >"$work/configure.log" 2>&1 ||
  fail "the starter does not configure: $(tail -5 "$work/configure.log")"
cmake --build "$out/build" -j2 --target asst4 asst4-headless asst4-probe asst4-grade asst4-compare >"$work/build.log" 2>&1 ||
  fail "the starter does not build: $(grep -m3 error "$work/build.log")"
! grep -q 'warning:' "$work/build.log" || fail "the starter builds with warnings: $(grep -m3 warning: "$work/build.log")"
"$out/build/asst4-headless" --screenshot "$work/starter-frame.png" 2>/dev/null || fail "the starter's headless program does not run"

# ---- its public checks (make check's command): Task 2 and Task 3 fail, every one of them
status=0
(cd "$out" && make -s check BUILD=build >"$work/check.log" 2>&1) || status=$?
[ $status -ne 0 ] || fail "make check passes in the starter"
grep -q '^score 0 / 100 from the public checks only' "$work/check.log" ||
  fail "make check did not grade the starter, or does not say it ran the public checks only: $(tail -3 "$work/check.log")"
grep -q 'from the public checks only' "$out/build/check-report/report.md" || fail "the check report does not say it is the public checks' only"
grep -q '^pass task [23] ' "$work/check.log" && fail "a Task 2 or 3 check passes on the starter: $(grep '^pass task [23]' "$work/check.log")"
grep -q '^FAIL task 2 ' "$work/check.log" || fail "no Task 2 check ran"
grep -q '^FAIL task 3 ' "$work/check.log" || fail "no Task 3 check ran"
# Every program the starter's documents name as build/PROGRAM is one that make check built.
for program in $(find "$out" -name '*.md' -not -path "$out/build/*" -exec grep -ohE 'build/asst4-[a-z-]+' {} + | sort -u); do
  [ -x "$out/$program" ] || [ -x "$out/build/grading/${program#build/}" ] ||
    fail "the starter's documents describe $program, which make check does not build"
done
# Its asst4-grade is built without the sandbox: it grades --unconfined only (make check did above),
# and a confined grade is refused, saying why, with status 2, before any check runs.
grep -q '^ASST4_SANDBOX:BOOL=OFF' "$out/build/CMakeCache.txt" || fail "the starter was not configured without the sandbox"
[ ! -e "$out/build/grading/asst4-sandbox" ] && [ ! -e "$out/build/grading/asst4-sandbox-init" ] ||
  fail "the starter's build made the sandbox's programs"
status=0
"$out/build/grading/asst4-grade" --checks "$out/grading/checks/public" --expected "$out/grading/checks/expected" \
  --headless "$out/build/asst4-headless" --probe "$out/build/grading/asst4-probe" --out "$work/confined-report" \
  >"$work/confined.log" 2>&1 || status=$?
[ $status -eq 2 ] || fail "a confined grade in the starter exits $status, not 2: $(tail -3 "$work/confined.log")"
grep -q 'cannot confine the programs under test: this asst4-grade was built without the sandbox' "$work/confined.log" &&
  grep -q 'Pass --unconfined' "$work/confined.log" ||
  fail "a confined grade in the starter does not say that it was built without the sandbox: $(tail -3 "$work/confined.log")"
! grep -q '^\(pass\|FAIL\) task' "$work/confined.log" || fail "a confined grade in the starter ran checks"
echo "starter: asst4-grade built without the sandbox; a confined grade is refused: $(grep -m1 'cannot confine' "$work/confined.log" | cut -c1-100)"

echo "starter: no reference code, builds, Task 2 and 3 checks fail:"
grep -E '^(pass|FAIL)' "$work/check.log"

# ---- make check names the mistake: the reference's task files with a seeded mistake of Task 3's
# manipulation (A_s = A) fail its public check, and the report says what happens when it is made
for f in $(cat "$src/grading/task-files.txt"); do cp "$out/$f" "$work/$f.starter"; cp "$src/$f" "$out/$f"; done
(cd "$out" && git apply "$src/grading/instructor/mistakes/05-As-without-inverse.patch") || fail "mistake 05 does not apply"
status=0
(cd "$out" && make -s check BUILD=build >"$work/check-mistake.log" 2>&1) || status=$?
for f in $(cat "$src/grading/task-files.txt"); do cp "$work/$f.starter" "$out/$f"; done
[ $status -ne 0 ] || fail "make check passes with mistake 05"
grep -q 'This is what happens when\*\* A\\_s = A, without inv(C(s))' "$out/build/check-report/report.md" ||
  fail "make check does not name mistake 05: $(grep -A3 'FAIL `t3_rotate' "$out/build/check-report/report.md" | head -5)"
echo "starter: make check names the seeded mistake A_s = A on its failed public check"

# ---- code outside the regions is the starter's: make check stops, naming the changed lines, as the
# grade compiles the starter's lines in their place
cp "$out/picker.cpp" "$work/picker.cpp.kept"
sed -i 's|^using namespace std;$|using namespace std;  // changed|' "$out/picker.cpp"
status=0
(cd "$out" && make -s check BUILD=build >"$work/check-given.log" 2>&1) || status=$?
cp "$work/picker.cpp.kept" "$out/picker.cpp"
[ $status -ne 0 ] || fail "make check ran with a changed given line"
grep -q '^picker.cpp: line [0-9]* lies outside' "$work/check-given.log" && ! grep -q '^score' "$work/check-given.log" ||
  fail "make check does not stop naming picker.cpp's changed given line: $(tail -3 "$work/check-given.log")"
echo "starter: a changed given line stops make check, named: $(grep '^picker.cpp' "$work/check-given.log" | cut -c1-80)"

# ---- without OSMesa (configured as where it is not installed): make check replays the checks in
# the window (asst4 --script) on Xvfb, with the same verdicts as through asst4-headless.
xvfb_pid=""
. "$src/tests/window/xvfb.sh"
trap stop_xvfb EXIT
start_xvfb 1600x1200x24 "$work/xvfb.log"
status=0
(cd "$out" && make -s check BUILD=build CHECK_HEADLESS=OFF >"$work/check-window.log" 2>&1) || status=$?
[ $status -ne 0 ] || fail "make check without OSMesa passes in the starter"
grep -q 'no OSMesa, so the checks replay in the window' "$work/check-window.log" ||
  fail "make check without OSMesa did not use the window: $(tail -3 "$work/check-window.log")"
! grep -q '^ASST4_HEADLESS:BOOL=ON' "$out/build/CMakeCache.txt" || fail "the starter was configured with OSMesa"
grep -E '^(pass|FAIL)' "$work/check.log" >"$work/verdicts-headless"
grep -E '^(pass|FAIL)' "$work/check-window.log" >"$work/verdicts-window"
cmp -s "$work/verdicts-headless" "$work/verdicts-window" ||
  fail "the window's verdicts differ from the headless runner's: $(diff "$work/verdicts-headless" "$work/verdicts-window")"
echo "starter without OSMesa: make check replays in the window, the same verdicts"
