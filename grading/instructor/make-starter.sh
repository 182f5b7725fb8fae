#!/bin/sh
# Writes the starter tree: the project with every task region's reference code replaced by its
# starter text (grading/pipeline/regions.awk), without anything that is the instructor's alone (below), plus
# the public checks' expected files made by the reference program.
# Usage: grading/instructor/make-starter.sh SOURCE_DIR OUT_DIR REFERENCE_BUILD_DIR. Relies on POSIX sh, awk, git.
set -eu
if [ $# -ne 3 ]; then echo "usage: $0 SOURCE_DIR OUT_DIR REFERENCE_BUILD_DIR" >&2; exit 2; fi
src=$1 out=$2 ref=$3
for program in "$ref/asst4-headless" "$ref/grading/asst4-grade"; do
  [ -x "$program" ] || { echo "make-starter: $program is missing: build the reference first" >&2; exit 2; }
done
if [ -e "$out" ] && [ -n "$(ls -A "$out" 2>/dev/null)" ]; then
  echo "make-starter: $out exists and is not empty; give a new folder" >&2; exit 2
fi
mkdir -p "$out"

# What the starter holds: the tracked files that grading/audiences.txt gives it (the task files, the
# given code, the public checks, the grader's and the headless runner's sources that `make check`
# builds); the tests, benchmarks, CI, the instructor's folder (private checks, seeded mistakes,
# instructor docs and tools), the grading pipeline and services and the sandbox stay with the
# instructor: the starter's asst4-grade is built without the sandbox and grades --unconfined only, as
# make check does. The top-level README is replaced by grading/instructor/STARTER-README.md.
files=$(sh "$src/grading/pipeline/files-for.sh" "$src" starter) || exit 2
printf '%s\n' "$files" |
while IFS= read -r file; do
  mkdir -p "$out/$(dirname "$file")"
  if grep -qx "$file" "$src/grading/task-files.txt"; then
    awk -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/regions.awk" "$src/$file" > "$out/$file"
  else
    cp -p "$src/$file" "$out/$file"
  fi
done
cp "$src/grading/instructor/STARTER-README.md" "$out/README.md"
# The starter's own task files, kept as they are handed out, and the two scripts that compare the
# student's code outside the regions with them as the grade does (make check runs them).
mkdir -p "$out/grading/checks/given"
for file in $(cat "$src/grading/task-files.txt"); do cp "$out/$file" "$out/grading/checks/given/$file"; done
cp "$src/grading/pipeline/markers.awk" "$src/grading/pipeline/given-diff.sh" "$out/grading/checks/given/"

"$ref/grading/asst4-grade" --make-expected --checks "$src/grading/checks/public" \
  --reference "$ref/asst4-headless" --expected "$out/grading/checks/expected"

# The seeded mistakes' signatures on the public checks (grading/grader/diagnose.h), so that make check
# names the mistake a failed public check shows, as the grade does; the patches stay here. grade.sh
# makes them once in the grade cache (GRADE_CACHE, else REFERENCE_BUILD_DIR/grade-cache), grading the
# reference's own task files (unconfined: it is the instructor's code).
cache=${GRADE_CACHE:-$ref/grade-cache}
scratch=$(mktemp -d); trap 'rm -rf "$scratch"' EXIT
for file in $(cat "$src/grading/task-files.txt"); do cp "$src/$file" "$scratch/"; done
GRADE_OPTIONS=--unconfined GRADE_ONLY=t1_draw_default_frame "$src/grading/pipeline/grade.sh" "$src" "$ref" "$scratch" \
  "$scratch/report" "$cache" >"$scratch/grade.log" 2>&1 || [ $? -eq 1 ] ||
  { echo "make-starter: the mistakes' signatures could not be made: $(tail -3 "$scratch/grade.log")" >&2; exit 3; }
for mistake in "$cache"/closed/signatures/*/; do
  name=$(basename "$mistake")
  for check in "$src"/grading/checks/public/*.check; do
    check=$(basename "$check" .check)
    [ -d "$mistake/$check" ] || continue
    mkdir -p "$out/grading/checks/signatures/$name"
    cp -r "$mistake/$check" "$out/grading/checks/signatures/$name/"
    cp "$mistake/what.txt" "$out/grading/checks/signatures/$name/"
  done
done
echo "make-starter: wrote $out (build it with: cd $out && make check)"
