#!/bin/sh
# Before anything of a submission is built or run at the uid level (root where no namespace can be
# made, as in a Docker container: the submission's compiles and runs then see this machine's files
# as "others"), checks, as a uid of the sandbox's pool, that none of the grader's files can be read
# or executed: the reference's sources (the tree, and its git objects), its build, the checks, the
# grade cache's expected files, objects, programs and results, and any PRIVATE_PATH given (grade-all:
# the class's submissions and reports). The list of files is made by root (so a folder that others
# may search but not list does not hide what lies in it); each is then tried with test -r and -x by
# the pool's uid, through asst4-sandbox, exactly as the submission's steps run.
# At any other level it does nothing: the namespaces' private views hold none of these files.
# Usage: grading/pipeline/lock-check.sh SANDBOX LEVEL SOURCE_DIR REFERENCE_BUILD_DIR CACHE_DIR [PRIVATE_PATH...]
#   (LEVEL: the first word of `asst4-sandbox --levels`; CACHE_DIR must exist.)
# Exit status: 0 nothing readable (one line on stdout says what was checked), 2 something readable
# or the cache unreachable (stderr says what, and how to lock it down), 3 the check itself failed.
# Relies on POSIX sh, find, git (when the tree is a git work tree).
set -eu
if [ $# -lt 5 ]; then
  echo "usage: $0 SANDBOX LEVEL SOURCE_DIR REFERENCE_BUILD_DIR CACHE_DIR [PRIVATE_PATH...]" >&2; exit 3
fi
sandbox=$1 level=$2 src=$3 ref=$4 cache=$5; shift 5
[ "$level" = uid ] || exit 0
task_files=$(cat "$src/grading/task-files.txt")

inside() {  # inside PATH FOLDER: PATH is FOLDER or lies in it
  case "$1/" in "$2"/*) return 0 ;; esac
  return 1
}
# The top folders to list: the tree, the build (if outside the tree), the git folder of a work tree
# whose objects lie elsewhere, and the PRIVATE_PATHs; the cache is left out of them (its harness is
# the starter's, and what the steps must reach), and its secret parts are listed on their own.
roots="$src"
add_root() {
  [ -e "$1" ] || return 0
  for r in $roots; do inside "$1" "$r" && return 0; done
  roots="$roots
$1"
}
add_root "$ref"
if [ -e "$src/.git" ] && command -v git >/dev/null 2>&1; then
  common=$(git -C "$src" rev-parse --path-format=absolute --git-common-dir 2>/dev/null || true)
  [ -z "$common" ] || add_root "$common"
fi
for p in "$@"; do add_root "$(cd "$(dirname "$p")" 2>/dev/null && pwd)/$(basename "$p")"; done
secrets="$cache/closed $cache/objects $cache/links $cache/results"
for h in "$cache"/harness-*; do [ -d "$h" ] && secrets="$secrets $h/reference $h/given"; done

mkdir -p "$cache/grades"; chmod 711 "$cache" "$cache/grades"
probe=$(mktemp -d "$cache/grades/lock-check-XXXXXX")
chmod 700 "$probe"
trap 'rm -rf "$probe"' EXIT
echo "$roots" | while IFS= read -r r; do
  find "$r" -path "$cache" -prune -o -type f -print 2>/dev/null || true
done > "$probe/paths.txt"
for s in $secrets; do [ -e "$s" ] && find "$s" -type f -print 2>/dev/null || true; done >> "$probe/paths.txt"
files=$(grep -c '' "$probe/paths.txt" || true)

status=0
"$sandbox" --work "$probe" --confinement uid --limit wall=120 --limit cpu=120 --limit file=256M \
  --result "$probe/result.json" --stdout "$probe/readable.txt" --stderr "$probe/err.txt" -- \
  /bin/sh -c 'while IFS= read -r p; do if [ -r "$p" ] || [ -x "$p" ]; then echo "$p"; fi; done < paths.txt' ||
  status=$?
reason=$(sed -n 's/.*"reason": "\([^"]*\)".*/\1/p' "$probe/result.json" 2>/dev/null || true)
case "$reason" in
  *"chdir to the work folder"*|*"cannot read"*)
    echo "grade: no namespace can be made here, so the submission's compiles and runs are confined by identity" \
         "only (uid), and that uid cannot reach the grade cache $cache ($reason). Every folder above the cache" \
         "must let others search it (chmod o+x FOLDER), or give a cache elsewhere, e.g. GRADE_CACHE=/var/cache/asst4-grade." >&2
    exit 2 ;;
esac
[ $status -eq 0 ] || { echo "grade: the lock-down check could not run as the sandbox's uid: ${reason:-exit status $status}" >&2; exit 3; }

readable=$(grep -c '' "$probe/readable.txt" || true)
if [ "$readable" -eq 0 ]; then
  echo "checked as the sandbox's uid before building: none of the $files files of the reference's sources and build," \
       "the checks, the expected files$([ $# -eq 0 ] || echo " and the other private folders given ($*)") can be read or run"
  exit 0
fi
{
  echo "grade: no namespace can be made here (as in a Docker container), so the submission's compiles and runs are"
  echo "confined by identity only (uid): they run as a uid of their own and can read or run every file that others may."
  echo "That uid can read or run $readable of the grader's $files files, for example:"
  # The reference's task files, the private checks and the reference's program first, then the rest.
  { grep -E "/($(echo $task_files | sed 's/ /|/g' | sed 's/\./\\./g'))\$|/checks/private/|/asst4-headless\$" "$probe/readable.txt" || true
    cat "$probe/readable.txt"; } | awk '!seen[$0]++' | head -n 8 | sed 's/^/  /'
  echo "Nothing was built or run. Take others' permissions from them, then grade again:"
  holds() { awk -v r="$1/" 'index($0, r) == 1 { found = 1; exit } END { exit !found }' "$probe/readable.txt"; }
  locked_cache=0
  for r in $roots; do
    holds "$r" || continue
    echo "  chmod 700 $r"
    if inside "$cache" "$r"; then locked_cache=1; fi
  done
  for s in $secrets; do if holds "$s"; then echo "  chmod -R o-rwx $s"; fi; done
  if [ $locked_cache -eq 1 ]; then
    echo "and keep the grade cache outside them (the submission's steps must reach it; grade.sh makes it), for example:"
    echo "  export GRADE_CACHE=/var/cache/asst4-grade"
  fi
  echo "(grading/instructor/grading.md, \"Locking files down\")"
} >&2
exit 2
