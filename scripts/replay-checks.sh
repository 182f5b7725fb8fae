#!/usr/bin/env bash
# Replays each public check whose expectations the script itself can check (picked, eye, mode: no
# probe, no expected files) in the window program, with the check's options; every one must pass
# (exit 0). For systems where the grader itself is not built (macOS, Windows: its sandbox is
# Linux's), so the desktop workflow checks the window's replay there.
# Usage: replay-checks.sh PROGRAM CHECKS_FOLDER
set -euo pipefail
program=$1 checks=$2
ran=0
for check in "$checks"/*.check; do
  if grep -qE '^# probe:|^expect (state|image|accum)' "$check"; then continue; fi
  read -r -a options <<<"$(sed -n 's/^# options: *//p' "$check")"
  echo "replay: $(basename "$check")"
  "$program" ${options[@]+"${options[@]}"} --script "$check"
  ran=$((ran + 1))
done
[ "$ran" -gt 0 ] || { echo "replay-checks: no check to replay in $checks"; exit 1; }
echo "replay-checks: $ran checks passed in the window"
