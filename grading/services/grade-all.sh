#!/bin/sh
# Grades every folder of a class: SUBMISSIONS_DIR/NAME (a folder with the student's task files) into
# REPORTS_DIR/NAME/ with grading/pipeline/grade.sh, then writes REPORTS_DIR/scores.csv (name, score, the four
# tasks' scores, the confinement the programs ran with, and graded or why not). A folder whose task
# files are the ones its report was made from, by the same checks, reference and grader, keeps its
# report and is not graded again (REPORTS_DIR/NAME/graded-from.sha256 holds that key).
# A student's task files are found as the grading services find them (grade-submission.sh): at the
# top of NAME, else in the one folder below it that holds any (__MACOSX and hidden folders skipped).
# Up to JOBS folders (default: the CPUs this machine or container may use, scripts/cpus.sh) are graded
# at once: each grade of grade.sh works in a folder of its own over the cache's shared harness.
# At the uid level (no namespaces, as in a Docker container) the class's submissions and reports are
# private too: the reports folder is made root's alone, and grading/pipeline/lock-check.sh must find the
# submissions locked before anything is built (else exit 2, saying how to lock them).
# Usage: grading/services/grade-all.sh SOURCE_DIR REFERENCE_BUILD_DIR SUBMISSIONS_DIR REPORTS_DIR. GRADE_CACHE: the
# cache grade.sh builds in (default REFERENCE_BUILD_DIR/grade-cache); GRADE_ONLY, GRADE_OPTIONS go to it.
# Exit status: 0 every folder has a report, 1 some could not be graded, 2 bad arguments.
# Relies on POSIX sh, find, xargs -0 -P, sha256sum and jq.
set -eu
self=$0
if [ "${1:-}" = "--one" ]; then  # the part each worker runs: --one SOURCE REF SUBMISSIONS REPORTS KEY_BASE NAME
  shift
  src=$1 ref=$2 submissions=$3 reports=$4 base=$5 name=$6
  cache=${GRADE_CACHE:-$ref/grade-cache}
  task_files=$(cat "$src/grading/task-files.txt")
  top=$submissions/$name out=$reports/$name
  dir="" problem=""
  holds_task_file() { for f in $task_files; do [ -f "$1/$f" ] && [ ! -L "$1/$f" ] && return 0; done; return 1; }
  if holds_task_file "$top"; then dir=$top
  else
    for d in "$top"/*/; do
      d=${d%/}
      [ -d "$d" ] && [ ! -L "$d" ] || continue
      case $(basename "$d") in __MACOSX|.*) continue ;; esac
      holds_task_file "$d" || continue
      [ -z "$dir" ] || problem="task files in more than one folder ($(basename "$dir"), $(basename "$d")): keep one copy"
      dir=$d
    done
    [ -n "$dir" ] || problem="it holds none of the task files ($(echo $task_files)), neither at its top nor one folder down"
  fi
  if [ -n "$problem" ]; then
    mkdir -p "$out"; rm -f "$out/graded-from.sha256"
    echo "grade: $name is not a submission: $problem" > "$out/grade.log"
    echo "not graded $name (not a submission)"; exit 0
  fi
  key=$( { echo "$base"; for f in $task_files; do
             if [ -f "$dir/$f" ]; then printf '%s ' "$f"; sha256sum < "$dir/$f"; else echo "$f missing"; fi
           done; } | sha256sum | cut -d" " -f1)
  if [ -f "$out/report.json" ] && [ "$(cat "$out/graded-from.sha256" 2>/dev/null)" = "$key" ]; then
    echo "unchanged $name"; exit 0
  fi
  log=$reports/.logs/$name.log
  rm -f "$out/graded-from.sha256"  # a grade stopped half way leaves no key
  status=0
  # The folders are graded JOBS at once, so each grade builds and runs one step at a time
  # (GRADE_JOBS=1): JOBS processes in all, not JOBS times JOBS.
  GRADE_JOBS=1 sh "$src/grading/pipeline/grade.sh" "$src" "$ref" "$dir" "$out" "$cache" >"$log" 2>&1 || status=$?
  [ "$dir" = "$top" ] || sed -i "1i grade-all: the task files of $name are in its folder $(basename "$dir")" "$log"
  mkdir -p "$out"
  cp "$log" "$out/grade.log"
  if [ $status -le 1 ] && [ -f "$out/report.json" ]; then
    echo "$key" > "$out/graded-from.sha256"
    echo "graded $name"
  else
    rm -f "$out/graded-from.sha256"
    echo "not graded $name (grade.sh exit status $status)"
  fi
  exit 0
fi

if [ $# -ne 4 ]; then echo "usage: $0 SOURCE_DIR REFERENCE_BUILD_DIR SUBMISSIONS_DIR REPORTS_DIR" >&2; exit 2; fi
[ -d "$1" ] && [ -d "$2" ] || { echo "grade-all: $1 or $2 is not a folder" >&2; exit 2; }
[ -d "$3" ] || { echo "grade-all: $3 is not a folder of submissions" >&2; exit 2; }
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) submissions=$(cd "$3" && pwd)
mkdir -p "$4/.logs"
reports=$(cd "$4" && pwd)
jobs=${JOBS:-$(sh "$src/scripts/cpus.sh")}
[ -x "$ref/grading/asst4-grade" ] || { echo "grade-all: $ref/grading/asst4-grade is missing: build the grader first (make grade-all does)" >&2; exit 2; }
cache=${GRADE_CACHE:-$ref/grade-cache}
# The uid level (no namespaces): the reports are root's alone, and nobody is graded while the
# submissions, the tree or the build are readable by the sandbox's uid (lock-check.sh; grade.sh
# checks again before each grade, with the cache's own files).
case " ${GRADE_OPTIONS:-} " in *" --unconfined "*) level=none ;; *)
  level=none; [ ! -x "$ref/grading/asst4-sandbox" ] || level=$("$ref/grading/asst4-sandbox" --levels | cut -d" " -f1) ;;
esac
if [ "$level" = uid ]; then
  chmod 700 "$reports"
  mkdir -p "$cache"; cache=$(cd "$cache" && pwd)
  sh "$src/grading/pipeline/lock-check.sh" "$ref/grading/asst4-sandbox" uid "$src" "$ref" "$cache" "$submissions" "$reports" >/dev/null ||
    exit $?
  export GRADE_PRIVATE="$submissions $reports"
fi

# What every report depends on besides the submission: the checks chosen, the reference's task files,
# the grader's program and scripts, its options.
base=$( { echo "only=${GRADE_ONLY:-} options=${GRADE_OPTIONS:-}"; cd "$src"; for f in grading/task-files.txt $(cat grading/task-files.txt) grading/pipeline/grade.sh grading/pipeline/build-step.sh grading/pipeline/markers.awk grading/pipeline/splice.awk grading/pipeline/regions.awk; do sha256sum "$f"; done
          find grading/checks $([ ! -d grading/instructor/checks ] || echo grading/instructor/checks) -type f \( -name '*.check' -o -name rubric.txt \) | LC_ALL=C sort | while IFS= read -r f; do sha256sum "$f"; done
          sha256sum < "$ref/grading/asst4-grade"; } | sha256sum | cut -d" " -f1)

list=$reports/.logs/folders
(cd "$submissions" && find . -mindepth 1 -maxdepth 1 -type d ! -name '.*' | sed 's|^\./||' | LC_ALL=C sort) > "$list"
count=$(grep -c '' "$list" || true)
echo "grade-all: $count folders in $submissions, $jobs at once"
tr '\n' '\0' < "$list" | xargs -0 -r -P "$jobs" -n 1 sh "$self" --one "$src" "$ref" "$submissions" "$reports" "$base" |
  tee "$reports/.logs/last-run.txt"

# ---- scores.csv, in the folders' order
csv=$reports/scores.csv
# The rubric's parts (grading/checks/rubric.txt) are columns of their own, after the tasks'.
parts=$(awk '$1 == "part" { printf "%s%s", sep, $2; sep = " " }' "$src/grading/checks/rubric.txt")
{
  echo "name,score,task1,task2,task3,task4,$(echo "$parts" | tr ' ' ','),confinement,status"
  while IFS= read -r name; do
    out=$reports/$name
    if [ -f "$out/graded-from.sha256" ] && [ -f "$out/report.json" ]; then
      jq -r -L "$src/grading/services" --arg name "$name" --arg parts "$parts" 'include "common";
        task_table as $t | part_table as $p
        | [$name, (.score // 0 | round1), ($t["1","2","3","4"] | .score // 0 | round1),
           ($parts | split(" ")[] as $n | $p[$n] | .score // 0 | round1), confinement, "graded"] | @csv' \
        "$out/report.json"
    else
      why=$(grep -m1 -E '^grade: |error' "$out/grade.log" 2>/dev/null | head -c 200 || true)
      jq -rn --arg name "$name" --arg parts "$parts" --arg why "not graded: ${why:-see $name/grade.log}" \
        '[$name, "", "", "", "", "", ($parts | split(" ")[] | ""), "", $why] | @csv'
    fi
  done < "$list"
} > "$csv.tmp"
mv -f "$csv.tmp" "$csv"
graded=$(grep -c '^graded ' "$reports/.logs/last-run.txt" || true)
unchanged=$(grep -c '^unchanged ' "$reports/.logs/last-run.txt" || true)
failed=$(grep -c '^not graded ' "$reports/.logs/last-run.txt" || true)
echo "grade-all: $graded graded, $unchanged unchanged, $failed not graded; scores in $csv"
[ "$failed" -eq 0 ]
