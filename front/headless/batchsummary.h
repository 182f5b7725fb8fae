// The summary a batch run (asst4-headless --batch, batch.h) prints on stdout: JSON lines, one object
// per script as it finishes, then one for the batch (docs/headless.md, "Batch runs"). The one
// definition of the status words, written by the batch and read back by the grader (grading/grader/grade.cpp),
// which links this and nothing else of the runner: no GL, no App.
#pragma once

#include <optional>
#include <string>
#include <vector>

// How a script of a batch ended: the exit status the script run alone would have had.
enum class BatchStatus { Passed, Failed, Error, BadInput, Stopped };

// "passed", "failed", "error", "bad-input", "stopped".
const char* batchStatusWord(BatchStatus status);
// The status a run's exit status means (session/replay/exitstatus.h): 0 passed, 3 failed, 2 bad input, above
// 128 stopped by a signal, anything else an error.
BatchStatus batchStatusOfExit(int exitStatus);
// The exit status a script with this status had alone; -1 for Stopped (128 + the signal's number).
int batchExitStatus(BatchStatus status);

// One script's object: {"script": NAME, "status": WORD, "ms": TIME, "problem": FIRST, "failures": N},
// "problem" and "failures" only for a script that did not pass.
struct BatchScriptLine {
  std::string script;  // the script's folder name (its file name without the extension)
  BatchStatus status = BatchStatus::Error;
  double milliseconds = 0;  // the run, to its last output (not the logs), to 0.1 ms
  std::string problem;      // its first failure or its error, one line; "" if it passed
  int failures = 0;         // how many expectations (and --strict checks) failed
};

// The batch's last object, once every script ran: {"batch": "done", "scripts": N, "passed": P,
// "failed": F, "errors": E, "seconds": T}; or, after a stop signal, {"batch": "stopped", "signal":
// "SIGTERM", "after": K, "scripts": N}.
struct BatchTotalLine {
  bool stopped = false;
  std::string signal;  // if stopped
  int scripts = 0, after = 0, passed = 0, failed = 0, errors = 0;
  double seconds = 0;
};

// Each as one line of JSON, with no newline; text that is not UTF-8 (a script's bytes quoted in a
// problem) is written as U+FFFD.
std::string batchLineText(const BatchScriptLine& line);
std::string batchLineText(const BatchTotalLine& line);

// The scripts' objects of a summary, in order. A script's stray output may share the summary's
// stdout: a line is read from its first `{"script":` on, and a line that holds no script's object
// (the batch's own, another program's text, a last line cut off by a crash) is passed over.
std::vector<BatchScriptLine> readBatchScriptLines(const std::string& summary);
// One line's script object, if it holds one (as readBatchScriptLines reads it).
std::optional<BatchScriptLine> readBatchScriptLine(const std::string& line);
