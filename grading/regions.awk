# Task regions (see grading/README.md): prints a source file with every region's reference code
# replaced by its starter text. Plain POSIX awk. A region is
#   // TASK N BEGIN: title      (kept)
#   reference lines             (dropped)
#   // TASK N STARTER           (dropped)
#   //| starter line            (kept without the leading "//|" and one space)
#   // TASK N END               (kept)
# Malformed nesting is an error (exit 2) naming the file and line, so a broken marker never ships.
function fail(msg) { printf "%s:%d: %s\n", FILENAME, FNR, msg > "/dev/stderr"; failed = 1; exit 2 }
/^[ \t]*\/\/ TASK [1-4] BEGIN: / {
  if (state != "") fail("TASK BEGIN inside a region that began on line " begun)
  state = "reference"; begun = FNR; print; next
}
/^[ \t]*\/\/ TASK [1-4] STARTER[ \t]*$/ {
  if (state != "reference") fail("TASK STARTER without a TASK BEGIN before it")
  state = "starter"; next
}
/^[ \t]*\/\/ TASK [1-4] END[ \t]*$/ {
  if (state != "starter") fail("TASK END without a TASK STARTER before it")
  state = ""; print; next
}
/^[ \t]*\/\/ TASK [1-4] / { fail("unknown task marker (BEGIN: title, STARTER or END): " $0) }
state == "reference" { next }
state == "starter" {
  if ($0 !~ /^\/\/\|/) fail("a starter line must begin with //| in column 1")
  line = substr($0, 4); if (substr(line, 1, 1) == " ") line = substr(line, 2)
  print line; next
}
{ print }
END { if (!failed && state != "") { printf "%s: region begun on line %d has no TASK END\n", FILENAME, begun > "/dev/stderr"; exit 2 } }
