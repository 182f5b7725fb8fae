#!/bin/sh
# One step of grade.sh's builds of a submission, run confined through asst4-sandbox; grade.sh runs
# JOBS steps at once through a make file of the grade's steps (GRADE/steps.mk): the compiles,
# largest file first, and each build's link once its own objects are there.
#   build-step.sh compile HASH FILE SOURCE  compiles SOURCE (as FILE) into CACHE/objects/HASH.o, or
#                                           keeps the compiler's first error in CACHE/objects/HASH.error
#   build-step.sh link N                    links Task N's build (GRADE/build-N) from its objects
# grade.sh sets the context in the environment: STEP_SANDBOX, STEP_CONFINEMENT, STEP_HARNESS,
# STEP_CACHE, STEP_GRADE, STEP_STAMP, STEP_PROBE_TASKS (the tasks whose builds link asst4-probe),
# STEP_PROBE_ONLY (the task files whose submitted code only asst4-probe links: see link below).
# Relies on POSIX sh, sed, grep, sha256sum.
set -eu
sandbox=$STEP_SANDBOX confinement=$STEP_CONFINEMENT harness=$STEP_HARNESS cache=$STEP_CACHE grade=$STEP_GRADE
limits="--limit wall=60 --limit memory=1G --limit file=64M --limit processes=32 --limit files=256"

digest() { sha256sum | cut -c1-32; }
first_error() {  # first_error LOG: the compiler's first error line, without the grader's folders
  grep -a -m1 -E '(error|Error)' "$1" | LC_ALL=C sed -e "s|$harness/src/||g" -e "s|$harness/pch/||g" -e "s|$grade/[a-z0-9/-]*/||g" | cut -c1-400
}
# withheld MESSAGE_FILE: true when the message quotes a line of the reference's regions (blanks
# removed; grade.sh's harness/given/reference-lines.txt): a submission's macro can stringize the
# reference's code of another task's region into an error, and the report must not show it.
withheld() {
  awk 'NR == FNR { message = message $0; next }
       FNR == 1 { gsub(/[ \t]/, "", message) }
       index(message, $0) { found = 1; exit }
       END { exit !found }' "$1" "$harness/given/reference-lines.txt"
}
# GRADE_CLOCK=FILE (grade.sh's): append "STEP SECONDS" lines for each confined run.
stamp_now() { date +%s.%N; }
clock() {  # clock NAME START
  [ -z "${GRADE_CLOCK:-}" ] || echo "$1 $(stamp_now) $2" | awk '{ printf "%s %.3f\n", $1, $2 - $3 }' >> "$GRADE_CLOCK"
}
sandbox_reason() { sed -n 's/.*"reason": "\([^"]*\)".*/\1/p' "$1"; }

# grader_code USES FILE: "NAME<TAB>SOURCE" for each symbol of USES (nm -u's lines) that the grader's own
# code defines (harness/given/harness-symbols.txt) and neither the starter's nor the reference's FILE
# calls (allowed-FILE.txt), demangled.
grader_code() {
  awk '{ print $NF }' "$1" | sort -u | grep -vxF -f "$harness/given/allowed-$2.txt" |
    awk -F '\t' 'NR == FNR { source[$1] = $2; next } $1 in source { print $1 "\t" source[$1] }' "$harness/given/harness-symbols.txt" - |
    while IFS="$(printf '\t')" read -r symbol source; do printf '%s\t%s\n' "$(echo "$symbol" | c++filt)" "$source"; done
}

