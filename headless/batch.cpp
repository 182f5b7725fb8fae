// Batch runs (see batch.h).
#include "headless/batch.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <ostream>
#include <sstream>

#include "files/image.h"
#include "headless/offscreen_run.h"
#include "platform/platform.h"

namespace fs = std::filesystem;

namespace {

const char* statusWord(int status) {
  switch (status) {
    case kExitOk: return "passed";
    case kExitExpectationFailed: return "failed";
    case kExitBadInput: return "bad-input";
    default: return status > 128 ? "stopped" : "error";
  }
}

std::string milliseconds(double ms) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f ms", ms);
  return text;
}

// One script of the batch: its run, then its logs in its folder. Returns the summary line.
std::string runOne(const BatchOptions& options, const std::string& script, const std::string& name, RunGl& gl,
                   RunResult& result) {
  RunOptions run = options.each;
  run.script = script;
  run.outDir = (fs::path(options.outDir) / name).string();
  run.reservedNames = {kBatchStdoutName, kBatchStderrName};
  std::ostringstream out, err;
  const auto start = std::chrono::steady_clock::now();
  result = runHeadless(run, gl, out, err);
  const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
  std::error_code ignored;
  fs::create_directories(run.outDir, ignored);  // a bad script made none; writeFileAtomic names the problem
  writeFileAtomic((fs::path(run.outDir) / kBatchStdoutName).string(), out.str(), FileSync::NoWait);
  writeFileAtomic((fs::path(run.outDir) / kBatchStderrName).string(), err.str(), FileSync::NoWait);
  std::string line = name + "  " + statusWord(result.status) + "  " + milliseconds(elapsed.count());
  if (!result.problem.empty()) line += "  " + result.problem.substr(0, result.problem.find('\n'));  // one line
  if (result.failures > 1) line += " (and " + std::to_string(result.failures - 1) + " more)";
  return line;
}

// How many scripts ended with each exit status.
struct StatusCounts {
  int passed = 0, failed = 0, runtimeErrors = 0, badInput = 0;
  void add(int status) {
    if (status == kExitOk) ++passed;
    else if (status == kExitExpectationFailed) ++failed;
    else if (status == kExitBadInput) ++badInput;
    else ++runtimeErrors;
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
    if (script == "-") problem = "--batch reads scripts from files, not stdin ('-')";
    else if (name.empty() || name == "." || name == "..") problem = "--batch: '" + script + "' names no script file";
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
  OffscreenRunGl gl;
  StatusCounts counts;
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < options.scripts.size(); ++i) {
    RunResult result;
    std::string line;
    try {
      line = runOne(options, options.scripts[i], names[i], gl, result);
    } catch (const std::exception& e) {  // the logs could not be written
      result.status = kExitRuntimeError;
      line = names[i] + "  error  " + e.what();
    }
    counts.add(result.status);
    summary << line << '\n' << std::flush;
    if (platform::stopRequested()) {  // the script it stopped wrote its state; the others do not run
      summary << "batch: stopped by " << platform::stopSignalName(platform::stopSignal()) << " after " << i + 1
              << " of " << options.scripts.size() << " scripts\n";
      return 128 + platform::stopSignal();
    }
  }
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  char total[32];
  std::snprintf(total, sizeof total, "%.2f s", elapsed.count());
  summary << "batch: " << options.scripts.size() << " scripts, " << counts.passed << " passed, " << counts.failed
          << " failed, " << counts.runtimeErrors + counts.badInput << " with errors, " << total << '\n';
  return counts.batchStatus();
}
