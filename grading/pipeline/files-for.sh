#!/bin/sh
# Prints the tracked files of SOURCE_DIR that go to AUDIENCE (starter, autograder or harness), by
# the one rule in grading/audiences.txt. The tracked files are git's list, or, in a packaged tree
# with no git (make autograder), the list it carries in .tracked-files.
# Usage: grading/pipeline/files-for.sh SOURCE_DIR starter|autograder|harness. Relies on sh, awk, git.
set -eu
[ $# -eq 2 ] || { echo "usage: $0 SOURCE_DIR starter|autograder|harness" >&2; exit 2; }
src=$1 audience=$2
case $audience in starter) column=2 ;; autograder) column=3 ;; harness) column=4 ;;
  *) echo "files-for: unknown audience '$audience': starter, autograder or harness" >&2; exit 2 ;; esac
rules=$src/grading/audiences.txt
[ -f "$rules" ] || { echo "files-for: $rules is missing" >&2; exit 2; }
if [ -f "$src/.tracked-files" ]; then tracked=$(cat "$src/.tracked-files")
elif ! command -v git >/dev/null 2>&1; then
  echo "files-for: git is needed to list the tracked files of $src, and it is not installed (scripts/install-deps.sh headless installs it)" >&2
  exit 2
elif ! tracked=$(git -C "$src" ls-files) || [ -z "$tracked" ]; then
  echo "files-for: $src is not a git checkout with tracked files (git ls-files listed none), nor a packaged tree with .tracked-files" >&2
  exit 2
fi
printf '%s\n' "$tracked" |
awk -v column="$column" -v rules="$rules" '
  BEGIN {
    while ((getline line < rules) > 0) {
      if (line ~ /^[ \t]*(#|$)/) continue
      n = split(line, field, /[ \t]+/)
      if (n != 4 || field[2] !~ /^[-+]$/ || field[3] !~ /^[-+]$/ || field[4] !~ /^[-+]$/) {
        print "files-for: " rules ": a rule is PATTERN and three columns of + or -: " line > "/dev/stderr"; bad = 1; exit 2
      }
      pattern[++count] = field[1]; verdict[count] = field[column]
    }
  }
  {
    for (i = 1; i <= count; i++) if ($0 ~ pattern[i]) { if (verdict[i] == "+") print; next }
    print
  }
  END { if (bad) exit 2 }'
