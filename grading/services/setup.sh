#!/bin/sh
# One-time set-up of a grading service's image (Gradescope runs it once as root when the autograder
# zip is uploaded; the PrairieLearn Dockerfile runs it while the image is built): installs the
# packages, copies the grader's tree (asst4/, beside this script) to /opt/asst4-grader, builds the
# grader and the harness there, grades the reference's own task files once (every check must pass,
# else the set-up fails), then locks the instructor's files (the sources with the checks, the
# reference's build, the uploaded copy) to root, so that the uid a submission runs as can read none
# of them. The grade cache (install/cache: the harness, the submission's programs, their run
# folders) stays searchable by others, as the uid confinement needs; asst4-grade locks the expected
# files in it.
# Usage: setup.sh (as root). Running it again rebuilds only what changed.
# Relies on POSIX sh, scripts/install-deps.sh (apt-get), CMake.
set -eu
fail() { echo "setup: $*" >&2; exit 1; }
[ "$(id -u)" = 0 ] || fail "run as root (the grading service does)"
here=$(cd "$(dirname "$0")" && pwd)
install=/opt/asst4-grader
[ -f "$here/asst4/grading/task-files.txt" ] || fail "$here/asst4 is not the grader's tree (make autograder writes it)"

bash "$here/asst4/scripts/install-deps.sh" autograder

umask 022
mkdir -p "$install"
chown 0:0 "$install"
chmod 711 "$install"  # others may pass through to the cache, not list
rm -rf "$install/asst4"
cp -Rp "$here/asst4" "$install/asst4"  # kept time stamps: a second run recompiles only what changed
src=$install/asst4 build=$install/build
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DASST4_HEADLESS=ON -DBUILD_TESTING=OFF -DASST4_BENCH=OFF
targets="asst4-headless asst4-probe asst4-grade"
# grade.sh compiles the submission through asst4-sandbox where the tree has it.
if cmake --build "$build" --target help 2>/dev/null | grep -q 'asst4-sandbox'; then targets="$targets asst4-sandbox"; fi
# The CPUs this container may use: its cgroup's quota, which nproc does not see (scripts/cpus.sh).
cpus=$(sh "$src/scripts/cpus.sh")
echo "setup: building with $cpus CPUs"
# shellcheck disable=SC2086
cmake --build "$build" -j"$cpus" --target $targets

# The reference's own task files: builds the harness once and makes every check's expected files,
# so that a submission's grade rebuilds only its task files. It is the instructor's code: limits only.
reference=$install/reference-submission
rm -rf "$reference"; mkdir -p "$reference"
for f in $(cat "$src/grading/task-files.txt"); do cp "$src/$f" "$reference/$f"; done
status=0
GRADE_OPTIONS="--unconfined" JOBS=$cpus sh "$src/grading/pipeline/grade.sh" "$src" "$build" "$reference" \
  "$install/reference-report" "$install/cache" >"$install/reference-grade.log" 2>&1 || status=$?
if [ $status -ne 0 ]; then
  tail -n 20 "$install/reference-grade.log" >&2
  fail "the reference's own task files do not pass every check (grade.sh exit status $status; log: $install/reference-grade.log)"
fi
echo "setup: the reference passes every check: $(grep -c '^pass ' "$install/reference-grade.log") checks"

# Root's alone: the sources (the reference, the checks), the reference's build, its grade, and the
# uploaded copy of them.
chown -R 0:0 "$install" "$here"
chmod -R go-rwx "$src" "$build" "$reference" "$install/reference-report" "$install/reference-grade.log" "$here"
# What each grade's lock-check.sh must also find closed (besides the tree, the build and the cache).
echo "$here $reference $install/reference-report" > "$install/private-paths"
chmod 600 "$install/private-paths"
echo "setup: the grader is in $install (its sources, checks and reference build root's only)"
