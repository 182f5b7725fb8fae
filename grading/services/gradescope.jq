# asst4-grade's report.json -> Gradescope's results.json: one test per check (its part's points
# shared among the part's checks, grading/checks/rubric.txt), public checks visible, private ones after the due date, a
# visible test per task file that does not compile; the score is the report's. With $error set
# (the input is then null): score 0 and the error as the output.
# Arguments: --arg error TEXT --arg notes TEXT --argjson seconds N. Called by grade-submission.sh.
include "common";

if $error != "" then
  {score: 0, execution_time: $seconds, stdout_visibility: "hidden",
   output: ("Not graded: " + $error + (if $notes != "" then "\n" + $notes else "" end)), tests: []}
else
  task_table as $tasks
  | {score: (.score // 0),
     execution_time: $seconds,
     output: (summary_text + "\n" + (if $notes != "" then $notes + "\n" else "" end)
              + "Private checks show their results after the due date."),
     output_format: "text",
     stdout_visibility: "hidden",
     tests: (
       [.compile_errors[]? | {name: "\(.file) compiles", score: 0, max_score: 0, status: "failed",
                              output: .error, visibility: "visible"}]
       + [.checks // [] | to_entries[] | .key as $i | .value
          | check_max($tasks) as $max
          | {name: "Task \(.task) \(.part // ""): \(.name)",
             number: "\(.task).\($i + 1)",
             score: (if .passed then $max else 0 end),
             max_score: $max,
             status: (if .passed then "passed" else "failed" end),
             output: check_text,
             tags: ["task \(.task)", "part \(.part // "")", (if .public then "public" else "private" end)],
             visibility: (if .public then "visible" else "after_due_date" end)}])}
end
