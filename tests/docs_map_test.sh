#!/bin/sh
# docs/code.md's map of the files is whole: every tracked file and folder at the top of the tree is
# named, in backquotes, in its "## Files" table (a folder with its trailing slash), and every folder
# there has a README.md whose first line says what it is ("# NAME/: ..." or a title).
# Usage: docs_map_test.sh SOURCE_DIR. Relies on sh, git, awk, sed.
set -eu
src=$1
map=$src/docs/code.md
names=$(awk '/^## Files/ { on = 1; next } /^## / { on = 0 } on && /^\|/' "$map" | grep -o '`[^`]*`' | tr -d '`' | sort -u)
[ -n "$names" ] || { echo "FAIL: docs/code.md has no \"## Files\" table"; exit 1; }
status=0
for entry in $(git -C "$src" ls-files | awk -F/ '{ print (NF > 1 ? $1 "/" : $1) }' | sort -u); do
  echo "$names" | grep -qxF "$entry" || { echo "FAIL: docs/code.md's map does not name $entry"; status=1; }
  case $entry in
    .*/) ;;  # .ci/, .github/: the services' own folders, named in the map
    */) [ -s "$src/$entry/README.md" ] && head -1 "$src/$entry/README.md" | grep -q '^# ' ||
          { echo "FAIL: $entry has no README.md that says what it is on its first line"; status=1; } ;;
  esac
done
[ $status -ne 0 ] || echo "docs/code.md names all $(git -C "$src" ls-files | awk -F/ '{ print $1 }' | sort -u | wc -l) top-level entries; each folder has a README"
exit $status