compile() {  # compile HASH FILE SOURCE
  d=$grade/units/$1
  # 0700 from the start: the source holds the reference's code in the other tasks' regions, and the
  # folder stays closed to other uids (the uid level) before, while and after the step runs.
  mkdir -m 700 "$d"; cp "$3" "$d/$2"
  status=0 start=$(stamp_now)
  # shellcheck disable=SC2086
  # nm lists what the object calls (its undefined symbols), read in the same confined run.
  "$sandbox" --work "$d" --ro "$harness/src" --ro "$harness/pch" $limits --confinement "$confinement" --result "$d/result.json" \
    --stdout "$d/out.txt" --stderr "$d/err.txt" -- /usr/bin/env TMPDIR="$d" /bin/sh -c \
    "$(cat "$harness/compile.txt") -o '$2.o' -c '$2' && nm -u '$2.o' > '$2.uses'" ||
    status=$?
  clock "compile:$2" "$start"
  if [ $status -eq 0 ] && [ -f "$d/$2.o" ] && [ -n "$(grader_code "$d/$2.uses" "$2")" ]; then
    # It calls the grader's own code (an oracle, the ray caster, the state file's internals): as if
    # it did not link, with the names in the course's words.
    names=$(grader_code "$d/$2.uses" "$2" | head -3 | awk -F '\t' '{ printf "%s%s (%s)", sep, $1, $2; sep = ", " }')
    echo "$2:1: error: it calls the grader's own code, which a submission may not use: $names. Only the course's code (the starter's files and headers) is yours to call; write this part yourself" \
      > "$cache/objects/$1.error.$$"
    mv "$cache/objects/$1.error.$$" "$cache/objects/$1.error"
  elif [ $status -eq 0 ] && [ -f "$d/$2.o" ]; then
    mv "$d/$2.o" "$cache/objects/$1.o.$$"; mv "$cache/objects/$1.o.$$" "$cache/objects/$1.o"
  elif [ $status -ne 125 ] && [ -n "$(first_error "$d/err.txt")" ]; then  # the compiler's verdict: kept
    first_error "$d/err.txt" > "$cache/objects/$1.error.$$"
    if withheld "$cache/objects/$1.error.$$"; then
      echo "$(cut -d: -f1-2 "$cache/objects/$1.error.$$" | head -1): error: the compiler's message is withheld: it quotes the reference's code of another task's region" \
        > "$cache/objects/$1.error.$$"
    fi
    mv "$cache/objects/$1.error.$$" "$cache/objects/$1.error"
  else
    echo "the compiler was stopped: $(sandbox_reason "$d/result.json")" > "$d/error"
  fi
}

