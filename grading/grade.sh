#!/bin/sh
# Grades one submission (a folder with the student's copies of the task files, grading/task-files.txt).
# For each task N it builds the programs once with the submission's code in Task N's regions and the
# reference's code in every other task's regions (grading/splice.awk), so that each task's checks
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
# Usage: grading/grade.sh SOURCE_DIR REFERENCE_BUILD_DIR SUBMISSION_DIR REPORT_DIR [CACHE_DIR]
# GRADE_OPTIONS (e.g. "--limit memory=1G --limit wall=20", or --unconfined) go to asst4-grade;
# with --unconfined the build is not confined either. GRADE_BUILDS_OUT: below. GRADE_FRESH=1 runs the checks even when the
# same programs were graded before. Relies on POSIX sh, awk, git, flock, sha256sum.
# Exit status: 0 every check passed, 1 some failed, 2 not a submission (or no reference build), 3 the
# grader failed while grading (asst4-grade; the report holds the checks run before, and the error).
set -eu
if [ $# -lt 4 ] || [ $# -gt 5 ]; then
  echo "usage: $0 SOURCE_DIR REFERENCE_BUILD_DIR SUBMISSION_DIR REPORT_DIR [CACHE_DIR]" >&2; exit 2
fi
src=$(cd "$1" && pwd) ref=$(cd "$2" && pwd) submission=$3 report=$4
cache=${5:-$ref/grade-cache}
task_files=$(cat "$src/grading/task-files.txt")

# ---- is it a submission?
if [ ! -d "$submission" ]; then echo "grade: $submission is not a folder" >&2; exit 2; fi
found=0
for f in $task_files; do [ -f "$submission/$f" ] && found=1; done
if [ $found -eq 0 ]; then
  echo "grade: $submission is not a submission: it holds none of the task files ($(echo $task_files))" >&2; exit 2
fi
submission=$(cd "$submission" && pwd)
for program in "$ref/asst4-headless" "$ref/grading/asst4-grade"; do
  [ -x "$program" ] || { echo "grade: $program is missing: build the reference first (make grade does)" >&2; exit 2; }
done
sandbox=$ref/grading/asst4-sandbox confinement=auto
case " ${GRADE_OPTIONS:-} " in *" --unconfined "*) confinement=none;; esac
if [ ! -x "$sandbox" ]; then
  if [ $confinement != none ]; then
    echo "grade: $sandbox is missing: build it (make grader does), or grade unconfined (GRADE_OPTIONS=--unconfined)" >&2
    exit 2
  fi
  sandbox=$src/grading/sandbox-standin.sh  # --unconfined: limits only, no confinement
fi
mkdir -p "$cache/grades" "$cache/objects" "$cache/links" "$cache/results"
cache=$(cd "$cache" && pwd)
# At the uid level the confined child sees the cache as "others": it may pass through to its own
# folders, never list them, and never enter the kept objects, programs and results.
chmod 711 "$cache" "$cache/grades"; chmod 700 "$cache/objects" "$cache/links" "$cache/results"

# ---- the pristine harness: the starter tree, configured and built once per version of the sources
tracked_files() {  # the tree's files: git's list, or the list a packaged tree carries (make autograder)
  if [ -f "$src/.tracked-files" ]; then cat "$src/.tracked-files"; else git -C "$src" ls-files; fi
}
harness_files() {  # what the harness is built from: not the tests, checks, mistakes or documents
  tracked_files | grep -Ev '^(tests/|bench/|\.ci/|docs/|grading/checks/|grading/mistakes/|grading/autograder/)|\.md$|^Makefile$'
}
# The stamp leaves out the grader's own sources: the harness builds only the programs under test.
stamp=$(cd "$src" && harness_files | grep -Ev '^grading/(grade|judge|checkfile|report|sandbox|splice)|\.sh$' | tr '\n' '\0' |
  xargs -0 cksum | cksum | cut -d" " -f1)
harness=$cache/harness-$stamp

