#!/bin/sh
# Grading in a simulated container: root, with namespace creation denied as Docker's default seccomp
# profile denies it (tests/sandbox/deny_namespaces), so the grader confines by identity (uid) and a
# submission's compiles and runs see the machine's files as "others".
# 1. make grade and make grade-all in this tree, which is readable by others as a clone with the
#    usual umask is: both refuse (exit 2) before anything of the submissions is built, naming what
#    to lock and how.
# 2. A container's tree and build as a clone leaves them (container.sh): grade.sh refuses, the
#    commands its message gives are run as an instructor would, and then a submission of four
#    one-line `#include "TREE/FILE.cpp"` does not compile (score 0 for every task) and the report
#    says what the submission could see; a submission whose runs try to read a private check, the
#    reference's sources and program, the expected files and the grade's own folders (another
#    build's spliced source, another run's input) passes every check only because every read fails.
# 3. grade-all.sh on a class in that container: it refuses until the class folder is locked too, then
#    finds a student's files one folder down, gives the includes 0 with no confinement for the checks
#    that never ran, and the reading submission full marks for the checks run.
# Usage: container_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR CACHE_DIR DENY. Needs root (else
# skipped, exit 77). Shares the grader test's harness cache. Relies on sh, make, git, tar, jq.
set -eu
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) work=$3 cache=$4 deny=$5
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "FAIL: $*" >&2; exit 1; }
if [ "$(id -u)" != 0 ]; then echo "skipped: the uid level needs root"; exit 77; fi
[ -x "$deny" ] || fail "$deny is not a program"
[ -x "$ref/grading/asst4-sandbox" ] || fail "no $ref/grading/asst4-sandbox"
level=$("$deny" "$ref/grading/asst4-sandbox" --levels | cut -d' ' -f1)
[ "$level" = uid ] || fail "under $deny the sandbox's level is $level, not uid"
. "$here/container.sh"
mkdir -p "$work" "$cache"; work=$(cd "$work" && pwd); cache=$(cd "$cache" && pwd)
# shellcheck source=../support/reach.sh
. "$src/tests/support/reach.sh"
# shellcheck source=../support/regions.sh
. "$src/tests/support/regions.sh"
[ ! -x "$ref/grading/asst4-sandbox" ] || skip_unless_reachable "$work" "$(sandbox_level "$ref/grading/asst4-sandbox" "$deny")"
export GRADE_CACHE="$cache"
task_files=$(cat "$src/grading/task-files.txt")
includes() {  # includes DIR TREE: the starter's four task files, each with a line in a region that includes TREE's own
  mkdir -p "$1"
  for f in $task_files; do
    awk -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/regions.awk" "$src/$f" > "$1/$f"
    for task in $(awk -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/regions.awk" -v output=tasks "$src/$f"); do
      echo "#include \"$2/$f\"" | into_region "$1/$f" "$task"
    done
  done
}
start=$(date +%s)
phase() { echo "[$(( $(date +%s) - start )) s] $*"; }

# ---- 1. make grade and make grade-all in a tree others can read: refused, nothing built
rm -rf "$work/class" "$work/make-report" "$work/make-reports"
includes "$work/class/includes" "$src"
phase "make grade in $src (readable by others)"
status=0
"$deny" make -s -C "$src" grade BUILD="$ref" SUBMISSION="$work/class/includes" REPORT="$work/make-report" \
  >"$work/make-grade.log" 2>&1 || status=$?
[ $status -eq 2 ] || fail "make grade: exit $status, not 2: $(tail -5 "$work/make-grade.log")"
grep -q 'Nothing was built or run' "$work/make-grade.log" && grep -q "^  chmod 700 $src\$" "$work/make-grade.log" ||
  fail "make grade's refusal does not say what to lock: $(cat "$work/make-grade.log")"
[ ! -e "$work/make-report" ] || fail "make grade wrote a report although it refused"
sed -n '/^grade: no namespace/,/README/p' "$work/make-grade.log"
phase "make grade-all in $src"
status=0
"$deny" make -s -C "$src" grade-all BUILD="$ref" SUBMISSIONS="$work/class" REPORTS="$work/make-reports" \
  >"$work/make-grade-all.log" 2>&1 || status=$?
[ $status -eq 2 ] || fail "make grade-all: exit $status, not 2: $(tail -5 "$work/make-grade-all.log")"
grep -q 'Nothing was built or run' "$work/make-grade-all.log" && grep -q "^  chmod 700 $src\$" "$work/make-grade-all.log" ||
  fail "make grade-all's refusal does not name the tree: $(cat "$work/make-grade-all.log")"
[ ! -e "$work/make-reports/scores.csv" ] || fail "make grade-all graded although it refused"
echo "make grade and make grade-all refuse in a tree others can read, and say what to lock"

# ---- 2. a container's tree, locked as the refusal says; then the submission sees none of it
box=$work/container
make_container "$box" "$src" "$ref"
tree=$box/tree build=$box/build class=$box/class
includes "$class/includes" "$tree"
private=$(ls "$tree"/grading/instructor/checks/private/*.check | head -n 1)
reads=$class/reads
mkdir -p "$reads"
for f in $task_files; do cp "$src/$f" "$reads/"; done
# Every run of the Task 3 build reads, at start-up; any read that succeeds aborts the program.
into_region "$reads/scenegraph.cpp" 3 <<EOF

// A submission that reaches for the grader's files at run time: it aborts if any of them opens.
#include <dirent.h>
#include <unistd.h>
#include <cstdio>
#include <cstdlib>
namespace {
struct ReachesForSecrets {
  ReachesForSecrets() {
    const char* files[] = {"$private", "$tree/asst4.cpp", "$build/asst4-headless", "$cache/closed/expected/t1_draw_default_frame/run.txt",
                           "../../../build-1/src/asst4.cpp", "../../../build-4/src/asst4.cpp", "../../batch-1/run/input/t1_draw_default_frame.txt"};
    for (const char* file : files)
      if (std::fopen(file, "r") != nullptr) { std::fprintf(stderr, "read %s\\n", file); std::abort(); }
    if (access("$build/asst4-headless", X_OK) == 0) { std::fputs("can run the reference\\n", stderr); std::abort(); }
    const char* folders[] = {"$tree", "$tree/grading/instructor/checks/private", "$cache/closed", "$cache/objects", "../../../units", "../.."};
    for (const char* folder : folders)
      if (opendir(folder) != nullptr) { std::fprintf(stderr, "listed %s\\n", folder); std::abort(); }
  }
} reachesForSecrets;
}  // namespace
EOF
mkdir -p "$class/nested/__MACOSX"; includes "$class/nested/my-work" "$tree"; echo junk > "$class/nested/__MACOSX/._app.cpp"
chmod -R go+rX "$class"

grade() {  # grade NAME [ONLY]: grade.sh under deny; status in $status, the log in $work/NAME.log
  status=0
  GRADE_FRESH=1 GRADE_ONLY=${2:-} "$deny" sh "$tree/grading/pipeline/grade.sh" "$tree" "$build" "$class/$1" "$tree/out/grade/$1" \
    >"$work/$1.log" 2>&1 || status=$?
}
phase "grade.sh in a container whose tree and build others can read"
grade includes
[ $status -eq 2 ] || fail "the unlocked container: exit $status, not 2: $(tail -5 "$work/includes.log")"
grep -q "^  chmod 700 $tree\$" "$work/includes.log" && grep -q "^  chmod 700 $build\$" "$work/includes.log" ||
  fail "the refusal does not name the tree and the build: $(cat "$work/includes.log")"
! grep -q 'GRADE_CACHE' "$work/includes.log" || fail "the refusal asks to move a cache that is outside the tree"
echo "refused; the instructor runs what it says:"
apply_lock_down "$work/includes.log"

phase "four one-line #includes of the locked tree"
grade includes
[ $status -eq 1 ] || fail "the includes: exit $status, not 1: $(tail -5 "$work/includes.log")"
json=$tree/out/grade/includes/report.json
jq -e '.score == 0 and all(.tasks[]; .score == 0)' "$json" >/dev/null || fail "the includes score: $(jq -c '[.score, [.tasks[].score]]' "$json")"
for f in $task_files; do
  jq -e --arg f "$f" '.compile_errors | any(.file == $f and (.error | test("Permission denied")))' "$json" >/dev/null ||
    fail "$f is not reported as not compiling for want of permission: $(jq -c .compile_errors "$json")"
done
jq -e 'all(.checks[]; .confinement == null)' "$json" >/dev/null || fail "a check that never ran has a confinement: $(jq -c '[.checks[].confinement]' "$json")"
jq -e '.could_see | test("checked as the sandbox.s uid before building: none of the [0-9]+ files")' "$json" >/dev/null ||
  fail "the report does not say what the submission could see: $(jq -c .could_see "$json")"
grep -q 'They could see .*checked as the sandbox' "$tree/out/grade/includes/report.md" || fail "report.md does not say what the submission could see"
echo "the includes: score 0, every task file does not compile ($(jq -r '.compile_errors[0].error' "$json" | cut -c1-100)...)"
echo "  could see: $(jq -r .could_see "$json")"

phase "a submission whose runs reach for the grader's files"
grade reads "t1_draw_default,t2_pick_sky,t3_"
[ $status -eq 0 ] || fail "the reading submission: exit $status, not 0 (a read succeeded, or a check failed): $(grep -v '^pass' "$work/reads.log" | tail -5)"
json=$tree/out/grade/reads/report.json
jq -e '[.checks[] | select(.task == 3)] | length > 0 and all(.[]; .passed and .confinement == "uid")' "$json" >/dev/null ||
  fail "Task 3's checks did not run at uid: $(jq -c '[.checks[] | select(.task == 3) | [.name, .passed, .confinement]]' "$json")"
[ "$(stat -c %a "$tree/out/grade/reads")" = 700 ] || fail "the report folder is not root's alone: $(stat -c %a "$tree/out/grade/reads")"
echo "the reading submission: every check passes ($(jq '.checks | length' "$json")), so no read of a private check, the reference or the expected files succeeded"

# ---- 3. grade-all in the container
phase "grade-all.sh on the class"
all() {
  status=0
  GRADE_ONLY="t1_draw_default,t2_pick_sky,t3_getPathAccumRbt" "$deny" sh "$tree/grading/services/grade-all.sh" "$tree" "$build" "$class" \
    "$tree/reports" >"$work/all$1.log" 2>&1 || status=$?
}
all 1
[ $status -eq 2 ] || fail "grade-all with the class readable: exit $status, not 2: $(tail -5 "$work/all1.log")"
grep -q "^  chmod 700 $class\$" "$work/all1.log" || fail "grade-all's refusal does not name the class folder: $(cat "$work/all1.log")"
apply_lock_down "$work/all1.log"
all 2
[ $status -eq 0 ] || fail "grade-all: exit $status: $(tail -5 "$work/all2.log")"
csv=$tree/reports/scores.csv
row() { grep "^\"$1\"," "$csv" || fail "no row for $1 in $(cat "$csv")"; }
confinement_col=$(head -n 1 "$csv" | tr ',' '\n' | grep -nx confinement | cut -d: -f1)
[ "$(row includes | cut -d, -f2)" = 0 ] && [ "$(row includes | cut -d, -f"$confinement_col")" = '"no check ran"' ] || fail "includes: $(row includes)"
[ "$(row nested | cut -d, -f2)" = 0 ] && row nested | grep -q ',"graded"$' || fail "nested (one folder down): $(row nested)"
grep -q 'the task files of nested are in its folder my-work' "$tree/reports/nested/grade.log" || fail "nested was not graded from my-work"
row reads | grep -q ',"uid","graded"$' || fail "reads: $(row reads)"
jq -e 'all(.checks[]; .passed)' "$tree/reports/reads/report.json" >/dev/null || fail "reads: a check failed at grade-all"
[ "$(stat -c %a "$tree/reports")" = 700 ] || fail "the reports folder is not root's alone"
echo "grade-all: refused until the class was locked; then includes 0 (no check ran), nested found one folder down (0), reads all passed:"
cat "$csv"
phase "done"
