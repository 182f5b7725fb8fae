#!/bin/sh
# A submission that hangs at start-up in every check (an endless loop in a static initializer of
# each task file) costs a few timeouts, not one per check: once its runs that timed out took 20 s
# in a build, that build's other checks are not run, and once they took 40 s in all, no more
# checks are; each check not run says so and why (grading/README.md). With two builds' checks at
# once (the default), at most one more run than the 4 timeouts of 10 s can be under way.
# Usage: hang_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR CACHE_DIR. Relies on sh, jq.
set -eu
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) work=$3 cache=$4
fail() { echo "FAIL: $*" >&2; exit 1; }
[ "$(id -u)" = 0 ] || export GRADE_OPTIONS="${GRADE_OPTIONS:-} --unconfined"
rm -rf "$work"; mkdir -p "$work" "$cache"; work=$(cd "$work" && pwd)

sub=$work/hangs
mkdir -p "$sub"
for f in $(cat "$src/grading/task-files.txt"); do
  { cat "$src/$f"
    echo '[[maybe_unused]] static const int kHang = [] { for (volatile int spin = 0;; spin = spin + 1) {} return 0; }();'
  } > "$sub/$f"
done
status=0
GRADE_FRESH=1 "$src/grading/grade.sh" "$src" "$ref" "$sub" "$work/report" "$cache" >"$work/grade.log" 2>&1 || status=$?
[ $status -eq 1 ] || fail "exit status $status, not 1: $(tail -3 "$work/grade.log")"
json=$work/report/report.json
total=$(jq '.checks | length' "$json")
timed_out=$(jq '[.checks[] | select(.reason | startswith("timed out"))] | length' "$json")
not_run=$(jq '[.checks[] | select(.reason | startswith("not run: the "))] | length' "$json")
other=$(jq -r '.checks[] | select((.reason | startswith("timed out") or startswith("not run: the ")) | not) | .name' "$json")
[ -z "$other" ] || fail "checks neither timed out nor said why they were not run: $other"
[ "$timed_out" -ge 4 ] && [ "$timed_out" -le 5 ] || fail "$timed_out runs timed out, not 4 (or 5 with two builds at once)"
[ "$((timed_out + not_run))" -eq "$total" ] || fail "$timed_out timed out and $not_run not run of $total checks"
jq -e '[.checks[] | select(.reason | startswith("not run: the ")) | .reason | test("timed out in [0-9]+ checks")] | all' "$json" \
  >/dev/null || fail "a check not run does not say which timeouts stopped it"
[ "$(jq '.score' "$json")" = 0 ] || fail "score $(jq '.score' "$json"), not 0"
echo "a program that hangs everywhere: $timed_out runs timed out, the other $not_run of $total checks not run, each saying why"
