# Task regions (grading/instructor/grading.md), by the grammar of markers.awk:
#   awk -f markers.awk -f regions.awk FILE                 FILE's starter version: every region's
#       reference code replaced by its starter text (the //| lines without "//|" and one space)
#   awk -f markers.awk -f regions.awk -v output=tasks FILE  the tasks FILE has regions of, one a line
#   awk -f markers.awk -f regions.awk -v output=labels FILE every line of FILE after a label and a
#       tab: "out" (outside the regions), "begin N", "reference N", "divide N" (the STARTER line),
#       "starter N" (a //| line, without "//|" and one space) or "end N"
# Malformed nesting is an error (exit 2) naming the file and line, so a broken marker never ships.
# Plain POSIX awk.
function fail(msg) { printf "%s:%d: %s\n", FILENAME, FNR, msg > "/dev/stderr"; failed = 1; exit 2 }
function emit(label, text) {
  if (output == "labels") print label "\t" text
  else if (output == "" && label !~ /^(reference|divide) /) print text
}
{ m = marker($0) }
m == "begin" {
  if (state != "") fail("TASK BEGIN inside a region that began on line " begun)
  state = "reference"; task = marker_task; begun = FNR
  if (output == "tasks" && !(task in listed)) { listed[task] = 1; print task }
  emit("begin " task, $0); next
}
m == "starter" {
  if (state != "reference" || marker_task != task) fail("TASK STARTER without a TASK BEGIN before it")
  state = "starter"; emit("divide " task, $0); next
}
m == "end" {
  if (state != "starter" || marker_task != task) fail("TASK END without a TASK STARTER before it")
  state = ""; emit("end " task, $0); next
}
state == "reference" { emit("reference " task, $0); next }
state == "starter" {
  if ($0 !~ /^\/\/\|/) fail("a starter line must begin with //| in column 1")
  line = substr($0, 4); if (substr(line, 1, 1) == " ") line = substr(line, 2)
  emit("starter " task, line); next
}
{ emit("out", $0) }
END { if (!failed && state != "") { printf "%s: region begun on line %d has no TASK END\n", FILENAME, begun > "/dev/stderr"; exit 2 } }
