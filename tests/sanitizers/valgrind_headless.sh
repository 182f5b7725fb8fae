#!/usr/bin/env bash
# Valgrind memcheck over a headless session (tests/scripts/valgrind-session.txt: every joint of
# both robots picked and dragged, the eyes, keys with undo and the pose keys, resizes down to 0x0,
# screenshots): no invalid reads or writes, no uninitialised values, no definite or indirect leaks
# (libOSMesa's own are suppressed in valgrind.supp), and the session really did what it says (every
# part picked, the files written). Usage: valgrind_headless.sh ASST4_HEADLESS SOURCE_DIR
set -euo pipefail
headless=$1
source_dir=$(cd "$2" && pwd)
command -v valgrind >/dev/null || { echo "valgrind not found (scripts/install-deps.sh installs it)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"  # the session's 's' key writes screenshot-0000.png here

status=0
valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect \
  --show-leak-kinds=definite,indirect --track-origins=no --num-callers=30 \
  --suppressions="$source_dir/tests/sanitizers/valgrind.supp" --log-file=valgrind.log \
  "$headless" --size 192x112 --script "$source_dir/tests/scripts/valgrind-session.txt" \
  --state-out end.json >out.txt 2>err.txt || status=$?

fail() { echo "FAIL: $*"; echo "--- valgrind"; grep -v "^==[0-9]*== *$" valgrind.log | tail -80; echo "--- stderr"; cat err.txt; exit 1; }
[ "$status" -ne 99 ] || fail "valgrind reported errors"
[ "$status" -eq 0 ] || fail "asst4-headless exited with status $status"
grep -q "ERROR SUMMARY: 0 errors" valgrind.log || fail "valgrind's error summary is not zero"
grep -q "definitely lost: 0 bytes" valgrind.log || grep -q "All heap blocks were freed" valgrind.log ||
  fail "definite leaks"
# Every part of both robots was picked (20 = 2 x (torso + 9 joints)).
picked=$(grep -c "^picked: robot" out.txt || true)
parts=$(grep "^picked: robot" out.txt | sort -u | wc -l)
[ "$parts" -eq 20 ] || fail "expected all 20 parts picked, got $parts distinct ($picked picks): $(cat out.txt)"
for file in posed.png one-pixel.png final.png session.json end.json screenshot-0000.png pose-0000.json; do
  [ -s "$file" ] || fail "$file was not written"
done
echo "valgrind: clean; $(grep -E 'total heap usage' valgrind.log | sed 's/^==[0-9]*== *//'); $parts parts picked"
