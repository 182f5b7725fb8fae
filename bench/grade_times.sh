#!/bin/sh
# How long a grade takes once the harness is built (bench/README.md, "Grading"): the reference's
# task files (grading/task-files.txt) all changed (a new comment line in each, so no object is kept yet), then the
# same files again (nothing changed: every object and program is kept), and a submission that
# hangs at start-up in every check. Each three times; prints the median of the wall times, the
# median of each step's (grade.sh's GRADE_CLOCK: the steps of grade.sh, each confined compile and
# link of build-step.sh), the machine, and the load average before and after.
# Usage: bench/grade_times.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR [CACHE_DIR]. Relies on sh, awk, date.
set -eu
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) work=$3 cache=${4:-$3/cache}
mkdir -p "$work"
work=$(cd "$work" && pwd)
seconds() { date +%s.%N; }
median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
grade() {  # grade SUBMISSION KIND: prints the wall seconds; the steps' clock goes to WORK/clock-KIND.txt
  start=$(seconds)
  : > "$work/clock.txt"
  GRADE_CLOCK=$work/clock.txt "$src/grading/pipeline/grade.sh" "$src" "$ref" "$1" "$work/report" "$cache" >"$work/grade.log" 2>&1 || true
  echo "$(seconds) $start" | awk '{ printf "%.2f\n", $1 - $2 }'
  n=$(($(cat "$work/runs-$2" 2>/dev/null || echo 0) + 1)); echo $n > "$work/runs-$2"
  sed "s/^/$n /" "$work/clock.txt" >> "$work/clock-$2.txt"
}
steps() {  # steps KIND: each step's median over the runs, in the order of the first run
  awk '{ step = $2; sub(/:.*/, "", step)
         if (!(step in seen)) { seen[step] = 1; order[++n] = step }
         sum[$1, step] += $3; runs[$1] = 1 }
       END { for (i = 1; i <= n; i++) {
               m = 0; for (r in runs) v[++m] = sum[r, order[i]] + 0
               for (a = 1; a <= m; a++) for (b = a + 1; b <= m; b++) if (v[b] < v[a]) { t = v[a]; v[a] = v[b]; v[b] = t }
               printf "%s%s %.2f", (i > 1 ? ", " : ""), order[i], v[int((m + 1) / 2)] }
             print "" }' "$work/clock-$1.txt"
}
# in_regions FILE LINE: LINE put into every helpers region of FILE (// TASK N BEGIN: your own includes
# ...), so that every build of the file compiles it (a line outside the regions is given code, which
# the grade does not compile).
in_regions() {
  LINE=$2 awk '{ print } index($0, " BEGIN: your own includes") { print ENVIRON["LINE"] }' "$1" > "$1.new" && mv "$1.new" "$1"
}
submission() {  # submission DIR MARK: the reference's task files, each region of helpers with a comment line MARK
  rm -rf "$1"; mkdir -p "$1"
  for f in $(cat "$src/grading/task-files.txt"); do cp "$src/$f" "$1/$f"; in_regions "$1/$f" "// $2"; done
}
rm -f "$work"/clock-*.txt "$work"/runs-*
echo "machine: $(nproc) CPUs, $(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -1), $(uname -r)"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
submission "$work/warm" "warm-up $(seconds)"; grade "$work/warm" warm >/dev/null  # the harness, the expected files
: > "$work/changed.txt"; : > "$work/unchanged.txt"; : > "$work/hangs.txt"
for i in 1 2 3; do
  submission "$work/sub" "run $i $(seconds)"
  grade "$work/sub" changed >> "$work/changed.txt"
  grade "$work/sub" unchanged >> "$work/unchanged.txt"
done
# A program that hangs before its first frame in every build: an endless loop in a static
# initializer of each task file, in its regions of helpers.
submission "$work/hang" "hangs $(seconds)"
for f in $(cat "$src/grading/task-files.txt"); do
  in_regions "$work/hang/$f" '[[maybe_unused]] static const int kHang = [] { for (volatile int spin = 0;; spin = spin + 1) {} return 0; }();'
done
for i in 1 2 3; do grade "$work/hang" hangs >> "$work/hangs.txt"; done
grep -c 'not run' "$work/report/report.md" > "$work/not-run.txt" || true
echo "every task file changed: $(median < "$work/changed.txt") s (runs: $(tr '\n' ' ' < "$work/changed.txt"))"
echo "  steps (s, medians; compile and link: the sum of the confined runs, JOBS at a time): $(steps changed)"
echo "nothing changed:        $(median < "$work/unchanged.txt") s (runs: $(tr '\n' ' ' < "$work/unchanged.txt"))"
echo "  steps: $(steps unchanged)"
echo "hangs in every check:   $(median < "$work/hangs.txt") s (runs: $(tr '\n' ' ' < "$work/hangs.txt")), $(cat "$work/not-run.txt") checks not run"
echo "  steps: $(steps hangs)"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
