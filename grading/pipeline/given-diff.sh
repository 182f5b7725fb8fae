#!/bin/sh
# given-diff.sh MARKERS_DIR STARTER SUBMITTED NAME (MARKERS_DIR: where markers.awk is): says which lines of SUBMITTED lie outside its task
# regions and differ from STARTER's given code (the code outside the regions), in SUBMITTED's line
# numbers, as one sentence on stdout ("" when none differ). The grader compiles the starter's given
# code in their place, so a change there does nothing; the sentence tells the student where it was.
# Blanks and line endings are not compared (an editor's reindenting or CRLF changes nothing).
# Lines are compared in order with diff(1); the TASK markers take part, as anchors. Relies on POSIX
# sh, awk and diff. Exit 2 (saying why) when either file's markers are malformed.
set -eu
pipeline=$1 starter=$2 submitted=$3 name=$4
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
given() {  # given FILE: "LINE<TAB>TEXT" (blanks removed) for each line outside the regions and each BEGIN and END
  printf '%s\n' 'function fail(msg) { printf "%s:%d: %s\n", FILENAME, FNR, msg > "/dev/stderr"; failed = 1; exit 2 }' \
    '{ m = marker($0); text = $0; sub(/\r$/, "", text); gsub(/[ \t]+/, "", text) }' \
    'm == "begin" { if (inside) fail("TASK BEGIN inside a region"); inside = 1; print FNR "\t" text; next }' \
    'm == "end" { if (!inside) fail("TASK END without its TASK BEGIN"); inside = 0; print FNR "\t" text; next }' \
    '!inside { print FNR "\t" text }' \
    'END { if (!failed && inside) { printf "%s: a region has no TASK END\n", FILENAME > "/dev/stderr"; exit 2 } }' > "$tmp/given.awk"
  awk -f "$pipeline/markers.awk" -f "$tmp/given.awk" "$1"
}
given "$starter" > "$tmp/starter" || exit 2
given "$submitted" > "$tmp/submitted" || exit 2
cut -f2 "$tmp/starter" > "$tmp/a"; cut -f2 "$tmp/submitted" > "$tmp/b"
# diff's hunks: "L[,L]cR[,R]", "L[,L]aR[,R]" (lines R.. of the submission changed or added) and
# "L[,L]dR" (starter lines missing after the submission's line R), in positions of the lists.
diff "$tmp/a" "$tmp/b" | grep -E '^[0-9]' | awk -v name="$name" '
  NR == FNR { line[FNR] = $1; next }
  {
    op = $0; sub(/^[0-9,]*/, "", op); op = substr(op, 1, 1)
    right = $0; sub(/^[0-9,]*[acd]/, "", right)
    n = split(right, r, ","); from = r[1]; to = (n > 1 ? r[2] : r[1])
    if (op == "d") { missing++; after = (from > 0 ? line[from] : 0); gone = gone (gone == "" ? "" : ", ") "after line " after; next }
    for (i = from; i <= to; i++) { changed++; if (i == from) span = line[i]; else if (line[i] != prev + 1) { list = list (list == "" ? "" : ", ") range; span = line[i] } prev = line[i]; range = (span == prev ? span : span "-" prev) }
    list = list (list == "" ? "" : ", ") range; span = ""
  }
  END {
    if (changed == 0 && missing == 0) exit
    s = name ": "
    if (changed > 0) s = s (changed > 1 ? "lines " list " lie outside the task regions and differ" : "line " list " lies outside the task regions and differs") " from the starter'"'"'s"
    if (missing > 0) s = s (changed > 0 ? "; and " : "") "lines of the starter'"'"'s given code are missing " gone
    print s "; that is given code, so the grade compiled the starter'"'"'s lines in its place. Put what you need in a task region (each task file has one for your own includes and helpers)."
  }' "$tmp/submitted" -
