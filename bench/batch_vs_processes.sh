#!/usr/bin/env bash
# Scripts per second: one asst4-headless process per script against one --batch run of the same
# scripts, on this machine, in one go. Two workloads: a grading script (a pick, a drag, five
# expectations and a state file) and the same with a screenshot (a PNG encode per script).
# Usage: bench/batch_vs_processes.sh BUILD_DIR [SCRIPTS [ROUNDS]]  (defaults: build 100 3)
# Each round times both ways, alternating; the table shows the median round. Relies on bash,
# date +%s%N and the asst4-headless of BUILD_DIR; writes only under a temporary folder.
set -euo pipefail

build=${1:-build}
count=${2:-100}
rounds=${3:-3}
headless=$(cd "$build" && pwd)/asst4-headless
[ -x "$headless" ] || { echo "no $headless: build the asst4-headless target first" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# The grading script: pick robot1's right lower arm (pixel 109, 206 at 512x512), turn it, check.
grading='key p
click left 109 206
expect picked robot1/right-elbow
drag left 109 206 150 230
expect eye sky
expect mode world-sky
key v
expect eye robot1
expect picked robot1/right-elbow
state pose.json'

now_ns() { date +%s%N; }

# Median of the arguments (numbers).
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

# Runs the scripts of folder $1 one process each; prints the seconds taken.
per_process() {
  local start end name
  start=$(now_ns)
  for script in "$1"/*.txt; do
    name=$(basename "$script" .txt)
    "$headless" --script "$script" --out-dir "$1-processes/$name" >/dev/null 2>&1 || { echo "$script failed" >&2; exit 1; }
  done
  end=$(now_ns)
  rm -rf "$1-processes"
  awk -v ns=$((end - start)) 'BEGIN { printf "%.3f", ns / 1e9 }'
}

# Runs the scripts of folder $1 in one batch; prints the seconds taken.
one_batch() {
  local start end
  start=$(now_ns)
  "$headless" --out-dir "$1-batch" --batch "$1"/*.txt >/dev/null 2>&1 || { echo "the batch of $1 failed" >&2; exit 1; }
  end=$(now_ns)
  rm -rf "$1-batch"
  awk -v ns=$((end - start)) 'BEGIN { printf "%.3f", ns / 1e9 }'
}

mkdir grading screenshot
for i in $(seq -w 1 "$count"); do
  printf '%s\n' "$grading" >"grading/s$i.txt"
  printf '%s\nscreenshot shot.png\n' "$grading" >"screenshot/s$i.txt"
done

echo "$count scripts per workload, $rounds rounds, $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| workload | one process per script: s | scripts/s | one batch: s | scripts/s | batch / processes |"
echo "|---|---:|---:|---:|---:|---:|"
for workload in grading screenshot; do
  processes=() batches=()
  for _ in $(seq "$rounds"); do
    processes+=("$(per_process "$workload")")
    batches+=("$(one_batch "$workload")")
  done
  p=$(median "${processes[@]}")
  b=$(median "${batches[@]}")
  awk -v w="$workload" -v n="$count" -v p="$p" -v b="$b" \
    'BEGIN { printf "| %s | %.2f | %.1f | %.2f | %.1f | %.1fx |\n", w, p, n / p, b, n / b, p / b }'
done
echo
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
