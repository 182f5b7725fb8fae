#!/bin/sh
# The starter's stubs teach without answering: no statement of a region's reference code appears
# anywhere in that region's starter text, its code or its comments. Statements are compared with
# whitespace collapsed, ';' and a leading 'return' dropped. Not counted: signatures (what precedes
# a '{'), braces, trivial returns (true, false, nullptr, {}, RigTForm()), '(void)x' casts, and the
# delegations to drawer_ that the course's own skeleton gives ("Just call its respective methods").
# The regions are read through regions.awk's labels (the one parser of the markers).
# Usage: starter_answers_test.sh SOURCE_DIR. Relies on sh and POSIX awk.
set -eu
src=$1
status=0
for file in $(cat "$src/grading/task-files.txt"); do
  awk -f "$src/grading/pipeline/markers.awk" -f "$src/grading/pipeline/regions.awk" -v output=labels "$src/$file" |
  awk -v file="$file" '
    function flush_statements(text,   n, parts, i, s) {
      # Split at braces: a fragment followed by "{" is a signature or a control head.
      gsub(/\{/, "{\n", text); gsub(/\}/, "\n}\n", text); gsub(/;/, ";\n", text)
      n = split(text, parts, "\n")
      for (i = 1; i <= n; i++) {
        s = parts[i]
        if (s ~ /\{$/) continue                      # a signature or a control head
        gsub(/;/, "", s); gsub(/[ \t]+/, " ", s); sub(/^ /, "", s); sub(/ $/, "", s)
        sub(/^return /, "", s); sub(/^return$/, "", s)
        if (s == "" || s == "}" || s ~ /^(true|false|nullptr|NULL|\{\}|RigTForm\(\)|0)$/) continue
        if (s !~ /[A-Za-z0-9]/) continue                # punctuation left between braces
        if (s ~ /^\(void\)[A-Za-z_][A-Za-z_0-9]*$/) continue
        if (s ~ /^drawer_\.(visit|postVisit)\(node\)$/) continue
        refs[++count] = s
      }
    }
    function check_starter(text,   i) {
      gsub(/;/, "", text); gsub(/[ \t\n]+/, " ", text)
      for (i = 1; i <= count; i++)
        if (index(text, refs[i]) > 0) {
          printf "%s: region %d (%s): the starter text writes the reference statement: %s\n", file, region, title, refs[i]
          bad = 1
        }
    }
    function strip_comment(line) { sub(/\/\/.*$/, "", line); return line }
    { label = $0; sub(/\t.*/, "", label); text = substr($0, length(label) + 2) }
    label ~ /^begin / { region++; title = text; sub(/^[ \t]*\/\/ /, "", title); body = ""; count = 0; next }
    label ~ /^divide / { flush_statements(body); body = ""; next }
    label ~ /^end / { check_starter(body); next }
    label ~ /^reference / { body = body " " strip_comment(text) "\n"; next }
    label ~ /^starter / { gsub(/\/\/+/, " ", text); body = body " " text "\n"; next }
    END { if (region == 0) { printf "%s: no task regions\n", file; exit 1 } exit bad }
  ' || status=1
done
[ $status -eq 0 ] && echo "no starter text repeats a statement of its region's reference code"
exit $status
