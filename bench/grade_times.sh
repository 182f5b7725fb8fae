#!/bin/sh
# How long a grade takes once the harness is built (bench/README.md, "Grading"): the reference's
# task files with all four changed (a new comment line in each, so no object is kept yet), then the
# same files again (nothing changed: every object and program is kept), and a submission that
# hangs at start-up in every check. Each three times; prints the median of the wall times.
# Usage: bench/grade_times.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR [CACHE_DIR]. Relies on sh, awk, date.
set -eu
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) work=$3 cache=${4:-$3/cache}
mkdir -p "$work"
seconds() { date +%s.%N; }
median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
grade() {  # grade SUBMISSION: prints the wall seconds
  start=$(seconds)
  "$src/grading/pipeline/grade.sh" "$src" "$ref" "$1" "$work/report" "$cache" >"$work/grade.log" 2>&1 || true
  echo "$(seconds) $start" | awk '{ printf "%.2f\n", $1 - $2 }'
}
submission() {  # submission DIR MARK: the reference's task files, each with a comment line MARK
  rm -rf "$1"; mkdir -p "$1"
  for f in $(cat "$src/grading/task-files.txt"); do { cat "$src/$f"; echo "// $2"; } > "$1/$f"; done
}
submission "$work/warm" "warm-up $(seconds)"; grade "$work/warm" >/dev/null  # the harness, the expected files
: > "$work/changed.txt"; : > "$work/unchanged.txt"; : > "$work/hangs.txt"
for i in 1 2 3; do
  submission "$work/sub" "run $i $(seconds)"
  grade "$work/sub" >> "$work/changed.txt"
  grade "$work/sub" >> "$work/unchanged.txt"
done
# A program that hangs before its first frame in every build: an endless loop in a static
# initializer of each task file, outside the regions.
submission "$work/hang" "hangs $(seconds)"
for f in $(cat "$src/grading/task-files.txt"); do
  echo '[[maybe_unused]] static const int kHang = [] { for (volatile int spin = 0;; spin = spin + 1) {} return 0; }();' \
    >> "$work/hang/$f"
done
for i in 1 2 3; do grade "$work/hang" >> "$work/hangs.txt"; done
grep -c 'not run' "$work/report/report.md" > "$work/not-run.txt" || true
echo "all four files changed: $(median < "$work/changed.txt") s (runs: $(tr '\n' ' ' < "$work/changed.txt"))"
echo "nothing changed:        $(median < "$work/unchanged.txt") s (runs: $(tr '\n' ' ' < "$work/unchanged.txt"))"
echo "hangs in every check:   $(median < "$work/hangs.txt") s (runs: $(tr '\n' ' ' < "$work/hangs.txt")), $(cat "$work/not-run.txt") checks not run"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
