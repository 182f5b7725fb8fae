# Task regions (grading/instructor/grading.md) mixed from two versions of one task file: prints INTO with the
# body of every region of the tasks in TASKS replaced by the body of the same region in FROM.
#   awk -v tasks="1 3" [-v lines=1|from] [-v fromname=NAME] -f markers.awk -f splice.awk FROM INTO
# With lines=1, a `#line` directive after each replaced region keeps INTO's line numbers for the
# compiler's messages. With lines=from, `#line` directives give every line FROM's numbers instead:
# a replaced region's body its own lines in FROM, and what follows each region (replaced or not)
# the lines after that region's END in FROM (the grader puts a submission's regions into the
# reference's file and reports in the submission's lines). fromname names FROM in the messages
# (default: its path).
# A region is known by its task and its place among that task's regions of the file (the second
# TASK 1 region, ...); its body is what lies between its BEGIN and END lines, without a STARTER
# part (in the reference's form, the lines between BEGIN and STARTER). Everything outside the
# regions, and the regions of the other tasks, are INTO's. Plain POSIX awk.
# Exit 3 (with a message naming the file and the region) when a region of TASKS is missing from
# either file or the markers are malformed: the caller then uses INTO as it is.
function fail(msg) { printf "%s:%d: %s\n", FILENAME, FNR, msg > "/dev/stderr"; failed = 1; exit 3 }
BEGIN {
  if (fromname == "") fromname = ARGV[1]
  n = split(tasks, list, " ")
  for (i = 1; i <= n; i++) chosen[list[i]] = 1
}
FNR == 1 { file++; state = ""; for (t = 1; t <= 4; t++) seen[t] = 0 }
{
  m = marker($0); task = marker_task
  if (m == "begin") {
    if (state != "") fail("TASK BEGIN inside a region that began on line " begun)
    state = "body"; begun = FNR; region = task ":" (++seen[task]); current = task
  } else if (m == "starter") {
    if (state != "body" || task != current) fail("TASK STARTER outside its region")
    state = "starter"
  } else if (m == "end") {
    if (state == "" || task != current) fail("TASK END without its TASK BEGIN")
    state = ""
  }
}
file == 1 {
  if (m == "begin") { found[region] = 1; body[region] = ""; fromBegin[region] = FNR }
  if (m == "end") fromEnd[region] = FNR
  else if (state == "body" && m == "") body[region] = body[region] $0 "\n"
  next
}
{
  if (m == "begin") {
    print
    if (current in chosen) {
      if (!(region in found)) fail("region TASK " current " number " seen[current] " is not in " fromname)
      if (lines == "from") print "#line " (fromBegin[region] + 1)
      printf "%s", body[region]
      used[region] = 1
    }
    next
  }
  if (m == "end") {
    print
    if (lines == "from") { if (region in fromEnd) print "#line " (fromEnd[region] + 1) }
    else if (lines && current in chosen) print "#line " (FNR + 1)
    next
  }
  if (state != "" && current in chosen) next
  print
}
END {
  if (failed) exit 3
  if (file != 2) { print "splice.awk: usage: awk -v tasks=\"N ...\" -f markers.awk -f splice.awk FROM INTO" > "/dev/stderr"; exit 3 }
  if (state != "") { printf "%s: region begun on line %d has no TASK END\n", FILENAME, begun > "/dev/stderr"; exit 3 }
  for (r in found) {
    split(r, part, ":")
    if ((part[1] in chosen) && !(r in used)) { printf "%s: %s's region TASK %s number %s is missing\n", FILENAME, fromname, part[1], part[2] > "/dev/stderr"; exit 3 }
  }
}
