#!/bin/sh
# No folder includes a folder above it. The layers, lowest first: the top level with app/ (the app),
# session/ (what a session reads, writes and replays), front/ (the front ends), grading/ (the checks
# and the grader). A source's "..." include names a file from the top of the tree; it must be in the
# source's own layer or one below. tests/ and bench/ use every layer and are not checked.
# Usage: scripts/check-layers.sh [SOURCE_DIR]. Relies on sh, git, awk.
set -eu
src=${1:-$(dirname "$0")/..}
git -C "$src" ls-files '*.cpp' '*.h' | awk -v src="$src" '
  function layer(path) {
    if (path !~ /\//) return 1
    if (path ~ /^app\//) return 1
    if (path ~ /^session\//) return 2
    if (path ~ /^front\//) return 3
    if (path ~ /^grading\//) return 4
    return 0
  }
  BEGIN { names[1] = "the app (top level, app/)"; names[2] = "session/"; names[3] = "front/"; names[4] = "grading/" }
  {
    file = $0; mine = layer(file)
    if (mine == 0) next
    n = 0
    while ((getline line < (src "/" file)) > 0) {
      n++
      if (line !~ /^[ \t]*#[ \t]*include[ \t]*"/) continue
      target = line; sub(/^[^"]*"/, "", target); sub(/".*/, "", target)
      theirs = layer(target)
      if (theirs > mine) {
        printf "%s:%d: includes %s, of %s, a layer above %s\n", file, n, target, names[theirs], names[mine]
        bad = 1
      }
    }
    close(src "/" file)
  }
  END { exit bad }'
