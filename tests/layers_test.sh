#!/bin/sh
# scripts/check-layers.sh passes on the tree, and fails, naming the line, on a copy whose app/
# includes session/ and whose session/ includes front/.
# Usage: layers_test.sh SOURCE_DIR WORK_DIR. Relies on sh, git.
set -eu
src=$1 work=$2
fail() { echo "FAIL: $*"; exit 1; }
sh "$src/scripts/check-layers.sh" "$src" || fail "the tree includes across its layers (above)"
rm -rf "$work"; mkdir -p "$work"
git -C "$src" ls-files '*.cpp' '*.h' | tar -C "$src" -cf - -T - | tar -C "$work" -xf -
git -C "$work" init -q && git -C "$work" add -A
printf '#include "session/options.h"\n' >> "$work/app/history.cpp"
printf '#include "front/shell.h"\n' >> "$work/session/posefile.cpp"
if out=$(sh "$src/scripts/check-layers.sh" "$work"); then fail "an app/ file that includes session/ passed"; fi
echo "$out" | grep -q '^app/history.cpp:[0-9]*: includes session/options.h, of session/' || fail "app/history.cpp not named: $out"
echo "$out" | grep -q '^session/posefile.cpp:[0-9]*: includes front/shell.h, of front/' || fail "session/posefile.cpp not named: $out"
echo "the layers hold; an upward include is named: $(echo "$out" | wc -l) lines"
