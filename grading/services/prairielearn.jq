# asst4-grade's report.json -> PrairieLearn's /grade/results/results.json: score 0..1, a message with
# the per-task and per-part table, public checks one test each (points: the part's points shared
# among its checks, grading/checks/rubric.txt), and one test per part for its private checks that says how many passed and nothing else
# (PrairieLearn shows every test at once, and private checks stay private). A task file that does
# not compile is a test of its own. With $error set (the input is then null): not gradable, so
# the student loses no attempt. Arguments: --arg error TEXT --arg notes TEXT --argjson seconds N.
include "common";

if $error != "" then
  {gradable: false, message: ("Not graded: " + $error + (if $notes != "" then "\n" + $notes else "" end)),
   tests: []}
else
  task_table as $tasks
  | . as $report
  | {gradable: true,
     score: ((.score // 0) / 100),
     message: (summary_text + (if $notes != "" then "\n" + $notes else "" end)),
     tests: (
       [.compile_errors[]? | {name: "\(.file) compiles", points: 0, max_points: 0, output: .error}]
       + [.checks[]? | select(.public) | check_max($tasks) as $max
          | {name: "Task \(.task) \(.part // ""): \(.name)", description: (.what // ""),
             points: (if .passed then $max else 0 end), max_points: $max, output: check_text}]
       + [($report.parts // [range(1; 5) | {task: ., part: null}])[] as $part
          | [$report.checks[]? | select(.public | not) | select(.task == $part.task)
             | select($part.part == null or .part == $part.part)]
          | select(length > 0)
          | {name: "Task \($part.task)\(if $part.part then " " + $part.part else "" end): private checks",
             description: "checks whose details are not shown",
             points: (map(select(.passed) | check_max($tasks)) | add // 0),
             max_points: (map(check_max($tasks)) | add),
             output: "\(map(select(.passed)) | length) of \(length) passed"}])}
end
