// The rubric (grading/checks/rubric.txt): each task's points split into the handout's parts, which
// the instructor edits. A check counts for one part (its `# part:` header); a part's points are
// shared equally by its checks. Pure text processing, like checkfile.h.
#pragma once

#include <string>
#include <vector>

#include "grading/grader/checkfile.h"

struct RubricPart {
  std::string name;  // a word: letters, digits, '-' (the checks' `# part:` value)
  int task = 0;      // 1..4
  double points = 0;
  std::string standIns;  // the parts the harness does in its checks' runs (--stand-in), "" for none
  std::string what;      // the handout's words for it, for the report
};

struct Rubric {
  std::vector<RubricPart> parts;  // in the file's order, each task's parts together
  std::string source;             // the file it was read from, or "" for the built-in one

  const RubricPart* find(const std::string& name) const;  // nullptr when it has no such part
  double taskPoints(int task) const;                      // the sum of the task's parts
  std::vector<const RubricPart*> partsOf(int task) const;
};

// The rubric of the handout's weights (20, 35, 35, 10), one part per task named "taskN", for
// check folders that come without a rubric (tests).
Rubric builtInRubric();

// Parses rubric text; throws CheckError "PATH:LINE: ..." for a malformed line, a part named twice,
// a task without parts, or points that do not add up to 100. Each line:
//   part NAME TASK POINTS STAND-INS WHAT...
// with '#' starting a comment line; STAND-INS is a comma-separated list of the stand-ins of
// app/oracle/standin.h (eye, view, draw, accumulator) or "-" for none.
Rubric parseRubric(const std::string& text, const std::string& path);
Rubric loadRubric(const std::string& path);

// Gives each check its part: the `# part:` it names (which must be one of its task's parts in the
// rubric), or the task's only part when it names none; a script check gets its part's stand-ins as
// `--stand-in LIST` after its options. Throws CheckError naming the check's file.
// With everyPartChecked, a part that no check counts for is an error too (a full grade).
void assignParts(const Rubric& rubric, std::vector<Check>& checks, bool everyPartChecked);
