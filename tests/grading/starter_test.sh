#!/bin/sh
# The starter tree (make starter): no line of any region's reference code survives in it; it holds
# what a student needs (task files, given code, public checks and their expected files, its README)
# and no instructor's document; it configures and builds (window and headless); its public checks
# run, Task 2's and Task 3's fail. Without OSMesa, make check runs them in the window program on
# Xvfb with the same verdicts.
# Usage: starter_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR. Relies on sh, awk, cmake, git.
set -eu
src=$1 ref=$2 work=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work"; mkdir -p "$work"
out=$work/starter
"$src/grading/make-starter.sh" "$src" "$out" "$ref" >/dev/null

# ---- no reference code: every line of a region's reference part that does not also occur outside
# the regions or in a stub must be absent from the starter's file (blank lines, lone braces and
# comments aside).
trim() { sed -e 's/^[ \t]*//' -e 's/[ \t]*$//'; }
survivors=0
for f in $(cat "$src/grading/task-files.txt"); do
  [ -f "$out/$f" ] || fail "the starter has no $f"
  grep -q 'TODO(Task' "$out/$f" || fail "$f in the starter has no TODO"
  awk '/\/\/ TASK [1-4] BEGIN: /{r=1; next} /\/\/ TASK [1-4] STARTER/{r=0; s=1; next} /\/\/ TASK [1-4] END/{s=0; next}
       r' "$src/$f" | trim | grep -Ev '^$|^[{}();]*$|^//|^break;$|^return true;$' | sort -u > "$work/reference-lines"
  awk '/\/\/ TASK [1-4] BEGIN: /{r=1; next} /\/\/ TASK [1-4] END/{r=0; next} !r' "$src/$f" | trim | sort -u > "$work/outside-lines"
  # The stubs' own lines (a function's signature, "return {};") are the starter text, not a leak.
  sed -n 's#^//| \{0,1\}##p' "$src/$f" | trim | sort -u > "$work/stub-lines"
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
[ ! -e "$out/grading/checks/private" ] || fail "the private checks are in the starter"
[ ! -e "$out/tests" ] || fail "the project's tests are in the starter"
[ ! -e "$out/grading/mistakes" ] || fail "the seeded mistakes are in the starter"
grep -q 'make check' "$out/README.md" || fail "the starter's README does not say how to run the checks"
grep -q 'keep the markers' "$out/README.md" || fail "the starter's README does not ask to keep the task markers"
# ---- what a student needs, and nothing that describes the private checks or how grading works
for f in grading/README.md grading/STARTER-README.md grading/make-starter.sh grading/grade.sh grading/build-step.sh \
         grading/lock-check.sh grading/regions.awk \
         docs/instructors.md docs/testing.md .github; do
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
leaks=$(find "$out" -name '*.md' -type f -exec grep -l -i 'private check\|checks/private\|grading/mistakes\|seeded mistake' {} + || true)
[ -z "$leaks" ] || fail "documents in the starter describe the private checks or the seeded mistakes: $leaks"

# ---- it builds, window and headless, without warnings in the task files
cmake -S "$out" -B "$out/build" -DCMAKE_BUILD_TYPE=Release -DASST4_HEADLESS=ON >"$work/configure.log" 2>&1 ||
  fail "the starter does not configure: $(tail -5 "$work/configure.log")"
cmake --build "$out/build" -j2 --target asst4 asst4-headless asst4-probe asst4-grade >"$work/build.log" 2>&1 ||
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
echo "starter: no reference code, builds, Task 2 and 3 checks fail:"
grep -E '^(pass|FAIL)' "$work/check.log"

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
