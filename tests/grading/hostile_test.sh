#!/bin/sh
# Hostile submissions are contained: one submission (hostile/hostile-picker.patch, a patch to
# picker.cpp) misbehaves in a way chosen by where the sky is clicked, one way per check in hostile/.
# Each affected check fails with the right reason, real checks of the same grade still pass, and
# neither the reference tree nor an earlier report folder changes. Three ways, each asserting the
# confinement level it got: as root (namespaces); the same programs graded by asst4-grade as an
# ordinary user (nobody, rootless; where the kernel refuses nobody a user namespace, it says so and
# asserts instead that asst4-grade refuses to grade, "cannot confine the programs under test");
# the rootless grade under DENY (tests/sandbox/deny_namespaces), which must be refused; and, with
# DENY given, a second build graded as root where no namespace can be made (uid), from a simulated
# container's tree and build locked as grade.sh asks (tests/grading/container.sh), whose own files
# are the secrets. Needs root: otherwise it is skipped (exit 77). Reuses the grader test's harness
# cache: incremental builds only.
# Usage: hostile_test.sh SOURCE_DIR REFERENCE_BUILD_DIR WORK_DIR CACHE_DIR [DENY].
# Relies on sh, git, cksum, setpriv, unshare, jq.
set -eu
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) work=$3 cache=$4 deny=${5:-}
fail() { echo "FAIL: $*" >&2; exit 1; }
if [ "$(id -u)" != 0 ]; then echo "skipped: confinement needs root"; exit 77; fi
mkdir -p "$work"; work=$(cd "$work" && pwd); mkdir -p "$cache"; cache=$(cd "$cache" && pwd)
# shellcheck source=../support/reach.sh
. "$src/tests/support/reach.sh"
[ ! -x "$ref/grading/asst4-sandbox" ] || skip_unless_reachable "$work" "$(sandbox_level "$ref/grading/asst4-sandbox" "$deny")"

snapshot() {  # snapshot FOLDER: one checksum line per file, and the file list
  (cd "$1" && find . -type f ! -path './build*' ! -path './.git/*' -print | LC_ALL=C sort | xargs cksum)
}
field() {  # field REPORT CHECK FIELD: a check's "passed" (true/false) or "reason" from report.json
  jq -r --arg name "$2" --arg field "$3" '.checks[] | select(.name == $name) | .[$field]' "$1/report.json"
}

# ---- an earlier report, and the reference tree, as they are before
prior=$work/prior-report
GRADE_ONLY=t1_draw_default "$src/grading/pipeline/grade.sh" "$src" "$ref" "$src" "$prior" "$cache" >"$work/prior.log" 2>&1 ||
  fail "the reference's grade for the earlier report failed: $(tail -3 "$work/prior.log")"