tasks_of() {  # tasks_of FILE: the tasks with regions in the reference's FILE, e.g. "1 3"
  sed -n 's/^[ \t]*\/\/ TASK \([1-4]\) BEGIN: .*/\1/p' "$src/$1" | sort -u | tr '\n' ' '
}

build_harness() {
  rm -rf "$harness"; mkdir -p "$harness/src" "$harness/reference" "$harness/given"
  chmod 700 "$harness/reference" "$harness/given"  # the reference's objects: never the child's
  (cd "$src" && harness_files | tar -cf - -T -) | (cd "$harness/src" && tar -xf -)
  for f in $task_files; do awk -f "$src/grading/regions.awk" "$src/$f" > "$harness/src/$f"; done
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
  cp "$harness/build/lib$target.a" "$harness/given/libcore.a"
  for f in $task_files; do
    ar d "$harness/given/libcore.a" "$f.o"
    # The reference's objects, trusted: compiled here, outside the sandbox, with the harness's line.
    (cd "$src" && $(cat "$harness/compile.txt") -o "$harness/reference/$f.o" -c "$f")
  done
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
  rm -rf "$cache/expected" "$cache/objects" "$cache/links" "$cache/results"
  mkdir -p "$cache/objects" "$cache/links" "$cache/results"; chmod 700 "$cache/objects" "$cache/links" "$cache/results"
fi
private=""; [ -d "$src/grading/checks/private" ] && private="--checks $src/grading/checks/private"
# shellcheck disable=SC2086
"$ref/grading/asst4-grade" --make-expected --checks "$src/grading/checks/public" $private \
  --reference "$ref/asst4-headless" --expected "$cache/expected"
flock -u 9

grade=$(mktemp -d "$cache/grades/XXXXXX")
chmod 711 "$grade"
trap 'rm -rf "$grade"' EXIT
trap 'exit 130' INT TERM
compile=$(cat "$harness/compile.txt")
limits="--limit wall=60 --limit memory=1G --limit file=64M --limit processes=32 --limit files=256"

digest() { sha256sum | cut -c1-32; }
first_error() {  # first_error LOG: the compiler's first error line, without the grader's folders
  grep -a -m1 -E '(error|Error)' "$1" | LC_ALL=C sed -e "s|$harness/src/||g" -e "s|$grade/[a-z0-9/-]*/||g" | cut -c1-400
}
sandbox_reason() { sed -n 's/.*"reason": "\([^"]*\)".*/\1/p' "$1"; }

# compile_unit HASH FILE SOURCE: the object CACHE/objects/HASH.o, or HASH.error with the first error.
compile_unit() {
  d=$grade/units/$1
  mkdir -p "$d"; cp "$3" "$d/$2"
  status=0
  # shellcheck disable=SC2086
  "$sandbox" --work "$d" --ro "$harness/src" $limits --confinement "$confinement" --result "$d/result.json" \
    --stdout "$d/out.txt" --stderr "$d/err.txt" -- /usr/bin/env TMPDIR="$d" $compile -o "$2.o" -c "$2" || status=$?
  if [ $status -eq 0 ] && [ -f "$d/$2.o" ]; then
    mv "$d/$2.o" "$cache/objects/$1.o.$$"; mv "$cache/objects/$1.o.$$" "$cache/objects/$1.o"
  elif [ $status -ne 125 ] && [ -n "$(first_error "$d/err.txt")" ]; then  # the compiler's verdict: kept
    first_error "$d/err.txt" > "$cache/objects/$1.error.$$"; mv "$cache/objects/$1.error.$$" "$cache/objects/$1.error"
  else
    echo "the compiler was stopped: $(sandbox_reason "$d/result.json")" > "$d/error"
  fi
}

# ---- the builds: for task N, each file with Task N's regions is the submission's with the reference's
# code in the other tasks' regions; every other file is the reference's object.
units=$grade/units.txt; : > "$units"
for k in 1 2 3 4; do
  b=$grade/build-$k; mkdir -p "$b/src"; : > "$b/not-built.txt"; : > "$b/units.txt"
  mine="" notes=""
  for f in $task_files; do
    tasks=$(tasks_of "$f")
    case " $tasks " in *" $k "*) ;; *) echo "$f reference" >> "$b/units.txt"; continue;; esac
    mine="$mine $f"
    input=$submission/$f
    [ -f "$input" ] || input=$harness/src/$f  # a missing file is the starter's
    others=$(echo "$tasks" | tr ' ' '\n' | grep -v "^$k\$" | tr '\n' ' ')
    if [ -n "$others" ] && ! awk -v tasks="$others" -v lines=1 -v fromname="the reference" -f "$src/grading/splice.awk" "$src/$f" "$input" \
         > "$b/src/$f" 2>"$b/splice.log"; then
      cp "$input" "$b/src/$f"
      notes="$notes; $f has lost its region markers ($(head -1 "$b/splice.log" | sed "s|$src/||g; s|$submission/||g; s|$harness/src/||g")): this build uses it as submitted, with its own code for Task$(echo " $others" | sed 's/ *$//; s/ \([1-4]\)/ \1,/g; s/,$//') too"
    elif [ -z "$others" ]; then
      cp "$input" "$b/src/$f"
    fi
    h=$( (echo "$compile"; cat "$b/src/$f") | digest)
    echo "$f $h" >> "$b/units.txt"
    echo "$h $f $b/src/$f" >> "$units"
  done
  echo "the Task $k build: the submission's code in Task $k's regions ($(echo $mine)), the reference's in the others$notes" \
    > "$b/about.txt"
