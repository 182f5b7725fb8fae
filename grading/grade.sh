#!/bin/sh
# Grades one submission (a folder with the student's copies of the task files, grading/task-files.txt):
# builds them into a copy of an already built harness tree (only the changed files recompile), then
# runs asst4-grade over the public and private checks. A task file that does not compile is
# replaced by its starter version, and the checks that need it fail with the compiler's first error.
# Usage: grading/grade.sh SOURCE_DIR REFERENCE_BUILD_DIR SUBMISSION_DIR REPORT_DIR [CACHE_DIR]
# GRADE_OPTIONS (e.g. "--limit memory=1G --limit wall=20", or --unconfined) go to asst4-grade.
# Exit status: 0 every check passed, 1 some failed, 2 not a submission (or no reference build), 3 the
# grader failed while grading (asst4-grade; the report holds the checks run before, and the error).
set -eu
if [ $# -lt 4 ] || [ $# -gt 5 ]; then
  echo "usage: $0 SOURCE_DIR REFERENCE_BUILD_DIR SUBMISSION_DIR REPORT_DIR [CACHE_DIR]" >&2; exit 2
fi
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) submission=$3 report=$4
cache=${5:-$ref/grade-cache}
task_files=$(cat "$src/grading/task-files.txt")

# ---- is it a submission?
if [ ! -d "$submission" ]; then echo "grade: $submission is not a folder" >&2; exit 2; fi
found=0
for f in $task_files; do [ -f "$submission/$f" ] && found=1; done
if [ $found -eq 0 ]; then
  echo "grade: $submission is not a submission: it holds none of the task files ($(echo $task_files))" >&2; exit 2
fi
for program in "$ref/asst4-headless" "$ref/grading/asst4-grade"; do
  [ -x "$program" ] || { echo "grade: $program is missing: build the reference first (make grade does)" >&2; exit 2; }
done

# ---- the pristine harness: the reference tree configured and built once at $cache/work, then kept
# as $cache/pristine. Every grade starts from a copy at the same path, so CMake's absolute paths hold.
harness_files() {  # what the harness is built from: not the tests, checks, mistakes or documents
  git -C "$src" ls-files | grep -Ev '^(tests/|bench/|\.ci/|docs/|grading/checks/|grading/mistakes/)|\.md$|^Makefile$'
}
# The stamp leaves out the grader's own sources: the harness builds only the programs under test.
stamp=$(cd "$src" && harness_files | grep -Ev '^grading/(grade|judge|checkfile|report|child)\.|\.sh$' | tr '\n' '\0' |
  xargs -0 cksum | cksum | cut -d" " -f1)
if [ ! -f "$cache/pristine/stamp" ] || [ "$(cat "$cache/pristine/stamp")" != "$stamp" ]; then
  echo "grade: building the harness once in $cache (later grades rebuild only the task files)"
  rm -rf "$cache/work" "$cache/pristine" "$cache/expected"  # a changed reference makes new expected files
  mkdir -p "$cache/work/src"
  (cd "$src" && harness_files | tar -cf - -T -) | (cd "$cache/work/src" && tar -xf -)
  cmake -S "$cache/work/src" -B "$cache/work/build" -DCMAKE_BUILD_TYPE=Release -DASST4_HEADLESS=ON \
    -DBUILD_TESTING=OFF -DASST4_BENCH=OFF >"$cache/configure.log"
  cmake --build "$cache/work/build" -j"${JOBS:-2}" --target asst4-headless asst4-probe >"$cache/build.log"
  echo "$stamp" > "$cache/work/stamp"
  cp -a "$cache/work" "$cache/pristine"
fi
rm -rf "$cache/work"
cp -a "$cache/pristine" "$cache/work"
work=$cache/work/src

# ---- the submission's task files (a missing one gets its starter version); an unchanged file keeps
# its old time stamp, so it is not recompiled.
use_file() {  # use_file TASK_FILE CONTENT_FILE
  if ! cmp -s "$2" "$work/$1"; then cp "$2" "$work/$1"; fi
}
starter_of() { awk -f "$src/grading/regions.awk" "$src/$1"; }
tmp=$cache/tmp; rm -rf "$tmp"; mkdir -p "$tmp"
for f in $task_files; do
  if [ -f "$submission/$f" ]; then use_file "$f" "$submission/$f"
  else starter_of "$f" > "$tmp/$f"; use_file "$f" "$tmp/$f"; fi
done

# ---- build; a file that does not compile is reported, replaced by its starter version, and rebuilt.
build() { cmake --build "$cache/work/build" -j"${JOBS:-2}" --target asst4-headless asst4-probe -- -k >"$1" 2>&1; }
not_built=$tmp/not-built.txt; : > "$not_built"
if ! build "$tmp/build.log"; then
  for f in $task_files; do
    first=$(grep -a -m1 -E "(^|/)$f:[0-9]+:([0-9]+:)? (fatal )?error:" "$tmp/build.log" || true)
    if [ -n "$first" ]; then
      printf '%s\t%s\n' "$f" "$(echo "$first" | LC_ALL=C sed "s|^.*/$f:|$f:|")" >> "$not_built"
      starter_of "$f" > "$tmp/$f"; use_file "$f" "$tmp/$f"
    fi
  done
  if ! build "$tmp/build2.log"; then
    first=$(grep -a -m1 -E "error" "$tmp/build2.log" | LC_ALL=C sed "s|$work/||g")
    for f in $task_files; do
      grep -q "^$f	" "$not_built" || printf '%s\t%s\n' "$f" "does not link with the harness: $first" >> "$not_built"
    done
  fi
fi

mkdir -p "$report"
private=""; [ -d "$src/grading/checks/private" ] && private="--checks $src/grading/checks/private"
status=0
# shellcheck disable=SC2086
"$ref/grading/asst4-grade" --checks "$src/grading/checks/public" $private \
  --headless "$cache/work/build/asst4-headless" --probe "$cache/work/build/grading/asst4-probe" \
  --reference "$ref/asst4-headless" --expected "$cache/expected" --out "$report" --work "$cache/runs" \
  --not-built "$not_built" ${GRADE_ONLY:+--only "$GRADE_ONLY"} ${GRADE_OPTIONS:-} || status=$?
exit $status
