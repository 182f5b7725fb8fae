#!/bin/sh
# The starter README's map from the handout to this code holds: for every row, the file it names
# exists in the tree and holds the name it gives (the row's first `name` in the "here" column); a
# row with no file ("—") says why ("not here: ..."). Run on the reference tree and on a starter.
# Usage: handout_map_test.sh TREE README. Relies on sh and POSIX awk.
set -eu
tree=$1
readme=$2
rows=$(awk '
  /^## The handout.s names/ { inside = 1; next }
  /^## / { inside = 0 }
  inside && /^\| / && !/^\| the handout/ && !/^\|---/ {
    n = split($0, col, "|")
    here = col[3]; file = col[4]
    gsub(/^ +| +$/, "", file)
    if (match(here, /`[^`]+`/)) name = substr(here, RSTART + 1, RLENGTH - 2); else name = ""
    if (match(file, /`[^`]+`/)) file = substr(file, RSTART + 1, RLENGTH - 2)
    gsub(/^ +| +$/, "", here)
    printf "%s|%s|%s\n", file, name, here
  }' "$readme")
[ -n "$rows" ] || { echo "FAIL: $readme has no map from the handout's names"; exit 1; }
count=0
status=0
tab="|"
while IFS="$tab" read -r file name here; do
  count=$((count + 1))
  if [ "$file" = "—" ]; then
    case "$here" in "not here"*) ;; *) echo "FAIL: a row without a file does not say why: $here"; status=1 ;; esac
    continue
  fi
  if [ ! -f "$tree/$file" ]; then
    echo "FAIL: the map names $file, which is not in $tree"; status=1
  elif [ -z "$name" ] || ! grep -qF -- "$name" "$tree/$file"; then
    echo "FAIL: the map says $file holds '$name', which it does not"; status=1
  fi
done <<ROWS
$rows
ROWS
[ $count -ge 30 ] || { echo "FAIL: only $count rows in the map"; status=1; }
[ $status -eq 0 ] && echo "all $count rows of the handout's map resolve in $tree"
exit $status
