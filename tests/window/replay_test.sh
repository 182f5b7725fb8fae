#!/usr/bin/env bash
# The window program replays scripts as asst4-headless does: every public check runs through the
# grader twice, with asst4-headless as the runner and with the window program (asst4 --script, on
# Xvfb, asst4-grade --display), and every state and frame the two write must agree within the
# compare tolerances (asst4-compare's defaults), with the same verdict for each check.
# Usage: replay_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
command -v Xvfb >/dev/null || { echo "replay test needs Xvfb (scripts/install-deps.sh installs it)"; exit 1; }
# shellcheck source=xvfb.sh
source "$(dirname "$0")/xvfb.sh"
work=$(mktemp -d)
xvfb_pid=""
cleanup() {
  stop_xvfb
  rm -rf "$work"
}
trap cleanup EXIT
start_xvfb 1600x1200x24 "$work/xvfb.log"

grade() {  # grade NAME RUNNER_ARGS...: the public checks with that runner, into $work/NAME
  local name=$1
  shift
  "$build/grading/asst4-grade" --checks "$source_dir/grading/checks/public" --unconfined \
    --reference "$build/asst4-headless" --expected "$work/expected" --probe "$build/grading/asst4-probe" \
    --out "$work/$name" "$@" >"$work/$name.txt" 2>&1 || true
  grep -E '^(pass|FAIL) ' "$work/$name.txt" >"$work/$name.verdicts" || true
}
grade headless --headless "$build/asst4-headless"
grade window --headless "$build/asst4" --display

fail() { echo "FAIL: $*"; echo "--- headless"; cat "$work/headless.txt"; echo "--- window"; cat "$work/window.txt"; xvfb_report; exit 1; }
[ -s "$work/headless.verdicts" ] || fail "the grader ran no check with asst4-headless"
diff "$work/headless.verdicts" "$work/window.verdicts" || fail "the verdicts differ"

# A check's outputs are in runs/CHECK/run/ when it ran alone (every check of the window program)
# or runs/batch-N/run/out/CHECK/ when it ran in a batch (asst4-headless).
output_of() {  # output_of RUNNER CHECK FILE: the path of the file that CHECK's run wrote
  for candidate in "$work/$1/runs/$2/run/$3" "$work/$1"/runs/batch-*/run/out/"$2/$3"; do
    [ -e "$candidate" ] && { echo "$candidate"; return; }
  done
}
compared=0
for seen in "$work"/headless/runs/*/run/*.json "$work"/headless/runs/*/run/*.png \
            "$work"/headless/runs/batch-*/run/out/*/*.json "$work"/headless/runs/batch-*/run/out/*/*.png; do
  [ -e "$seen" ] || continue
  file=$(basename "$seen") check=$(basename "$(dirname "$seen")")
  [ "$check" = run ] && check=$(basename "$(dirname "$(dirname "$seen")")")
  other=$(output_of window "$check" "$file")
  [ -n "$other" ] || fail "the window did not write $file for $check"
  "$build/asst4-compare" "$seen" "$other" >"$work/compare.txt" 2>&1 ||
    fail "$check/$file differs between asst4-headless and the window: $(cat "$work/compare.txt")"
  compared=$((compared + 1))
done
[ "$compared" -gt 0 ] || fail "no outputs to compare"
echo "the window's replay agrees with asst4-headless: $(wc -l <"$work/headless.verdicts") checks, $compared files"
