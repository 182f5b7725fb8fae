#!/bin/sh
# asst4-grade's shader cache (--shader-cache, grading/instructor/grading.md): the reference's runs fill it with
# Mesa's compiled shaders; each run of the programs under test gets a copy of its own in its run
# folder and never changes the grader's; and a grade does not depend on what the cache holds: with
# every file of it overwritten by garbage, every check still passes on the reference. With the cache
# empty, each run's Mesa writes into its own copy: the copy is what the run's Mesa uses.
# Usage: shader_cache_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR. Relies on sh, find, cksum.
set -eu
src=$1 ref=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
# shellcheck source=../support/reach.sh
. "$src/tests/support/reach.sh"
[ ! -x "$ref/grading/asst4-sandbox" ] || skip_unless_reachable "$work" "$(sandbox_level "$ref/grading/asst4-sandbox")"
fail() { echo "FAIL: $*" >&2; exit 1; }
checks="--checks $src/grading/checks/public --checks $src/grading/instructor/checks/private"
# shellcheck disable=SC2086
"$ref/grading/asst4-grade" --make-expected $checks --reference "$ref/asst4-headless" --expected "$work/expected" \
  --shader-cache "$work/cache"
[ -f "$work/cache/made-by-asst4-grade" ] || fail "the cache was not made"
made=$(find "$work/cache" -type f ! -name made-by-asst4-grade | wc -l)
[ "$made" -gt 0 ] || fail "the reference's runs left no shader in the cache"

confinement=""
grade() {  # grade NAME: grades the reference's own programs with the cache; fails unless all pass
  status=0
  # shellcheck disable=SC2086
  "$ref/grading/asst4-grade" $checks --headless "$ref/asst4-headless" --probe "$ref/grading/asst4-probe" \
    --expected "$work/expected" --shader-cache "$work/cache" --out "$work/$1" --work "$work/$1-runs" $confinement \
    >"$work/$1.log" 2>&1 || status=$?
  if [ $status -eq 2 ] && [ -z "$confinement" ] && grep -q 'cannot confine' "$work/$1.log"; then
    confinement=--unconfined; grade "$1"; return
  fi
  [ $status -eq 0 ] || fail "$1: exit status $status, not every check passed: $(grep -v '^pass' "$work/$1.log" | head -5)"
}
sums() { find "$work/cache" -type f -exec cksum {} + | sort; }
before=$(sums)
grade with-cache
[ "$(sums)" = "$before" ] || fail "a run changed the grader's cache"
copies=$(find "$work/with-cache-runs" -type d -name mesa-shader-cache | wc -l)
[ "$copies" -gt 0 ] || fail "no run got a copy of the cache"
[ -n "$(find "$work/with-cache-runs" -path '*mesa-shader-cache/*' -type f ! -name made-by-asst4-grade)" ] ||
  fail "the runs' copies hold no shader"

# An empty cache (the marker only): Mesa in each run finds nothing, compiles, and writes what it
# compiled into the run's own copy, which shows that the run's Mesa was pointed at that copy.
made_cache=$work/cache.made; cp -r "$work/cache" "$made_cache"
find "$work/cache" -mindepth 1 ! -name made-by-asst4-grade -exec rm -rf {} +
grade empty-cache
[ -n "$(find "$work/empty-cache-runs" -path '*mesa-shader-cache/*' -type f ! -name made-by-asst4-grade)" ] ||
  fail "with an empty cache no run's Mesa wrote into its copy: MESA_SHADER_CACHE_DIR does not reach the runs"
[ -z "$(find "$work/cache" -mindepth 1 ! -name made-by-asst4-grade)" ] || fail "a run wrote into the grader's cache"
rm -rf "$work/cache"; mv "$made_cache" "$work/cache"

# Garbage in every file of the cache, in the copies too: Mesa compiles what it cannot use.
find "$work/cache" -type f ! -name made-by-asst4-grade | while read -r f; do
  head -c 4096 /dev/urandom > "$f"
done
grade garbage-cache
echo "the cache is made ($made files), copied into each run (${copies} copies) and left unchanged; with garbage in it every check still passes"
