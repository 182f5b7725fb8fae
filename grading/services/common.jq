# Shared by gradescope.jq and prairielearn.jq: reading asst4-grade's report.json (grading/instructor/grading.md)
# defensively, so that a field it lacks gives a plain default instead of an error.

# Rounded to one decimal; as text.
def round1: (. * 10 | round) / 10;
def dec1: round1 | tostring;

# The confinement the programs under test had: the report's own word, else its older yes/no.
# A check that never ran (its build did not compile, or the time budget was spent) has none: null.
def confinement:
  if (.confinement | type) == "string" then .confinement
  elif ([.checks[]? | .confinement | strings] | length) > 0 then [.checks[] | .confinement | strings] | unique | join(", ")
  elif ((.checks // []) | length) > 0 then "no check ran"
  elif .confined == true then "confined"
  elif .confined == false then "none"
  else "unknown" end;

# {"1": {weight, passed, total, score}, ...} from the report's task table.
def task_table: [.tasks[]? | {key: (.task | tostring), value: .}] | from_entries;

# {"accumulator": {part, task, what, points, passed, total, score}, ...} from the report's parts.
def part_table: [.parts[]? | {key: .part, value: .}] | from_entries;

# A check's share of the 100 points: its part's points shared among the part's checks (the
# report's max_points); from a report without parts, its task's weight shared among the task's checks.
def check_max($tasks): if (.max_points | type) == "number" then .max_points
  else ($tasks[.task | tostring] // {}) as $t
  | if ($t.total // 0) > 0 then ($t.weight // 0) / $t.total else 0 end end;

# What a check expected and saw, as plain text.
def check_text:
  [ (.what // "" | select(. != "")),
    (if .passed then "passed" else "FAILED" end),
    (.reason // "" | select(. != "")),
    (.failures[]? | "line \(.line // "?"), \(.expectation // ""): expected \(.expected // "?"); seen \(.seen // "?")"),
    (.diagnoses[]? | "This is what happens when \(.what // "?") (see the handout's \"\(.handout // "?")\")"),
    (.frame // empty | strings | "the frame it saw: \(.) in the grader's report") ]
  | join("\n");

# The per-task table and the files that did not compile, as plain text.
def summary_text:
  task_table as $tasks
  | ["Score: \(.score // 0 | dec1) / 100"
       + (if .public_only == true then " from the public checks only" else "" end),
     (.notes[]? | strings | "", "Note: \(.)"),
     "",
     ($tasks | to_entries[] | .value
      | "Task \(.task) (weight \(.weight)): \(.passed) of \(.total) checks passed, \(.score // 0 | dec1) points"),
     (.parts[]? | "  Task \(.task), \(.part): \(.score // 0 | dec1) of \(.points) points (\(.passed) of \(.total) checks passed)"),
     (if (.compile_errors // []) | length > 0 then "", "Files that do not compile:" else empty end),
     (.compile_errors[]? | "  \(.file): \(.error)"),
     "",
     "The programs under test ran with confinement: \(confinement)."
       + (if (.could_see | type) == "string" then " They could see \(.could_see)." else "" end)]
  | join("\n");
