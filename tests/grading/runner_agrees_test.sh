#!/bin/sh
# The check files are scripts in the headless runner's own syntax: run by the reference
# asst4-headless, in the folder of the reference files they name, every expectation of every script
# check passes (exit 0), so the grader's judging and the runner's agree on the reference.
# Usage: runner_agrees_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR
set -eu
src=$1 ref=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
"$ref/grading/asst4-grade" --make-expected --checks "$src/grading/checks/public" --checks "$src/grading/instructor/checks/private" \
  --reference "$ref/asst4-headless" --expected "$work/expected"
ran=0
for check in "$src"/grading/checks/public/*.check "$src"/grading/instructor/checks/private/*.check; do
  grep -q '^# probe:' "$check" && continue  # API probes are asst4-probe's, not scripts
  name=$(basename "$check" .check)
  folder=$work/expected/$name
  mkdir -p "$folder"
  # shellcheck disable=SC2046
  if ! (cd "$folder" && "$ref/asst4-headless" --script "$check" $(sed -n 's/^# options: //p' "$check") \
        >"$work/$name.out" 2>"$work/$name.err"); then
    echo "FAIL: the reference runner rejects $name: $(tail -3 "$work/$name.err")" >&2
    exit 1
  fi
  ran=$((ran + 1))
done
[ $ran -ge 20 ] || { echo "FAIL: only $ran script checks" >&2; exit 1; }
echo "the reference runner passes every expectation of all $ran script checks"
