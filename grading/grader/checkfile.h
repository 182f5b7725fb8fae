// A grading check (grading/instructor/grading.md): a headless event script with expectations in the syntax of
// docs/headless.md, or a list of API probe calls, plus a header saying which task it belongs to and
// which tasks' code it runs. Pure text processing: no GL, no student code.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

enum class CheckExpectKind { Picked, Eye, Mode, State, Image, Accum, Robot };

struct Expectation {
  CheckExpectKind kind = CheckExpectKind::Picked;
  int line = 0;                     // in the check file, 1-based
  std::string text;                 // the line as written, for the report
  std::string value;                // Picked/Eye/Mode: the name; State/Image: the reference's file name
  double tolerance = -1;            // State: translation; Image: the fraction of pixels; -1 = default
  double angleTolerance = -1;       // State: degrees; -1 = default
  std::string source, destination;  // Accum: getPathAccumRbt(source, destination, offset)
  int offset = 0;
};

struct Check {
  std::string name;  // the file name without .check
  std::string path;
  int task = 0;                      // 1..4
  std::string part;                  // the rubric's part it counts for (`# part:`; rubric.h fills it in if absent)
  bool isPublic = false;             // from the folder it was found in
  std::string what;                  // one line for the report
  std::vector<int> needs;            // the tasks whose code its run goes through, its own among them
  std::vector<std::string> options;  // for asst4-headless, e.g. --size 700x400 --shaders gl2
  std::string probe;                 // non-empty: an API probe (asst4-probe PROBE) instead of a script
  double timeoutSeconds = 10;
  std::vector<std::string> limits;       // NAME=VALUE for the run (grading/grader/run.h), e.g. memory=1G
  std::vector<std::string> scriptLines;  // events, with "" where a header or expectation was
  std::vector<Expectation> expectations;
};

struct CheckError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parses one check file (text already read), its expect lines with the headless runner's own parser
// (session/replay/script.h: parseScriptLine); throws CheckError "PATH:LINE: ..." for a bad header or
// expectation. Events are not parsed here: the program under test parses them.
Check parseCheck(const std::string& text, const std::string& path, bool isPublic);

// The script the program under test replays: the events, with each expectation replaced by a
// `state expect-N.json` or `screenshot expect-N.png` line (N = its index) and a final
// `screenshot final.png`. With forReference, expectations of state and image write the
// reference's files under their own names instead, and the others write nothing.
std::string childScript(const Check& check, bool forReference);

// The output file expectation i reads in the run's folder.
std::string outputFile(const Check& check, size_t i);

// Every *.check file in folder, sorted by name.
std::vector<Check> loadChecks(const std::string& folder, bool isPublic);
