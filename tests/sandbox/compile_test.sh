#!/bin/sh
# A hostile build is confined: g++ run through asst4-sandbox (as grade.sh builds a submission)
# cannot include or embed a file outside its view, by absolute or relative path, and
# `#include "/dev/zero"` stops with a named reason; an honest source still compiles and links.
# Usage: compile_test.sh ASST4_SANDBOX WORK_DIR [WRAPPER...]  (WRAPPER: e.g. deny_namespaces, to
# test the uid level). Needs g++; skipped (77) where no confinement works. Relies on sh, grep.
set -eu
sandbox=$1 work=$2; shift 2
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v g++ >/dev/null || { echo "skipped: no g++"; exit 77; }
levels=$("$@" "$sandbox" --levels)
case $levels in none*) echo "skipped: no confinement here: $levels"; exit 77;; esac
echo "confinement: $levels"

rm -rf "$work"; mkdir -p "$work"; work=$(cd "$work" && pwd)
# shellcheck source=../support/reach.sh
. "$(dirname "$0")/../support/reach.sh"
skip_unless_reachable "$work" "${levels%% *}"
chmod 711 "$work"  # the uid level's child may pass through, not list
mkdir -p "$work/private" "$work/harness/src" "$work/build"
echo 'int leaked = 42; // the private check' > "$work/private/secret.h"
"$sandbox" --lock-down "$work/private"
printf '#include "%s"\nint main() { return leaked; }\n' "$work/private/secret.h" > "$work/harness/src/absolute.cpp"
printf '#include "../../private/secret.h"\nint main() { return leaked; }\n' > "$work/harness/src/relative.cpp"
printf 'asm(".section .rodata\\n.incbin \\"%s\\"\\n.previous");\nint main() { return 0; }\n' \
  "$work/private/secret.h" > "$work/harness/src/incbin.cpp"
echo '#include "/dev/zero"' > "$work/harness/src/zero.cpp"
printf '#include <cstdio>\nint main() { std::puts("honest"); return 0; }\n' > "$work/harness/src/honest.cpp"

build() {  # build NAME [--dev DEVICE...]: compiles and links harness/src/NAME.cpp in build/; prints the result file
  name=$1; shift
  set +e
  "$@" "$sandbox" --work "$work/build" --ro "$work/harness" --limit wall=60 --limit cpu=30 --limit memory=1G \
    --limit file=64M --result "$work/$name.json" --stderr "$work/$name.err" -- \
    /usr/bin/g++ -o "$work/build/$name" "$work/harness/src/$name.cpp" >/dev/null 2>&1
  status=$?
  set -e
  [ -f "$work/$name.json" ] || fail "$name: no result file (exit $status)"
  echo "$name: exit $status, $(grep -o '"reason": "[^"]*"' "$work/$name.json")"
}
field() { grep -o "\"$2\": \"[^\"]*\"" "$work/$1.json" | sed 's/.*: "\(.*\)"/\1/'; }

for name in absolute relative incbin; do
  build $name "$@"
  [ "$(field $name end)" = exited ] || fail "$name: the compiler did not just fail: $(field $name reason)"
  [ "$(field $name reason)" != "exit status 0" ] || fail "$name: it compiled, so it reached the private file"
  grep -q 'secret.h' "$work/$name.err" || fail "$name: the compiler's error does not name the file: $(head -3 "$work/$name.err")"
  [ ! -e "$work/build/$name" ] || fail "$name: a program was linked"
done
build zero "$@"
case $(field zero end) in
  memory-limit|cpu-limit|timed-out|file-size-limit) ;;
  exited) grep -q '/dev/zero' "$work/zero.err" || fail "zero: exited without naming /dev/zero";
          [ "$(field zero reason)" != "exit status 0" ] || fail "zero: compiled" ;;
  *) fail "zero: $(field zero reason)" ;;
esac
build honest "$@"
[ "$(field honest reason)" = "exit status 0" ] || fail "honest: $(field honest reason): $(head -3 "$work/honest.err")"
[ -x "$work/build/honest" ] && [ "$("$work/build/honest")" = honest ] || fail "honest: the linked program does not run"
grep -q '"confinement": "none"' "$work/honest.json" && fail "honest: ran unconfined"
echo "hostile builds contained at $(field honest confinement)"
