#!/bin/sh
# Grades one submission (a folder with the student's copies of the task files, grading/task-files.txt).
# For each task N it builds the programs once with the submission's code in Task N's regions and the
# reference's code in every other task's regions (grading/pipeline/splice.awk), so that each task's checks
# judge that task alone; asst4-grade then runs each task's checks on its own build.
# - The harness is the STARTER tree (the given code plus the starter's regions), configured and built
#   once per version of the project's sources under CACHE_DIR/harness-STAMP, under a lock.
# - The submission's files are compiled and linked confined (build/grading/asst4-sandbox): they see
#   the system folders, their own sources and the starter harness, read-only; never the reference's
#   sources, the checks or the expected files. Limits: 60 s, 1 GiB and 64 MiB of output a step.
# - Only the files that hold Task N's regions differ from the reference's objects, which are
#   compiled once, outside the sandbox. Objects and programs are kept by content hash
#   (CACHE_DIR/objects, CACHE_DIR/links): an unchanged file is not compiled again.
# - Each grade works in a folder of its own (CACHE_DIR/grades/XXXXXX), so grades can run at once.
# - At the uid level (no namespaces, as in a Docker container) nothing of the submission is built or
#   run until grading/pipeline/lock-check.sh has shown, as the sandbox's uid, that it can read none of the
#   grader's files (the reference's sources and build, the checks, the expected files, the reports);
#   otherwise the grade stops with exit 2 and says what to lock and how. What the steps must reach
#   (the starter harness, the grade's own folders) stays in the cache; the rest of it is root's.
# Usage: grading/pipeline/grade.sh SOURCE_DIR REFERENCE_BUILD_DIR SUBMISSION_DIR REPORT_DIR [CACHE_DIR]
# CACHE_DIR defaults to GRADE_CACHE, else REFERENCE_BUILD_DIR/grade-cache. GRADE_PRIVATE: more paths
# the uid level must find locked (grade-all.sh: the class's submissions and reports).
# JOBS (default 2): how many compiles, links and builds' checks run at once, and the harness's
# build jobs; GRADE_JOBS, if set, overrides it for the submission's steps (grade-all.sh sets 1).
# GRADE_OPTIONS (e.g. "--limit memory=1G --limit wall=20", or --unconfined) go to asst4-grade;
# with --unconfined the build is not confined either. GRADE_BUILDS_OUT: below. GRADE_FRESH=1 runs the checks even when the
# same programs were graded before. GRADE_AS_SUBMITTED=1 grades as the student's `make check` does: every
# build is the submission's regions of every task in the starter's files (no reference code anywhere),
# each check's other parts done by the stand-ins alone (the tests compare its verdicts with the grade's). Relies on POSIX sh, awk, git, flock, sha256sum, make.
# Exit status: 0 every check passed, 1 some failed, 2 not a submission (or no reference build), 3 the
# grader failed while grading (asst4-grade; the report holds the checks run before, and the error).
set -eu
# GRADE_CLOCK=FILE: append "STEP SECONDS" lines, the wall time of each step (bench/grade_times.sh).
clock_last=$(date +%s.%N)
clock() {
  [ -n "${GRADE_CLOCK:-}" ] || return 0
  now=$(date +%s.%N); echo "$1 $now $clock_last" | awk '{ printf "%s %.3f\n", $1, $2 - $3 }' >> "$GRADE_CLOCK"; clock_last=$now
}
if [ $# -lt 4 ] || [ $# -gt 5 ]; then
  echo "usage: $0 SOURCE_DIR REFERENCE_BUILD_DIR SUBMISSION_DIR REPORT_DIR [CACHE_DIR]" >&2; exit 2
fi
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) submission=$3 report=$4
cache=${5:-${GRADE_CACHE:-$ref/grade-cache}}
task_files=$(cat "$src/grading/task-files.txt")

# ---- is it a submission?
if [ ! -d "$submission" ]; then echo "grade: $submission is not a folder" >&2; exit 2; fi
# A task file that is a symbolic link is not used (it could point at the reference's own file).
found=0 links=""
for f in $task_files; do
  if [ -L "$submission/$f" ]; then links="$links $f"
  elif [ -f "$submission/$f" ]; then found=1
  fi
