#!/bin/sh
# Every tracked C++ source follows .clang-format (clang-format 14, Debian's clang-format package),
# but for the task regions' starter lines ("//| ..."), which stay at the start of the line for
# grading/pipeline/regions.awk. Prints each file that does not, with the first lines that differ;
# exit 1 if any. With --fix, rewrites them instead.
# Usage: scripts/check-format.sh [--fix] [SOURCE_DIR]. Relies on sh, git, clang-format, diff, sed.
set -eu
fix=0; [ "${1:-}" != --fix ] || { fix=1; shift; }
src=${1:-$(dirname "$0")/..}
formatter=$(command -v clang-format-14 || command -v clang-format || true)
[ -n "$formatter" ] || { echo "check-format: clang-format is not installed (scripts/install-deps.sh headless installs it)" >&2; exit 2; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
bad=0
for file in $(git -C "$src" ls-files '*.cpp' '*.h'); do
  (cd "$src" && "$formatter" --style=file "$file") | sed 's#^[ \t]*//|#//|#' > "$tmp/formatted"
  if ! cmp -s "$src/$file" "$tmp/formatted"; then
    if [ $fix -eq 1 ]; then cp "$tmp/formatted" "$src/$file"; echo "formatted $file"; continue; fi
    bad=$((bad + 1))
    echo "$file does not follow .clang-format:"
    diff "$src/$file" "$tmp/formatted" | head -8 | sed 's/^/  /'
  fi
done
[ $bad -eq 0 ] || { echo "check-format: $bad files differ; scripts/check-format.sh --fix formats them" >&2; exit 1; }
