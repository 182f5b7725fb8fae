#!/bin/sh
# The documents' pictures are what the code draws now: each docs/*.png that scripts/docs-pictures.sh
# makes is drawn again and compared with the committed one (asst4-compare's default tolerances).
# When the scene or the drawing changes on purpose: make docs-pictures, and look at them.
# Usage: docs_pictures_test.sh SOURCE_DIR BUILD_DIR.
set -eu
src=$1
build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sh "$src/scripts/docs-pictures.sh" "$build/asst4-headless" "$work"
status=0
for png in "$work"/*.png; do
  name=$(basename "$png")
  if ! "$build/asst4-compare" "$src/docs/$name" "$png" --diff "$work/diff-$name" >"$work/$name.log" 2>&1; then
    echo "FAIL: docs/$name is not what the code draws now: $(cat "$work/$name.log") (make docs-pictures)"
    status=1
  fi
done
[ $status -eq 0 ] && echo "docs' pictures: $(ls "$work"/*.png | grep -vc diff-) drawn again, each the same as the committed one"
exit $status