done
if [ $found -eq 0 ]; then
  echo "grade: $submission is not a submission: it holds none of the task files ($(echo $task_files))${links:+ (symbolic links are not used:$links)}" >&2
  exit 2
fi
submission=$(cd "$submission" && pwd)
command -v make >/dev/null 2>&1 ||
  { echo "grade: make is missing: it runs the builds' steps (install it: scripts/install-deps.sh headless, or apt-get install make)" >&2; exit 2; }
for program in "$ref/asst4-headless" "$ref/grading/asst4-grade"; do
  [ -x "$program" ] || { echo "grade: $program is missing: build the reference first (make grade and make grade-all do)" >&2; exit 2; }
done
sandbox=$ref/grading/asst4-sandbox confinement=auto
case " ${GRADE_OPTIONS:-} " in *" --unconfined "*) confinement=none;; esac
if [ ! -x "$sandbox" ]; then
  if [ $confinement != none ]; then
    echo "grade: $sandbox is missing: build it (make grade and make grade-all do), or grade unconfined (GRADE_OPTIONS=--unconfined)" >&2
    exit 2
  fi
  sandbox=$src/grading/pipeline/sandbox-standin.sh  # --unconfined: limits only, no confinement
fi
# The level every step runs at, found once (asst4-sandbox --levels): namespaces, rootless or uid.
if [ $confinement = auto ]; then
  levels=$("$sandbox" --levels)
  confinement=${levels%% *}
  if [ "$confinement" = none ]; then
    echo "grade: cannot confine the submission's builds and runs here: $levels. Grade on Linux with bubblewrap" \
         "installed (scripts/install-deps.sh headless), or unconfined (GRADE_OPTIONS=--unconfined: only for code you trust)" >&2
    exit 2
  fi
fi
clock levels
mkdir -p "$cache/grades" "$cache/objects" "$cache/links" "$cache/results"
cache=$(cd "$cache" && pwd)
# At the uid level the confined child sees the cache as "others": it may pass through to its own
# folders, never list them, and never enter the kept objects, programs and results.
chmod 711 "$cache" "$cache/grades"; chmod 700 "$cache/objects" "$cache/links" "$cache/results"
# The expected files lie in a folder of root's alone, so that at the uid level the child cannot even
# tell that they exist (an older cache's CACHE/expected goes).
mkdir -p "$cache/closed"; chmod 700 "$cache/closed"; expected=$cache/closed/expected
[ ! -d "$cache/expected" ] || rm -rf "$cache/expected"

# ---- the uid level: the submission's steps see this machine's files as "others". The report folder's
# earlier grade (its pictures hold expected frames) is the grader's own: locked here. Everything else
# of the grader's must be locked already, or nothing is built (grading/pipeline/lock-check.sh); checked before
# the harness is built, so that a fresh clone is told at once. What grade.sh itself makes in the cache
# that the steps must not see (expected files, the reference's objects, kept objects, programs and
# results) is root's alone from the start.
could_see=""
if [ "$confinement" = uid ]; then
  [ ! -e "$report" ] || chmod -R o-rwx "$report"
  extra=""
  # shellcheck disable=SC2086
  set -- ${GRADE_OPTIONS:-}
  while [ $# -gt 1 ]; do [ "$1" = --checks ] && extra="$extra $2"; shift; done
  status=0
  # shellcheck disable=SC2086
  mine=""; [ ! -e "$report" ] || mine=$report
  checked=$(sh "$src/grading/pipeline/lock-check.sh" "$sandbox" uid "$src" "$ref" "$cache" $extra $mine ${GRADE_PRIVATE:-}) || status=$?
  [ $status -eq 0 ] || exit $status
  could_see="the machine's files that every user may read (system folders, their own build and run folders), as a uid of their own; $checked"
fi

# ---- the pristine harness: the starter tree, configured and built once per version of the sources
# What the harness is built from (grading/audiences.txt): not the tests, checks or documents. Listed
# once: files-for.sh's failure (no git, not a checkout) stops the grade here, with its message.
harness_list=$(sh "$src/grading/pipeline/files-for.sh" "$src" harness) || exit 2
harness_files() { printf '%s\n' "$harness_list"; }
# The stamp leaves out the grader's own sources (the harness builds only the programs under test)
# and takes in markers.awk and regions.awk, which make the harness's task files. HARNESS_FORMAT changes when
# build_harness makes the harness differently.
HARNESS_FORMAT=5
stamp=$( (echo "$HARNESS_FORMAT"; cd "$src" && { harness_files | grep -Ev '^grading/(grader|sandbox)/'; echo grading/pipeline/markers.awk; echo grading/pipeline/regions.awk; } |
  tr '\n' '\0' | xargs -0 cksum) | cksum | cut -d" " -f1)
harness=$cache/harness-$stamp
clock stamp

tasks_of() {  # tasks_of FILE...: a line "FILE TASKS" for each, the tasks with regions in it, e.g. "asst4.cpp 1 3 4"
  for f; do echo "$f $(awk -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/regions.awk" -v output=tasks "$f" | sort -u | tr '\n' ' ')"; done
}