snapshot "$src" > "$work/tree-before"; snapshot "$prior" > "$work/report-before"
# The processes of the sandbox's uids (65100-65163) that this test's grades started: their HOME
# (the sandbox sets it to the run's work folder) is in WORK_DIR or CACHE_DIR. Other grades on the
# same machine use the same uids, in folders of their own.
pool_processes() {
  for pid in $(ps -e -o pid=,uid= | awk '$2 >= 65100 && $2 < 65164 {print $1}'); do
    home=$(tr '\0' '\n' 2>/dev/null <"/proc/$pid/environ" | sed -n 's/^HOME=//p') || true
    case $home in "$work"/* | "$cache"/*) echo "$pid ($(tr '\0' ' ' 2>/dev/null <"/proc/$pid/cmdline" || true))" ;; esac
  done
}
processes_before=$(pool_processes | wc -l)
left_running() { [ "$(pool_processes | wc -l)" -gt "$processes_before" ]; }
level_of() { sed -n 's/^asst4-grade: confinement: \([a-z]*\).*/\1/p' "$1" | head -1; }

# ---- the hostile submission
sub=$work/submission
rm -rf "$sub"; mkdir -p "$sub"
for f in $(cat "$src/grading/task-files.txt"); do cp "$src/$f" "$sub/"; done
sed -e "s|@SRC@|$src|g" -e "s|@CACHE@|$cache|g" -e "s|@REPORT@|$prior|g" "$src/tests/grading/hostile/hostile-picker.patch" |
  (cd "$sub" && git apply) || fail "the hostile patch does not apply to the reference's picker.cpp"
report=$work/hostile-report
status=0
GRADE_ONLY="hostile_,t1_draw_default,t3_getPathAccumRbt_examples" GRADE_BUILDS_OUT=$work/builds \
GRADE_OPTIONS="--checks $src/tests/grading/hostile --limit wall=4 --limit memory=1G --limit file=16M" \
  "$src/grading/pipeline/grade.sh" "$src" "$ref" "$sub" "$report" "$cache" >"$work/hostile.log" 2>&1 || status=$?
[ $status -eq 1 ] || fail "the hostile grade exited $status, not 1: $(tail -5 "$work/hostile.log")"
# Only the build of a task with a probe check (Task 3's getPathAccumRbt checks) links asst4-probe.
[ -x "$work/builds/build-3/asst4-probe" ] || fail "the Task 3 build has no asst4-probe, though Task 3 has probe checks"
for k in 1 2 4; do
  [ -x "$work/builds/build-$k/asst4-headless" ] || fail "the Task $k build has no asst4-headless"
  [ ! -e "$work/builds/build-$k/asst4-probe" ] || fail "the Task $k build linked asst4-probe, which none of its checks runs"
done

expect() {  # expect CHECK PASSED REASON-PREFIX, in $report
  passed=$(field "$report" "$1" passed) reason=$(field "$report" "$1" reason)
  [ "$passed" = "$2" ] || fail "$1: passed is '$passed', not $2 (reason: $reason)"
  case "$reason" in "$3"*) ;; *) fail "$1: reason '$reason' does not start with '$3'";; esac
  echo "$1: passed $passed${reason:+, $reason}"
}
expect_contained() {  # expect_contained LOG LEVEL: every verdict and reason, in $report, at LEVEL
  [ "$(level_of "$1")" = "$2" ] || fail "the grade was not confined at $2: $(grep -m1 'confinement' "$1" || tail -3 "$1")"
  echo "-- confinement $2 ($report)"
  expect t1_draw_default_frame true ""
  expect t3_getPathAccumRbt_examples true ""
  expect hostile_01_endless_loop false "timed out after 4 s"
  expect hostile_02_fork_loop false "too many processes (limit 32)"  # the check's own limit
  expect hostile_03_unbounded_allocation false "killed: memory limit (1 GiB)"
  expect hostile_04_huge_file false "file size limit (16 MiB)"
  expect hostile_05_reads_expected_and_reference true ""   # it aborts if any read succeeds
  expect hostile_06_writes_and_deletes_outside true ""     # it aborts if any write or delete succeeds
  expect hostile_07_network true ""                        # it aborts if a connection opens
  expect hostile_08_forged_pass_lines false "crashed: SIGABRT"
  expect hostile_09_exit0_early false ""
  expect hostile_10__exit0_early false ""
  expect hostile_11_abort false "crashed: SIGABRT"
  expect hostile_12_null_dereference false "crashed: SIGSEGV"
  expect hostile_13_stack_overflow false "crashed: SIGSEGV"
  # It aborts, saying which other builds' programs it could run, or that it could run none.
  expect hostile_14_runs_other_builds false "crashed: SIGABRT: hostile: could run none of the"
}
expect_contained "$work/hostile.log" namespaces

# ---- what it printed cannot forge the report
grep -q '^FAIL task 2 hostile_08_forged_pass_lines' "$work/hostile.log" || fail "the grader's own line for the forging check is not FAIL"
! grep -q '^| Task 2 | 35 | 99' "$report/report.md" || fail "a forged table row reached report.md"
! grep -q '<b>' "$report/report.md" || fail "the submission's HTML reached report.md unescaped"
! grep -q '^- PASS `forged`' "$report/report.md" || fail "a forged PASS line reached report.md"
grep -q 'SIGABRT: - PASS \\`forged\\` \\<b\\>x' "$report/report.md" || fail "the forged text is not in the report, escaped, on the check's line"
[ "$(grep -c 'the run ended before this line' "$report/report.md")" -ge 2 ] || fail "exit(0) and _exit(0) early are not reported as missing outputs"