done

# Compile what is not kept yet, two at a time.
running=0
for line in $(sort -u -k1,1 "$units" | tr ' ' ','); do
  h=${line%%,*} rest=${line#*,}; f=${rest%%,*} source=${rest#*,}
  [ -f "$cache/objects/$h.o" ] || [ -f "$cache/objects/$h.error" ] || {
    compile_unit "$h" "$f" "$source" &
    running=$((running + 1))
    if [ $running -ge "${JOBS:-2}" ]; then wait; running=0; fi
  }
done
wait

# Link each build (kept by the objects' hashes); a build with a file that does not compile has none.
for k in 1 2 3 4; do
  b=$grade/build-$k
  while read -r f h; do
    [ "$h" = reference ] && continue
    if [ -f "$cache/objects/$h.error" ]; then printf '%s\t%s\n' "$f" "$(cat "$cache/objects/$h.error")" >> "$b/not-built.txt"
    elif [ ! -f "$cache/objects/$h.o" ]; then printf '%s\t%s\n' "$f" "$(cat "$grade/units/$h/error")" >> "$b/not-built.txt"
    fi
  done < "$b/units.txt"
  [ -s "$b/not-built.txt" ] && continue
  key=$( (echo "$stamp"; cat "$b/units.txt") | digest)
  programs=$cache/links/$key
  if [ ! -x "$programs/asst4-headless" ]; then
    l=$grade/link-$k; mkdir -p "$l"
    cp "$harness/given/libcore.a" "$l/libcore.a"
    objects=""
    while read -r f h; do
      if [ "$h" = reference ]; then cp "$harness/reference/$f.o" "$l/$f.o"; else cp "$cache/objects/$h.o" "$l/$f.o"; fi
      objects="$objects $f.o"
    done < "$b/units.txt"
    {
      echo "set -e"
      echo "ar r libcore.a$objects"
      for program in asst4-headless asst4-probe; do
        sed -e "s|@OUT@|$program|" -e "s|@CORE@|$l/libcore.a|" "$harness/link-$program.txt"
      done
    } > "$l/link.sh"
    status=0
    # shellcheck disable=SC2086
    "$sandbox" --work "$l" --ro "$harness/build" $limits --confinement "$confinement" --result "$l/result.json" \
      --stdout "$l/out.txt" --stderr "$l/err.txt" -- /usr/bin/env TMPDIR="$l" /bin/sh link.sh || status=$?
    if [ $status -ne 0 ] || [ ! -x "$l/asst4-probe" ]; then
      reason=$(first_error "$l/err.txt"); [ -n "$reason" ] || reason=$(sandbox_reason "$l/result.json")
      for f in $(sed -n 's/ [0-9a-f]*$//p' "$b/units.txt"); do
        printf '%s\t%s\n' "$f" "does not link with the harness: $reason" >> "$b/not-built.txt"
      done
      continue
    fi
    mkdir -p "$l/keep"; mv "$l/asst4-headless" "$l/asst4-probe" "$l/keep/"; cp -r "$harness/build/shaders" "$l/keep/"
    mv "$l/keep" "$programs.$$" && { mv -T "$programs.$$" "$programs" 2>/dev/null || rm -rf "$programs.$$"; }
  fi
  cp -l "$programs/asst4-headless" "$programs/asst4-probe" "$b/"
  cp -rl "$programs/shaders" "$b/"
done

# GRADE_BUILDS_OUT=DIR keeps a copy of the four builds (DIR/build-N), e.g. to run asst4-grade on them.
if [ -n "${GRADE_BUILDS_OUT:-}" ]; then
  mkdir -p "$GRADE_BUILDS_OUT"
  for k in 1 2 3 4; do rm -rf "$GRADE_BUILDS_OUT/build-$k"; cp -r "$grade/build-$k" "$GRADE_BUILDS_OUT/"; done
fi

# ---- the same programs graded by the same grader with the same checks give the same grade: a kept
# one (CACHE/results) is reused, unless GRADE_FRESH is set. Grades where a run timed out or the
# sandbox failed are not kept.
checks_text() {
  cat "$src"/grading/checks/public/*.check; [ -z "$private" ] || cat "$src"/grading/checks/private/*.check
  # shellcheck disable=SC2086
  set -- ${GRADE_OPTIONS:-}
  while [ $# -gt 1 ]; do [ "$1" = --checks ] && cat "$2"/*.check; shift; done
}
key=$( (cat "$ref/grading/asst4-grade" "$ref/asst4-headless"; checks_text; echo "${GRADE_OPTIONS:-}|${GRADE_ONLY:-}"
        for k in 1 2 3 4; do cat "$grade/build-$k/units.txt" "$grade/build-$k/not-built.txt" "$grade/build-$k/about.txt"; done) |
      digest)
kept=$cache/results/$key
if [ -f "$kept/status" ] && [ -z "${GRADE_FRESH:-}" ]; then
  rm -rf "$report.new.$$"; mkdir -p "$(dirname "$report")"; cp -r "$kept/report" "$report.new.$$"
  rm -rf "$report"; mv "$report.new.$$" "$report"
  sed "s|@REPORT@|$report|g" "$kept/log"
  exit "$(cat "$kept/status")"
fi

mkdir -p "$report"
status=0
# shellcheck disable=SC2086
"$ref/grading/asst4-grade" --checks "$src/grading/checks/public" $private \
  --build "1=$grade/build-1" --build "2=$grade/build-2" --build "3=$grade/build-3" --build "4=$grade/build-4" \
  --reference "$ref/asst4-headless" --expected "$cache/expected" --out "$report" --work "$grade/runs" \
  ${GRADE_ONLY:+--only "$GRADE_ONLY"} ${GRADE_OPTIONS:-} > "$grade/grade.log" || status=$?
cat "$grade/grade.log"
if [ $status -le 1 ] && [ -f "$report/report.json" ] &&
   ! grep -q '"reason": "\(timed out\|not run: the \|sandbox failed\)' "$report/report.json"; then
  mkdir -p "$kept.$$"; cp -r "$report" "$kept.$$/report"
  sed "s|$report|@REPORT@|g" "$grade/grade.log" > "$kept.$$/log"; echo $status > "$kept.$$/status"
  mv -T "$kept.$$" "$kept" 2>/dev/null || rm -rf "$kept.$$"
fi
exit $status
