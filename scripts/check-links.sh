#!/bin/sh
# Lists every relative Markdown link in the tree's .md files whose target file or folder is not
# there, as FILE:LINE: TARGET, and exits 1 if there is one (0 if none). Links to web pages
# (scheme:...) and to a place in the same file (#...) are not checked, nor STARTER-README.md: it
# becomes the starter's top README, and its links are checked in the starter.
# Usage: scripts/check-links.sh [DIR] (default: the current folder). Relies on POSIX sh, find, awk.
set -eu
dir=${1:-.}
[ -d "$dir" ] || { echo "check-links: $dir is not a folder" >&2; exit 2; }
cd "$dir"
find . -name "*.md" -not -name STARTER-README.md -not -path './build*' -not -path './out/*' -not -path '*/node_modules/*' | sort |
while IFS= read -r file; do
  # Each ](target) on a line, outside code spans; the target ends at ")" or a space (a title).
  awk -v file="$file" '
    { line = $0; gsub(/`[^`]*`/, "", line)
      while (match(line, /\]\([^) ]+/)) {
        target = substr(line, RSTART + 2, RLENGTH - 2); line = substr(line, RSTART + RLENGTH)
        if (target ~ /^[a-zA-Z][a-zA-Z0-9+.-]*:/ || target ~ /^#/) continue
        sub(/#.*/, "", target); print FNR "\t" target } }' "$file" |
  while IFS="$(printf '\t')" read -r line target; do
    case $target in /*) path=$target ;; *) path=$(dirname "$file")/$target ;; esac
    [ -e "$path" ] || echo "${file#./}:$line: $target"
  done
done > "${TMPDIR:-/tmp}/check-links.$$"
if [ -s "${TMPDIR:-/tmp}/check-links.$$" ]; then
  cat "${TMPDIR:-/tmp}/check-links.$$"; rm -f "${TMPDIR:-/tmp}/check-links.$$"; exit 1
fi
rm -f "${TMPDIR:-/tmp}/check-links.$$"