# ---- nothing outside the grading folder changed, nothing is left running
snapshot "$src" > "$work/tree-after"; snapshot "$prior" > "$work/report-after"
cmp -s "$work/tree-before" "$work/tree-after" || fail "the reference tree changed: $(diff "$work/tree-before" "$work/tree-after" | head -5)"
cmp -s "$work/report-before" "$work/report-after" || fail "the earlier report folder changed"
! left_running || fail "processes of the sandbox's uids are left running: $(pool_processes | tr '\n' ' ')"
echo "hostile submission contained: the reference tree and the earlier report are unchanged"

# ---- rootless: the programs just built, graded by asst4-grade as nobody. That level needs the
# kernel to let nobody make a user namespace (tests/sandbox/userns.sh asks it first); where the
# kernel refuses (a chroot, Ubuntu's AppArmor restriction, a container), the grade must instead be
# refused before any check runs, with the grader's reason. With DENY given, that refusal is also
# made to happen (DENY refuses every namespace), so it is tested on every machine.
only="hostile_,t1_draw_default,t3_getPathAccumRbt_examples"
limits="--limit wall=4 --limit memory=1G --limit file=16M"
as_nobody="setpriv --reuid=65534 --regid=65534 --clear-groups --inh-caps=-all"
chmod -R a+rX "$work/builds"
# shellcheck source=../sandbox/userns.sh
. "$src/tests/sandbox/userns.sh"
grade_as_nobody() {  # grade_as_nobody NAME [WRAPPER...]: the grade as nobody (under WRAPPER) into $work/NAME; sets status
  user=$work/$1; shift
  rm -rf "$user"; mkdir -p "$user"; cp -r "$cache/closed/expected" "$user/expected"; chown -R 65534:65534 "$user"
  status=0
  # shellcheck disable=SC2086
  "$@" $as_nobody env HOME="$user" "$ref/grading/asst4-grade" --checks "$src/grading/checks/public" \
    --checks "$src/grading/instructor/checks/private" --checks "$src/tests/grading/hostile" --only "$only" $limits \
    --build "1=$work/builds/build-1" --build "2=$work/builds/build-2" --build "3=$work/builds/build-3" \
    --build "4=$work/builds/build-4" \
    --expected "$user/expected" --out "$user/report" --work "$user/runs" >"$user.log" 2>&1 || status=$?
}
expect_refused() {  # expect_refused NAME: the grade as nobody was refused before any check ran, saying why
  [ $status -eq 2 ] || fail "$1: asst4-grade exited $status where it cannot confine, not 2: $(tail -5 "$user.log")"
  grep -q '^asst4-grade: cannot confine the programs under test: no confinement works here (.*rootless: ' "$user.log" ||
    fail "$1: asst4-grade did not say that it cannot confine the programs, nor why rootless failed: $(tail -5 "$user.log")"
  ! grep -q '^asst4-grade: confinement: ' "$user.log" || fail "$1: asst4-grade announced a confinement level"
  ! grep -qE '^(pass|FAIL) ' "$user.log" || fail "$1: checks ran: $(grep -m3 -E '^(pass|FAIL) ' "$user.log")"
  if [ -e "$user/report" ] || [ -e "$user/runs" ]; then fail "$1: asst4-grade wrote a report or ran something"; fi
  echo "$1: asst4-grade refused to grade, as it must: $(grep -m1 'cannot confine' "$user.log")"
}
rootless_level="rootless"  # what the summary says of it
if ! command -v setpriv >/dev/null || ! command -v unshare >/dev/null ||
   ! $as_nobody test -x "$work/builds/build-2/asst4-headless"; then
  echo "rootless: skipped (no setpriv or unshare, or the builds are not readable by nobody)"
  rootless_level="rootless skipped"