system_headers() {  # the <...> includes of the files named on stdin and of the "..." headers they include, first seen first
  awk '
    function visit(file,   line, name, depth) {
      if (file in seen) return
      seen[file] = 1
      depth = 0
      while ((getline line < file) > 0) {
        if (line ~ /^[ \t]*#[ \t]*if/) depth++
        else if (line ~ /^[ \t]*#[ \t]*endif/) depth--
        else if (depth == 0 && line ~ /^[ \t]*#[ \t]*include[ \t]*</) {
          name = line; sub(/^[^<]*</, "", name); sub(/>.*/, "", name)
          if (!(name in found)) { found[name] = 1; print name }
        } else if (depth == 0 && line ~ /^[ \t]*#[ \t]*include[ \t]*"/) {
          name = line; sub(/^[^"]*"/, "", name); sub(/".*/, "", name)
          visit(name)
        }
      }
      close(file)
    }
    { visit($0) }'
}

build_harness() {
  rm -rf "$harness"; mkdir -p "$harness/src" "$harness/reference" "$harness/given"
  chmod 700 "$harness/reference" "$harness/given"  # the reference's objects: never the child's
  (cd "$src" && harness_files | tar -cf - -T -) | (cd "$harness/src" && tar -xf -)
  for f in $task_files; do awk -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/regions.awk" "$src/$f" > "$harness/src/$f"; done
  cmake -S "$harness/src" -B "$harness/build" -DCMAKE_BUILD_TYPE=Release -DASST4_HEADLESS=ON \
    -DBUILD_TESTING=OFF -DASST4_BENCH=OFF >"$harness/configure.log"
  cmake --build "$harness/build" -j"${JOBS:-2}" --target asst4-headless asst4-probe >"$harness/build.log"
  # The task files' library, its compile line, and the two programs' link lines with the task
  # files' library as @CORE@ and the program as @OUT@ (every other path made absolute).
  first=$(set -- $task_files; echo "$1")
  object=$(cd "$harness/build" && find . -name "$first.o" -path '*CMakeFiles/*' | head -1)
  target_dir=$(dirname "$object"); target=$(basename "$target_dir" .dir)
  flags=$target_dir/flags.make
  # The sandbox's /etc holds no alternatives links: the compiler by its real path.
  compiler=$(readlink -f "$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$harness/build/CMakeCache.txt")")
  echo "$compiler $(sed -n 's/^CXX_\(DEFINES\|INCLUDES\|FLAGS\) = //p' "$harness/build/$flags" | tr '\n' ' ') -pipe" \
    > "$harness/compile.txt"
  # The system headers the task files include (directly or through the given headers, in the order
  # they are first included), precompiled once with the same line: each compile of a task file then
  # starts with them read (-include), not parsed. If they do not precompile, there is no such header.
  mkdir -p "$harness/pch"
  (cd "$harness/src" && printf '%s\n' $task_files | system_headers) | sed 's/.*/#include <&>/' > "$harness/pch/asst4-pch.h"
  if $(cat "$harness/compile.txt") -x c++-header -o "$harness/pch/asst4-pch.h.gch" "$harness/pch/asst4-pch.h" \
       >"$harness/pch.log" 2>&1; then
    echo "$(cat "$harness/compile.txt") -include $harness/pch/asst4-pch.h" > "$harness/compile.txt"
  fi
  for program in asst4-headless asst4-probe; do
    link=$(find "$harness/build" -path "*/$program.dir/link.txt" | head -1)
    dir=$(cd "$(dirname "$link")/../.." && pwd)
    tr -d '"' < "$link" | tr ' ' '\n' | awk -v dir="$dir" -v lib="lib$target.a" -v compiler="$compiler" '
      NR == 1 { printf "%s", compiler; next }
      out { printf " @OUT@"; out = 0; next }
      $0 == "-o" { printf " -o"; out = 1; next }
      $0 == "" { next }
      { n = split($0, p, "/") }
      p[n] == lib { printf " @CORE@"; next }
      /^[-\/]/ { printf " %s", $0; next }
      { printf " %s/%s", dir, $0 }
      END { print "" }' > "$harness/link-$program.txt"
  done
  # The lines of the reference's regions that neither the starter's text nor the code outside the
  # regions has (blanks removed, 16 characters or more): a compiler message that quotes one of them
  # (a macro of the submission's that stringizes across another task's region) is withheld
  # (build-step.sh). Root's alone, like the reference's objects.
  for f in $task_files; do
    awk -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/regions.awk" -v output=labels "$src/$f" |
      awk -F '\t' '{ line = substr($0, length($1) + 2); gsub(/[ \t]/, "", line) }
                  $1 ~ /^reference / { if (length(line) >= 16) reference[line] = 1; next }
                  { known[line] = 1 }
                  END { for (l in reference) if (!(l in known)) print l }'
  done | sort -u > "$harness/given/reference-lines.txt"
  # The grader's own code, which no task needs: every library of the harness but the task files'
  # one, and the oracles (with the stand-ins), the node-path helpers, the crowd and the ID pass's
  # internals in that one. The stand-ins that given code calls stay callable (allowed-FILE.txt, below):
  # each refuses to answer unless the runner stood its part in (app/oracle/standin.h).
  # A submitted object may not call any of it (build-step.sh checks each compile's undefined
  # symbols): "SYMBOL<TAB>SOURCE" lines, strong definitions only (an inline function of a shared
  # header is defined weakly in every object that uses it). allowed-FILE.txt: what the starter's
  # and the reference's FILE call themselves (their given code's needs), which stays allowed.
  {
    for lib in "$harness"/build/lib*.a "$harness"/build/*/lib*.a; do
      [ -f "$lib" ] && [ "$lib" != "$harness/build/lib$target.a" ] || continue
      nm -g --defined-only -A "$lib" 2>/dev/null
    done
    for member in crowd.cpp.o paths.cpp.o pathproduct.cpp.o raypick.cpp.o standin.cpp.o standindraw.cpp.o idpass.cpp.o pickcull.cpp.o; do
      nm -g --defined-only -A "$harness/build/lib$target.a" 2>/dev/null | grep ":$member:"
    done
  } | awk '$(NF-1) ~ /^[TDBR]$/ { n = split($1, where, ":"); source = where[n - 1]; sub(/\.o$/, "", source); print $NF "\t" source }' |
    sort -u > "$harness/given/harness-symbols.txt"
  cp "$harness/build/lib$target.a" "$harness/given/libcore.a"
  objects=""
  for f in $task_files; do
    starter_object=$(find "$harness/build" -name "$f.o" -path "*CMakeFiles/$target.dir/*" | head -1)
    # The reference's objects, trusted: compiled here, outside the sandbox, with the harness's line.
    (cd "$src" && $(cat "$harness/compile.txt") -o "$harness/reference/$f.o" -c "$f")
    objects="$objects $harness/reference/$f.o"
    { nm -u "$starter_object"; nm -u "$harness/reference/$f.o"; } | awk '{ print $NF }' | sort -u > "$harness/given/allowed-$f.txt"
  done
  # The fastest linker that links the reference's programs: lld, else gold, else the default (bfd).
  for linker in lld gold ""; do
    for program in asst4-headless asst4-probe; do
      sed -e "s|^\([^ ]*\)|\1${linker:+ -fuse-ld=$linker}|" "$harness/link-$program.txt" > "$harness/link-$program.try"
      # shellcheck disable=SC2046
      sh -c "$(sed -e "s|@OUT@|$harness/try-$program|" -e "s|@CORE@|$objects $harness/given/libcore.a|" \
        "$harness/link-$program.try")" >>"$harness/linker.log" 2>&1 || continue 2
    done
    break
  done
  for program in asst4-headless asst4-probe; do mv "$harness/link-$program.try" "$harness/link-$program.txt"; done
  rm -f "$harness"/try-*
  echo "grade: the builds link with ${linker:-the default linker}" >>"$harness/linker.log"
  echo "$stamp" > "$harness/stamp"
}

# One grade at a time makes the harness and the expected files; the others wait, and say so.
exec 9>"$cache/lock"
if ! flock -n 9; then echo "grade: waiting for another grade to finish setting up $cache"; flock 9; fi
if [ ! -f "$harness/stamp" ]; then
  echo "grade: building the starter harness once in $harness (later grades compile only the task files)"
  build_harness
  # The older versions' harnesses and everything made with them (a grade still using one fails).
  for old in "$cache"/harness-*; do [ "$old" = "$harness" ] || rm -rf "$old"; done
  rm -rf "$expected" "$cache/shader-cache" "$cache/objects" "$cache/links" "$cache/results" "$cache/submissions"
  mkdir -p "$cache/objects" "$cache/links" "$cache/results"; chmod 700 "$cache/objects" "$cache/links" "$cache/results"
fi
private=""; [ -d "$src/grading/instructor/checks/private" ] && private="--checks $src/grading/instructor/checks/private"
[ ! -d "$expected" ] || chmod -R o-rwx "$expected"  # what it adds is closed from the start
# shellcheck disable=SC2086
"$ref/grading/asst4-grade" --make-expected --checks "$src/grading/checks/public" $private \
  --reference "$ref/asst4-headless" --expected "$expected" --shader-cache "$cache/shader-cache"
chmod -R o-rwx "$expected"  # the reference's frames and states: never the child's
# The seeded mistakes' signatures, which name the mistake a failed check shows (made again when the
# harness, a mistake, a check or the rubric changes; root's alone like the expected files).
signatures=""
if [ -d "$src/grading/instructor/mistakes" ]; then
  signatures=$cache/closed/signatures
  # shellcheck disable=SC2086
  sh "$src/grading/pipeline/signatures.sh" "$src" "$ref" "$harness" "$signatures" "$expected" \
    --checks "$src/grading/checks/public" $private 2>"$cache/closed/signatures.log" ||
    { cat "$cache/closed/signatures.log" >&2; exit 3; }
fi
flock -u 9
clock expected

# The folders of the checks this grade runs: the public ones, the private ones (unless public only),
# and those of GRADE_OPTIONS' --checks DIR.
check_dirs() {
  echo "$src/grading/checks/public"; [ -z "$private" ] || echo "$src/grading/instructor/checks/private"
  # shellcheck disable=SC2086
  set -- ${GRADE_OPTIONS:-}
  while [ $# -gt 1 ]; do [ "$1" = --checks ] && echo "$2"; shift; done
}
checks_text() { cat "$src/grading/checks/rubric.txt"; check_dirs | while read -r d; do cat "$d"/*.check; done; }
# The tasks that have a probe check (a "# probe:" header): only their builds link asst4-probe. The
# headers are read as asst4-grade reads them (checkfile.cpp): the words "#", "KEY:", VALUE.
probe_tasks=$(check_dirs | while read -r d; do
  awk 'function flush() { if (probe && task != "") print task; task = ""; probe = 0 }
       FNR == 1 { flush() }
       $1 == "#" && $2 == "task:" { task = $3 }
       $1 == "#" && $2 == "probe:" { probe = 1 }
       END { flush() }' "$d"/*.check; done | sort -u | tr '\n' ' ')
digest() { sha256sum | cut -c1-32; }
# What the verdicts depend on besides the builds: the grader, the reference, the checks, the options
# and the level. Hashed once, for both keys below.
grader_key=$( (cat "$ref/grading/asst4-grade" "$ref/asst4-headless"; checks_text; cat "$signatures/key" 2>/dev/null || true
               echo "${GRADE_OPTIONS:-}|${GRADE_ONLY:-}|${GRADE_AS_SUBMITTED:-}|$confinement|$could_see") | digest)

# ---- a submission graded before (the same task files, with the same harness, pipeline and grader_key) gets
# its kept report at once, without splicing, hashing or linking its builds again (CACHE/submissions:
# the key of its kept result).
kept_report() {  # kept_report DIR: the kept report in DIR (CACHE/results/KEY) becomes this grade's; exits
  rm -rf "$report.new.$$"; mkdir -p "$(dirname "$report")"; cp -r "$1/report" "$report.new.$$"
  rm -rf "$report"; mv "$report.new.$$" "$report"
  sed "s|@REPORT@|$report|g" "$1/log"
  clock kept-report
  exit "$(cat "$1/status")"
}
submission_key=$( (echo "$stamp $grader_key"
                   cat "$src/grading/pipeline/grade.sh" "$src/grading/pipeline/build-step.sh" "$src/grading/pipeline/splice.awk"
                   cd "$submission"
                   for f in $task_files; do
                     if [ -L "$f" ]; then echo "$f link"; elif [ -f "$f" ]; then echo "$f file"; else echo "$f none"; fi
                   done
                   set --; for f in $task_files; do [ -L "$f" ] || [ ! -f "$f" ] || set -- "$@" "$f"; done
                   [ $# -eq 0 ] || sha256sum -- "$@") | digest)
mkdir -p "$cache/submissions"; chmod 700 "$cache/submissions"
if [ -z "${GRADE_FRESH:-}" ] && [ -z "${GRADE_BUILDS_OUT:-}" ] && [ -f "$cache/submissions/$submission_key" ]; then
  kept=$cache/results/$(cat "$cache/submissions/$submission_key")
  [ ! -f "$kept/status" ] || kept_report "$kept"
fi


grade=$(mktemp -d "$cache/grades/XXXXXX")
chmod 711 "$grade"
trap 'rm -rf "$grade"; clock cleanup' EXIT
trap 'exit 130' INT TERM
compile=$(cat "$harness/compile.txt")
mkdir -m 711 "$grade/units"  # each step's folder: its uid's alone while it runs, root's after
# The task files whose submitted code the app's checks do not run (build-step.sh's link): the
# accumulator of scenegraph.cpp is judged by the probe checks alone, so that a mistake in it costs the
# rubric's accumulator part and not the view's and the manipulation's as well.
probe_only="scenegraph.cpp"; [ -z "${GRADE_AS_SUBMITTED:-}" ] || probe_only=""
export STEP_SANDBOX="$sandbox" STEP_CONFINEMENT=$confinement STEP_HARNESS="$harness" STEP_CACHE="$cache" \
  STEP_GRADE="$grade" STEP_STAMP=$stamp STEP_PROBE_TASKS="$probe_tasks" STEP_PROBE_ONLY="$probe_only"

# ---- the builds: for task N, each file with Task N's regions is the starter's file with the
# submission's code in Task N's regions (splice.awk, its #line lines keeping the submission's line
# numbers); every other file is the reference's object. So no file compiled from submitted code holds
# any of the reference's: the other tasks' regions are the starter's stubs, and in every check the
# harness's stand-ins do their work (app/oracle/standin.h, the rubric's STAND-INS). What the submission changed outside its regions is not compiled: the report
# says where it was (given-diff.sh). A file whose TASK markers do not match the starter's gets the
# starter's code in its regions, and the report says so: no region of it could be read.
units=$grade/units.txt; : > "$units"
top_notes=$grade/notes.txt; : > "$top_notes"
for f in $links; do echo "$f is a symbolic link: it was not used, and the starter's $f was graded in its place" >> "$top_notes"; done
# Each file's tasks, found once ("asst4.cpp 1 3 4" lines), and what each unit's hash starts with: the compile line.
file_tasks=$(cd "$src" && tasks_of $task_files)
# The submitted lines outside the regions that differ from the starter's, for a file whose regions
# all match the starter's (else the note below says that no region of it could be read).
for f in $task_files; do
  [ -f "$submission/$f" ] && [ ! -L "$submission/$f" ] || continue
  tasks=""
  while read -r name list; do [ "$name" != "$f" ] || tasks=$list; done <<TASKS
$file_tasks
TASKS
  awk -v tasks="$tasks" -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/splice.awk" "$submission/$f" "$harness/src/$f" \
    >/dev/null 2>&1 || continue
  sh "$src/grading/pipeline/given-diff.sh" "$src/grading/pipeline" "$harness/src/$f" "$submission/$f" "$f" >> "$top_notes" 2>/dev/null || true
done
printf '%s\n' "$compile" > "$grade/compile.txt"
# src/ holds the submission's regions in the starter's files: root's alone.
mkdir -p -m 700 "$grade/build-1/src" "$grade/build-2/src" "$grade/build-3/src" "$grade/build-4/src"
for k in 1 2 3 4; do
  b=$grade/build-$k; : > "$b/not-built.txt"; : > "$b/units.txt"
  mine="" notes=""
  for f in $task_files; do
    tasks=""
    while read -r name list; do [ "$name" != "$f" ] || tasks=$list; done <<TASKS
$file_tasks
TASKS
    chosen=$k into=$harness/src/$f
    if [ -n "${GRADE_AS_SUBMITTED:-}" ]; then chosen=$tasks
    else case " $tasks " in *" $k "*) ;; *) echo "$f reference" >> "$b/units.txt"; continue;; esac
    fi
    mine="$mine $f"
    input=$submission/$f
    [ -f "$input" ] && [ ! -L "$input" ] || input=$harness/src/$f  # a missing file is the starter's
    if ! awk -v tasks="$chosen" -v lines=from -v fromname="$f" -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/splice.awk" "$input" "$into" \
         > "$b/src/$f" 2>"$b/splice.log"; then
      cp "$harness/src/$f" "$b/src/$f"
      why=$(head -1 "$b/splice.log" | sed "s|$src/||g; s|$submission/||g; s|$harness/src/||g; s|^[^:]*/\([^/:]*\):|\1:|")
      notes="$notes; $f's Task $k regions could not be read, so this build has the starter's code in them"
      # Said once, at the top of the report.
      if ! grep -q "^$f's TASK markers " "$top_notes"; then
        echo "$f's TASK markers do not match the starter's ($why), so its task regions could not be read: the grade compiled the starter's code in their place, and $f earned nothing for Task$(echo " $tasks" | sed 's/ *$//; s/ \([1-4]\)/ \1,/g; s/,$//'). Put the markers back as the starter has them (// TASK N BEGIN: ..., // TASK N END) and submit again." >> "$top_notes"
      fi
    fi
    h=$(cat "$grade/compile.txt" "$b/src/$f" | sha256sum)
    h=${h%"${h#????????????????????????????????}"}  # its first 32 characters (as digest)
    echo "$f $h" >> "$b/units.txt"
    echo "$h $f $b/src/$f" >> "$units"
  done
  headless_note=""
  for f in $probe_only; do case " $mine " in *" $f "*) headless_note="$headless_note; its asst4-headless runs the reference's $f (judged by the probe checks)";; esac; done
  if [ -n "${GRADE_AS_SUBMITTED:-}" ]; then
    echo "the submission as make check builds it: its code in every region, the starter's given code (the stand-ins do the other parts' work)$notes" > "$b/about.txt"
  else
    echo "the Task $k build: the submission's code in Task $k's regions (${mine# }), the starter's code around them, the reference's other files$headless_note$notes" \
      > "$b/about.txt"
  fi
done
clock splice

# Compile what is not kept yet and link the four builds (build-step.sh), JOBS steps at once, by a
# make file of this grade's steps: the largest source first, and each build's link as soon as its
# own objects are there (while the others still compile). The make file names each step by the
# object's hash or the build's number; the paths are only in its recipes, with "$" doubled.
jobs=${GRADE_JOBS:-${JOBS:-2}}
step="sh $src/grading/pipeline/build-step.sh"
{
  echo ".PHONY: all"
  compiles=$(sort -u -k1,1 "$units" | while read -r h f source; do
    [ -f "$cache/objects/$h.o" ] || [ -f "$cache/objects/$h.error" ] || echo "$(wc -c < "$source") $h $f $source"
  done | sort -rn | cut -d' ' -f2-)
  printf 'all:'; printf '%s\n' "$compiles" | while read -r h f source; do [ -z "$h" ] || printf ' compile-%s' "$h"; done
  echo " link-1 link-2 link-3 link-4"
  printf '%s\n' "$compiles" | while read -r h f source; do
    [ -n "$h" ] || continue
    printf 'compile-%s:\n\t%s\n' "$h" "$(printf '%s compile %s %s %s' "$step" "$h" "$f" "$source" | sed 's/\$/$$/g')"
  done
  for k in 1 2 3 4; do
    printf 'link-%s:' "$k"
    while read -r f h; do
      case "
$compiles" in *"
$h "*) printf ' compile-%s' "$h";; esac
    done < "$grade/build-$k/units.txt"
    printf '\n\t%s\n' "$(printf '%s link %s' "$step" "$k" | sed 's/\$/$$/g')"
  done
} > "$grade/steps.mk"
# A make of its own: not a part of any make that runs this script (its job slots and flags).
env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL -u MAKEFILES make -s -r -R --no-print-directory -f "$grade/steps.mk" -j"$jobs" all ||
  { echo "grade: the grader itself failed while building the submission (the lines above say which step; a" \
         "submission that does not compile or link is reported, not this): fix the grading machine (disk space, the cache) and grade again" >&2; exit 3; }
clock builds

# GRADE_BUILDS_OUT=DIR keeps a copy of the four builds (DIR/build-N), e.g. to run asst4-grade on them.
if [ -n "${GRADE_BUILDS_OUT:-}" ]; then
  mkdir -p "$GRADE_BUILDS_OUT"
  for k in 1 2 3 4; do rm -rf "$GRADE_BUILDS_OUT/build-$k"; cp -r "$grade/build-$k" "$GRADE_BUILDS_OUT/"; done
fi

# ---- the same programs graded by the same grader with the same checks give the same grade: a kept
# one (CACHE/results) is reused, unless GRADE_FRESH is set. Grades where a run timed out or the
# sandbox failed are not kept.
key=$( (echo "$grader_key"; cat "$top_notes"
        for k in 1 2 3 4; do cat "$grade/build-$k/units.txt" "$grade/build-$k/not-built.txt" "$grade/build-$k/about.txt"
          [ ! -f "$grade/build-$k/not-built-probe.txt" ] || cat "$grade/build-$k/not-built-probe.txt"; done) |
      digest)
kept=$cache/results/$key
clock key
if [ -f "$kept/status" ] && [ -z "${GRADE_FRESH:-}" ]; then
  echo "$key" > "$cache/submissions/$submission_key"
  kept_report "$kept"
fi

mkdir -p "$report"
status=0
set --  # the notes for the top of the report, and what the submission could see
while IFS= read -r note; do set -- "$@" --note "$note"; done < "$top_notes"
[ -z "$could_see" ] || set -- "$@" --could-see "$could_see"
# shellcheck disable=SC2086
"$ref/grading/asst4-grade" --checks "$src/grading/checks/public" $private "$@" \
  --build "1=$grade/build-1" --build "2=$grade/build-2" --build "3=$grade/build-3" --build "4=$grade/build-4" \
  --reference "$ref/asst4-headless" --expected "$expected" --out "$report" --work "$grade/runs" --jobs "$jobs" \
  --shader-cache "$cache/shader-cache" ${signatures:+--signatures "$signatures"} \
  ${GRADE_ONLY:+--only "$GRADE_ONLY"} ${GRADE_OPTIONS:-} > "$grade/grade.log" || status=$?
clock checks
cat "$grade/grade.log"
if [ $status -le 1 ] && [ -f "$report/report.json" ] &&
   ! grep -q '"reason": "\(timed out\|not run: the \|sandbox failed\)' "$report/report.json"; then
  mkdir -p "$kept.$$"; cp -r "$report" "$kept.$$/report"
  sed "s|$report|@REPORT@|g" "$grade/grade.log" > "$kept.$$/log"; echo $status > "$kept.$$/status"
  mv -T "$kept.$$" "$kept" 2>/dev/null || rm -rf "$kept.$$"
  echo "$key" > "$cache/submissions/$submission_key.$$"; mv "$cache/submissions/$submission_key.$$" "$cache/submissions/$submission_key"
fi
clock keep
exit $status