# Links build N (kept by its objects' hashes). Each program links the submission's objects it judges
# and the reference's for the rest: a file of STEP_PROBE_ONLY (scenegraph.cpp: Task 3's accumulator,
# which the probe checks judge) is the submission's in asst4-probe and the reference's in
# asst4-headless, so that the app's checks of the task judge the eye and the manipulation, not the
# accumulator again; and asst4-probe has the reference's other task files, so that a mistake in
# asst4.cpp does not keep the accumulator from being judged. A program whose submitted files do not
# all compile is not linked: not-built.txt (asst4-headless) and not-built-probe.txt say why.
object_for() {  # object_for PROGRAM FILE HASH: "submitted" or "reference"
  [ "$3" != reference ] || { echo reference; return; }
  probe_only=no
  case " ${STEP_PROBE_ONLY:-} " in *" $2 "*) probe_only=yes;; esac
  if [ "$1" = asst4-headless ]; then
    [ $probe_only = yes ] && echo reference || echo submitted
  elif [ $probe_only = yes ] || [ "$judged_by_probe" = none ]; then echo submitted
  else echo reference
  fi
}
link() {
  k=$1 b=$grade/build-$1
  # asst4-probe only where a probe check will run it (each link costs a confined run).
  wanted=asst4-headless
  case " ${STEP_PROBE_TASKS:-} " in *" $k "*) wanted="asst4-headless asst4-probe";; esac
  judged_by_probe=none
  while read -r f h; do
    case " ${STEP_PROBE_ONLY:-} " in *" $f "*) [ "$h" = reference ] || judged_by_probe=some;; esac
  done < "$b/units.txt"
  linkable=""
  for program in $wanted; do
    out=$b/not-built.txt; [ "$program" = asst4-headless ] || out=$b/not-built-probe.txt
    : > "$out"
    while read -r f h; do
      [ "$(object_for "$program" "$f" "$h")" = submitted ] || continue
      if [ -f "$cache/objects/$h.error" ]; then printf '%s\t%s\n' "$f" "$(cat "$cache/objects/$h.error")" >> "$out"
      elif [ ! -f "$cache/objects/$h.o" ]; then printf '%s\t%s\n' "$f" "$(cat "$grade/units/$h/error")" >> "$out"
      fi
    done < "$b/units.txt"
    [ -s "$out" ] || linkable="$linkable $program"
  done
  linkable=${linkable# }
  [ -n "$linkable" ] || return 0
  programs=$cache/links/$( (echo "$STEP_STAMP"; echo "$linkable"; echo "probe only: ${STEP_PROBE_ONLY:-}"; cat "$b/units.txt") | digest)
  if [ ! -d "$programs" ]; then
    l=$grade/link-$k; mkdir -m 700 "$l" "$l/reference"  # it holds the reference's objects: closed to other uids
    # The task files' objects go on the link line where the task files' library was, before the
    # library of the given code that holds the rest (copied: the harness's copy is not the child's).
    # One cp for the library and the reference's objects (each process costs, on a loaded machine).
    copies="$harness/given/libcore.a"
    {
      echo "set -e"
      for program in $linkable; do
        objects=""
        while read -r f h; do
          if [ "$(object_for "$program" "$f" "$h")" = reference ]; then
            case " $copies " in *" $harness/reference/$f.o "*) ;; *) copies="$copies $harness/reference/$f.o";; esac
            objects="$objects $l/reference/$f.o"
          else
            [ -f "$l/$f.o" ] || cp "$cache/objects/$h.o" "$l/$f.o"
            objects="$objects $l/$f.o"
          fi
        done < "$b/units.txt"
        sed -e "s|@OUT@|$program|" -e "s|@CORE@|$objects $l/libcore.a|" "$harness/link-$program.txt"
      done
    } > "$l/link.sh"
    # shellcheck disable=SC2086
    cp $copies "$l/reference/"; mv "$l/reference/libcore.a" "$l/"
    status=0 start=$(stamp_now)
    # shellcheck disable=SC2086
    "$sandbox" --work "$l" --ro "$harness/build" $limits --confinement "$confinement" \
      --result "$l/result.json" --stdout "$l/out.txt" --stderr "$l/err.txt" -- /usr/bin/env TMPDIR="$l" /bin/sh link.sh ||
      status=$?
    clock "link:$k" "$start"
    linked=yes
    for program in $linkable; do [ -x "$l/$program" ] || linked=no; done
    if [ $status -ne 0 ] || [ $linked = no ]; then
      reason=$(first_error "$l/err.txt"); [ -n "$reason" ] || reason=$(sandbox_reason "$l/result.json")
      for f in $(sed -n 's/ [0-9a-f]*$//p' "$b/units.txt"); do
        for out in "$b/not-built.txt" "$b/not-built-probe.txt"; do
          [ "$out" = "$b/not-built.txt" ] || case " $linkable " in *" asst4-probe "*) ;; *) continue;; esac
          printf '%s\t%s\n' "$f" "does not link with the harness: $reason" >> "$out"
        done
      done
      return 0
    fi
    mkdir -p "$l/keep"; for program in $linkable; do mv "$l/$program" "$l/keep/"; done; cp -r "$harness/build/shaders" "$l/keep/"
    mv "$l/keep" "$programs.$$" && { mv -T "$programs.$$" "$programs" 2>/dev/null || rm -rf "$programs.$$"; }
  fi
  for program in $linkable; do cp -l "$programs/$program" "$b/"; done
  cp -rl "$programs/shaders" "$b/"
  # At the uid level every run reads the grader's --build N=DIR in /proc and is "others" to these
  # programs: the build's folder is root's alone, so that no run (of this grade or one beside it)
  # executes them; asst4-grade runs a copy in the run's own folder. The folder, not the programs:
  # they are hard links of CACHE/links/HASH/, which a grade at another level may link too.
  [ "$confinement" != uid ] || chmod 700 "$b"
}

case "${1:-}" in
  compile) [ $# -eq 4 ] || { echo "usage: $0 compile HASH FILE SOURCE" >&2; exit 2; }; compile "$2" "$3" "$4" ;;
  link) [ $# -eq 2 ] || { echo "usage: $0 link N" >&2; exit 2; }; link "$2" ;;
  *) echo "usage: $0 compile HASH FILE SOURCE | link N" >&2; exit 2 ;;
esac