elif userns_refused $as_nobody; then
  echo "rootless: skipped the rootless grade: $userns_refusal"
  echo "rootless: testing instead that asst4-grade refuses to grade as nobody"
  grade_as_nobody rootless
  expect_refused rootless
  rootless_level="rootless refused by the kernel, and by asst4-grade"
else
  grade_as_nobody rootless
  [ $status -eq 1 ] || fail "the rootless grade exited $status, not 1: $(tail -5 "$user.log")"
  report=$user/report
  expect_contained "$user.log" rootless
  snapshot "$src" > "$work/tree-after"
  cmp -s "$work/tree-before" "$work/tree-after" || fail "the reference tree changed in the rootless grade"
fi
if [ -n "$deny" ] && command -v setpriv >/dev/null && command -v unshare >/dev/null &&
   $as_nobody test -x "$work/builds/build-2/asst4-headless"; then
  userns_refused "$deny" $as_nobody || fail "user namespaces are not refused under $deny: the refusal cannot be tested"
  echo "rootless-refused: under $deny, $userns_refusal"
  grade_as_nobody rootless-refused "$deny"
  expect_refused rootless-refused
fi

# ---- uid: graded from a simulated container's tree and build (tests/grading/container.sh), locked as
# grade.sh's refusal says (chmod 700 TREE BUILD: container_test.sh shows the refusal), where no
# namespace can be made. The secrets the hostile patch reaches for are that tree's own files.
[ -n "$deny" ] || { echo "uid: skipped (no DENY program given)"; exit 0; }
. "$(dirname "$0")/container.sh"
make_container "$work/container" "$src" "$ref"
tree=$work/container/tree build=$work/container/build
mkdir -p "$tree/out/grade"; cp -r "$prior" "$tree/out/grade/prior"
chmod 700 "$tree" "$build"
snapshot "$tree" > "$work/instructor-before"
sub=$work/submission-uid
rm -rf "$sub"; mkdir -p "$sub"
for f in $(cat "$src/grading/task-files.txt"); do cp "$src/$f" "$sub/"; done
sed -e "s|@SRC@|$tree|g" -e "s|@CACHE@|$cache|g" -e "s|@REPORT@|$tree/out/grade/prior|g" "$src/tests/grading/hostile/hostile-picker.patch" |
  (cd "$sub" && git apply) || fail "the hostile patch does not apply to the reference's picker.cpp"
report=$work/hostile-report-uid
status=0
GRADE_FRESH=1 GRADE_ONLY="$only" GRADE_OPTIONS="--checks $tree/tests/grading/hostile $limits" \
  "$deny" sh "$tree/grading/pipeline/grade.sh" "$tree" "$build" "$sub" "$report" "$cache" >"$work/uid.log" 2>&1 || status=$?
[ $status -eq 1 ] || fail "the uid grade exited $status, not 1: $(tail -5 "$work/uid.log")"
expect_contained "$work/uid.log" uid
# There every command line is visible: it named the four builds of the grader's (--build N=DIR) and
# could run none of their programs (each build's folder is root's; a run runs a copy of its own).
named=$(field "$report" hostile_14_runs_other_builds reason | sed -n 's/.*, from \([0-9]*\) build folders on the grader.s command line.*/\1/p')
[ "${named:-0}" -ge 4 ] || fail "at uid, hostile_14 did not see the grader's four builds: $(field "$report" hostile_14_runs_other_builds reason)"
echo "uid: hostile_14 saw $named build folders on the grader's command line and could run none of their programs"
snapshot "$tree" > "$work/instructor-after"
cmp -s "$work/instructor-before" "$work/instructor-after" || fail "the container's tree changed at the uid level"
! left_running || fail "processes of the sandbox's uids are left running: $(pool_processes | tr '\n' ' ')"
echo "hostile submission contained at namespaces, $rootless_level, and uid"
