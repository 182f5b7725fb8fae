# The TASK markers' grammar, the one parser of it: regions.awk and splice.awk are run with this
# file first (awk -f markers.awk -f regions.awk ...), and every other reader of the regions (the
# grader's scripts, the tests) reads regions.awk's output. In a task file a region is
#   // TASK N BEGIN: title      the region's first line (N is 1 to 4; leading blanks allowed)
#   reference lines             the reference's code
#   // TASK N STARTER           (optional in a submission, which has only the starter's text)
#   //| starter line            the starter's text, in column 1
#   // TASK N END               the region's last line
# marker(LINE) returns "begin", "starter", "end" or "" (not a marker), and sets marker_task to N;
# any other line that starts like a marker is an error, reported with the includer's fail(MSG).
function marker(line) {
  if (line !~ /^[ \t]*\/\/ TASK [1-4] /) return ""
  marker_task = substr(line, index(line, "TASK ") + 5, 1)
  if (line ~ /^[ \t]*\/\/ TASK [1-4] BEGIN: /) return "begin"
  if (line ~ /^[ \t]*\/\/ TASK [1-4] STARTER[ \t]*$/) return "starter"
  if (line ~ /^[ \t]*\/\/ TASK [1-4] END[ \t]*$/) return "end"
  fail("unknown task marker (BEGIN: title, STARTER or END): " line)
  return ""
}
