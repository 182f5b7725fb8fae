// The grade's report: the results of the checks as report.md (for the student) and report.json
// (format 1, for tools), written whole into a folder that replaces the previous report in one
// rename. Everything a submission can put into a string arrives as valid UTF-8.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "grading/grader/checkfile.h"
#include "grading/grader/diagnose.h"
#include "grading/grader/judge.h"
#include "grading/grader/rubric.h"

struct CheckResult {
  const Check* check = nullptr;
  bool passed = false;
  std::string reason;       // why the run itself failed ("crashed: SIGSEGV"), or ""
  std::string notCompiled;  // the task file the check needs that does not compile, or ""
  std::vector<Failure> failures;
  std::string frame;        // report-relative PNG of the failed run's last frame, or ""
  std::string confinement;  // the level the run had (sandbox.h); "" if it did not run (null in report.json)
  std::string build;        // what the programs it ran were built from (grade.cpp's Build::about)
  double seconds = 0;
  bool timedOut = false;
  std::vector<Diagnosis> diagnoses;  // the seeded mistakes whose results on this check these are
};

struct GradeReport {
  std::vector<CheckResult> results;             // every check, in the order they ran
  std::map<std::string, std::string> notBuilt;  // task file -> its first compiler error
  bool confined = true;
  bool identityOnly = false;        // confined by identity only (the sandbox's uid level): no private view
  bool publicOnly = false;          // no check of a private folder was run (a student's make check)
  std::string couldSee;             // what the programs under test could see ("" : the level's own words)
  std::vector<std::string> notes;   // said at the top of the report (grade.sh: files it could not separate by task)
  std::string graderError;          // the grader's own failure, when it stopped before the end; else ""
  Rubric rubric = builtInRubric();  // the points of each part (every check's part is one of its parts)
};

// text with every byte that is not part of well-formed UTF-8 (a stray continuation byte, an
// overlong form, a surrogate, a code point above U+10FFFF, a sequence cut short) written as the
// four characters \xNN (NN: the byte in upper-case hex). Valid text comes back unchanged.
std::string validUtf8(const std::string& text);

// One line of Markdown that shows text as it is: validUtf8, line breaks as spaces, other control
// characters as '?', and the nine characters \ ` * _ [ ] < > | escaped with a backslash, so that
// what a submission prints cannot open a table row, a link, code, emphasis or HTML.
std::string escapeMarkdown(const std::string& text);

// A part's points are shared equally by its checks: a check's share is points / total, and the
// part scores points * passed / total (0 when none of its checks ran). A task scores its parts' sum.
struct PartScore {
  const RubricPart* part = nullptr;
  int passed = 0, total = 0;
  double score = 0;
  double share() const { return total > 0 ? part->points / total : 0.0; }  // one check's points
};
struct TaskScore {
  double weight = 0;  // the rubric's points for the task
  int passed = 0, total = 0;
  double score = 0;
};
struct Summary {
  std::vector<PartScore> parts;  // the rubric's, in its order
  TaskScore tasks[5];            // 1..4
  double score = 0;
  const PartScore& partOf(const Check& check) const;
};
Summary summarize(const std::vector<CheckResult>& results, const Rubric& rubric);

std::string reportJson(const GradeReport& report);  // pretty-printed, valid UTF-8
std::string reportMarkdown(const GradeReport& report);

// A report folder written whole. Files go into a new folder beside `path` (".NAME.tmp-XXXXXX");
// commit() writes report.json and report.md there and puts the folder in place of `path`
// (swapped in one renameat2(RENAME_EXCHANGE) on Linux, else two renames), then removes the
// previous folder: no file of an earlier report survives, and a reader of `path` sees the old
// report or the new one. Without commit() the destructor removes the temporary folder.
// Errors: std::runtime_error naming the folder.
// closed (the uid level, where the programs under test are "others" to every file): the previous
// report folder is locked (lockDownForSandbox) and the new one stays closed to others: 0711 while the
// runs may need to pass through it (--work inside it), its files written 0600 (keepFromOthers), and
// 0700 once committed.
class ReportFolder {
public:
  explicit ReportFolder(const std::string& path, bool closed = false);
  ~ReportFolder();
  ReportFolder(const ReportFolder&) = delete;
  ReportFolder& operator=(const ReportFolder&) = delete;

  const std::string& staging() const { return staging_; }  // where the report's files go until commit()
  const std::string& path() const { return path_; }
  void commit(const GradeReport& report);
  void keepFromOthers(const std::string& file) const;  // a file written into staging(): 0600 when closed

private:
  std::string path_, staging_;
  bool closed_ = false;
};

// What the programs under test could see at each level, in the report's words.
std::string couldSeeAt(const GradeReport& report);
