#!/bin/sh
# Grades one submission inside a grading service's container and writes the service's results file:
# finds the task files (at the submission's top or one folder down), copies them into a folder only
# root can read, grades them with grading/pipeline/grade.sh against the grader that setup.sh built, and turns
# report.json into the service's format (gradescope.jq or prairielearn.jq). The results file is
# written by this script, as root, after the grade (and with it every process of the submission)
# has ended, into a folder the submission's uid cannot write; it replaces whatever is there.
# Usage: grade-submission.sh gradescope|prairielearn SUBMISSION_DIR RESULTS_FILE
# Layout: this script is INSTALL/asst4/grading/services/; setup.sh built INSTALL/build and the
# harness in INSTALL/cache. Scratch goes to INSTALL/work (root only). Exit status 0 when the results
# file was written, 2 otherwise.
# Relies on POSIX sh, jq and grade.sh's own tools.
set -eu
if [ $# -ne 3 ]; then echo "usage: $0 gradescope|prairielearn SUBMISSION_DIR RESULTS_FILE" >&2; exit 2; fi
format=$1 submission=$2 results=$3
case $format in gradescope|prairielearn) ;; *) echo "grade-submission: unknown format $format" >&2; exit 2 ;; esac
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
install=$(dirname "$src")
build=$install/build cache=$install/cache work=$install/work
start=$(date +%s)
task_files=$(cat "$src/grading/task-files.txt")
umask 022  # the programs grade.sh builds in the cache must stay readable by the uid they run as
rm -rf "$work"; mkdir -m 700 "$work"; mkdir "$work/submission"  # root's alone: the copy, the report

# ---- where the task files are: the top of the submission, else the one folder below it that holds
# any (a zip of the folder; __MACOSX and hidden folders are skipped)
holds_task_file() {
  for f in $task_files; do [ -f "$1/$f" ] && return 0; done
  return 1
}
folder="" problem="" notes=""
if [ ! -d "$submission" ]; then
  problem="there is no submission folder ($submission)"
elif holds_task_file "$submission"; then
  folder=$submission
else
  for d in "$submission"/*/; do
    d=${d%/}
    [ -d "$d" ] && [ ! -L "$d" ] || continue
    case $(basename "$d") in __MACOSX|.*) continue ;; esac
    holds_task_file "$d" || continue
    if [ -n "$folder" ]; then problem="task files in more than one folder ($(basename "$folder"), $(basename "$d")): submit one copy"; fi
    folder=$d
  done
  [ -n "$folder" ] || [ -n "$problem" ] ||
    problem="the submission holds none of the task files ($(echo $task_files)), neither at its top nor one folder down"
fi
# Only regular files are copied: a symbolic link could point at the grader's own files.
if [ -z "$problem" ]; then
  for f in $task_files; do
    if [ -L "$folder/$f" ]; then notes="$notes$f is a symbolic link and was not used; "
    elif [ -f "$folder/$f" ]; then cp "$folder/$f" "$work/submission/$f"
    fi
  done
  holds_task_file "$work/submission" || problem="the task files in the submission are symbolic links, not files"
fi

# ---- grade
status=2
if [ -z "$problem" ]; then
  status=0
  # As many steps and builds' checks at once as the container has CPUs (its cgroup's quota), at least 1.
  # At the uid level every grade first proves that the uid the submission runs as can read none of
  # the grader's files: the tree, the build, the cache's closed parts, and what setup.sh locked.
  GRADE_PRIVATE=$(cat "$install/private-paths" 2>/dev/null || true) \
  JOBS=$(sh "$src/scripts/cpus.sh") sh "$src/grading/pipeline/grade.sh" "$src" "$build" "$work/submission" "$work/report" "$cache" \
    >"$work/grade.log" 2>&1 || status=$?
  cat "$work/grade.log"  # the service keeps this output for the instructor (hidden from students)
  if [ $status -gt 1 ] || [ ! -f "$work/report/report.json" ]; then
    problem="the grader could not grade this submission (exit status $status): $(tail -n 3 "$work/grade.log" | sed "s|$install/||g")"
  fi
fi

# ---- the results file: converted in root's scratch folder, then moved into place
seconds=$(( $(date +%s) - start ))
converted=$work/results.json
if [ -z "$problem" ]; then
  jq -L "$here" --arg error "" --arg notes "$notes" --argjson seconds "$seconds" -f "$here/$format.jq" \
    "$work/report/report.json" >"$converted" 2>"$work/jq.log" ||
    problem="the grader's report could not be converted: $(head -n 1 "$work/jq.log")"
fi
if [ -n "$problem" ]; then
  echo "grade-submission: $problem" >&2
  jq -L "$here" -n --arg error "$problem" --arg notes "$notes" --argjson seconds "$seconds" -f "$here/$format.jq" >"$converted"
fi
results_dir=$(dirname "$results")
mkdir -p "$results_dir"
chown 0:0 "$results_dir" 2>/dev/null || true
chmod 755 "$results_dir"
rm -f "$results.tmp"
cp "$converted" "$results.tmp"
chmod 644 "$results.tmp"
mv -f "$results.tmp" "$results"
echo "grade-submission: wrote $results ($(jq -r '.score // "no score"' "$results"), $seconds s)"
