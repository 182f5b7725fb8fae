// Batch runs (see batch.h).
#include "front/headless/batch.h"

#include <chrono>
#include <filesystem>
#include <map>
#include <ostream>
#include <sstream>

#include "app/files/fileio.h"
#include "front/headless/batchsummary.h"
#include "front/headless/offscreen_run.h"
#include "app/platform/platform.h"

namespace fs = std::filesystem;

namespace {

// One script of the batch: its run, then its logs in its folder. Returns its summary line.
BatchScriptLine runOne(const BatchOptions& options, const std::string& script, const std::string& name, RunGl& gl) {
  BatchScriptLine line;
  line.script = name;
  const auto start = std::chrono::steady_clock::now();
  try {
    RunOptions run = options.each;
    run.script = script;
    run.outDir = (fs::path(options.outDir) / name).string();
    run.reservedNames = {kBatchStdoutName, kBatchStderrName};
    std::ostringstream out, err;
    const RunResult result = runHeadless(run, gl, out, err);
    const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
    line.status = batchStatusOfExit(result.status);
    line.milliseconds = elapsed.count();
    line.problem = result.problem.substr(0, result.problem.find('\n'));  // one line
    line.failures = result.failures;
    std::error_code ignored;
    fs::create_directories(run.outDir, ignored);  // a bad script made none; writeFileAtomic names the problem
    writeFileAtomic((fs::path(run.outDir) / kBatchStdoutName).string(), out.str(), FileSync::NoWait);
    writeFileAtomic((fs::path(run.outDir) / kBatchStderrName).string(), err.str(), FileSync::NoWait);
  } catch (const std::exception& e) {  // the run itself threw, or the logs could not be written
    const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
    line.status = BatchStatus::Error;
    line.milliseconds = elapsed.count();
    line.problem = e.what();
  }
  return line;
}

// How many scripts ended with each exit status.
struct StatusCounts {
  int passed = 0, failed = 0, runtimeErrors = 0, badInput = 0;
  void add(BatchStatus status) {
    if (status == BatchStatus::Passed)
      ++passed;
    else if (status == BatchStatus::Failed)
      ++failed;
    else if (status == BatchStatus::BadInput)
      ++badInput;
    else
      ++runtimeErrors;
  }
  int batchStatus() const {
    if (badInput > 0) return kExitBadInput;
    if (runtimeErrors > 0) return kExitRuntimeError;
    return failed > 0 ? kExitExpectationFailed : kExitOk;
  }
};

}  // namespace

std::vector<std::string> batchFolderNames(const std::vector<std::string>& scripts, std::string& problem) {
  std::vector<std::string> names;
  std::map<std::string, std::string> byName;
  if (scripts.empty()) problem = "--batch needs at least one script";
  for (const std::string& script : scripts) {
    const std::string name = fs::path(script).stem().string();
    if (script == "-")
      problem = "--batch reads scripts from files, not stdin ('-')";
    else if (name.empty() || name == "." || name == "..")
      problem = "--batch: '" + script + "' names no script file";
    else if (byName.count(name))
      problem = "--batch: '" + byName[name] + "' and '" + script + "' would both write into the folder '" + name + "'";
    if (!problem.empty()) return {};
    byName[name] = script;
    names.push_back(name);
  }
  return names;
}

int runBatch(const BatchOptions& options, std::ostream& summary, std::ostream& err) {
  std::string problem;
  const std::vector<std::string> names = batchFolderNames(options.scripts, problem);
  if (!problem.empty()) {
    err << "asst4-headless: " << problem << '\n';
    return kExitBadInput;
  }
  std::error_code error;
  fs::create_directories(options.outDir, error);
  if (error) {
    err << "asst4-headless: cannot make --out-dir '" << options.outDir << "': " << error.message() << '\n';
    return kExitRuntimeError;
  }
  // The scripts' outputs do not wait for the disk (fileio.h); the setting before comes back after.
  struct NoWait {
    bool before = setOutputsWaitForDisk(false);
    ~NoWait() { setOutputsWaitForDisk(before); }
  } noWait;
  OffscreenRunGl gl;
  StatusCounts counts;
  BatchTotalLine total;
  total.scripts = static_cast<int>(options.scripts.size());
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < options.scripts.size(); ++i) {
    const BatchScriptLine line = runOne(options, options.scripts[i], names[i], gl);
    counts.add(line.status);
    summary << batchLineText(line) << '\n' << std::flush;
    if (platform::stopRequested()) {  // the script it stopped wrote its state; the others do not run
      total.stopped = true;
      total.signal = platform::stopSignalName(platform::stopSignal());
      total.after = static_cast<int>(i + 1);
      summary << batchLineText(total) << '\n';
      return 128 + platform::stopSignal();
    }
  }
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  total.passed = counts.passed;
  total.failed = counts.failed;
  total.errors = counts.runtimeErrors + counts.badInput;
  total.seconds = elapsed.count();
  summary << batchLineText(total) << '\n';
  return counts.batchStatus();
}
