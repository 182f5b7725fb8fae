#!/bin/sh
# Writes the starter tree: the project with every task region's reference code replaced by its
# starter text (grading/regions.awk), without anything that is the instructor's alone (below), plus
# the public checks' expected files made by the reference program.
# Usage: grading/make-starter.sh SOURCE_DIR OUT_DIR REFERENCE_BUILD_DIR. Relies on POSIX sh, awk, git.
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

# What the starter holds: the tracked files (the task files, the given code, the public checks, the
# grader's and the headless runner's sources that `make check` builds), minus what is the
# instructor's alone: the project's tests, benchmarks and CI, the private checks, the seeded
# mistakes, and the documents and scripts that describe them or how grading works (grading/README.md,
# this script, grade.sh, regions.awk, the instructors' and testers' docs). The top-level README is
# replaced by STARTER-README.md, which is not shipped a second time.
instructors_only='^(tests/|bench/|\.ci/|\.github/|grading/checks/private/|grading/mistakes/)'
instructors_only="$instructors_only|^grading/(README\.md|STARTER-README\.md|make-starter\.sh|grade\.sh|build-step\.sh|lock-check\.sh|regions\.awk)\$"
instructors_only="$instructors_only|^docs/(instructors|testing)\.md\$"
git -C "$src" ls-files | grep -Ev "$instructors_only" |
while IFS= read -r file; do
  mkdir -p "$out/$(dirname "$file")"
  if grep -qx "$file" "$src/grading/task-files.txt"; then
    awk -f "$src/grading/regions.awk" "$src/$file" > "$out/$file"
  else
    cp -p "$src/$file" "$out/$file"
  fi
done
cp "$src/grading/STARTER-README.md" "$out/README.md"

"$ref/grading/asst4-grade" --make-expected --checks "$src/grading/checks/public" \
  --reference "$ref/asst4-headless" --expected "$out/grading/checks/expected"
echo "make-starter: wrote $out (build it with: cd $out && make check)"
