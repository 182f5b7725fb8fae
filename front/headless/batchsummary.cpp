// The batch summary's JSON lines (see batchsummary.h), with nlohmann-json.
#include "front/headless/batchsummary.h"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "session/replay/exitstatus.h"

using json = nlohmann::ordered_json;  // keys in the order written

namespace {

struct StatusWord {
  BatchStatus status;
  const char* word;
  int exitStatus;
};
constexpr StatusWord kStatusWords[] = {
    {BatchStatus::Passed, "passed", kExitOk},
    {BatchStatus::Failed, "failed", kExitExpectationFailed},
    {BatchStatus::Error, "error", kExitRuntimeError},
    {BatchStatus::BadInput, "bad-input", kExitBadInput},
    {BatchStatus::Stopped, "stopped", -1},
};

std::string oneLine(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

}  // namespace

const char* batchStatusWord(BatchStatus status) {
  for (const StatusWord& s : kStatusWords)
    if (s.status == status) return s.word;
  return "error";
}

BatchStatus batchStatusOfExit(int exitStatus) {
  if (exitStatus > 128) return BatchStatus::Stopped;
  for (const StatusWord& s : kStatusWords)
    if (s.exitStatus == exitStatus) return s.status;
  return BatchStatus::Error;
}

int batchExitStatus(BatchStatus status) {
  for (const StatusWord& s : kStatusWords)
    if (s.status == status) return s.exitStatus;
  return kExitRuntimeError;
}

std::string batchLineText(const BatchScriptLine& line) {
  json j = {{"script", line.script},
            {"status", batchStatusWord(line.status)},
            {"ms", std::round(line.milliseconds * 10) / 10}};
  if (line.status != BatchStatus::Passed) {
    j["problem"] = line.problem;
    j["failures"] = line.failures;
  }
  return oneLine(j);
}

std::string batchLineText(const BatchTotalLine& line) {
  if (line.stopped)
    return oneLine({{"batch", "stopped"}, {"signal", line.signal}, {"after", line.after}, {"scripts", line.scripts}});
  return oneLine({{"batch", "done"},
                  {"scripts", line.scripts},
                  {"passed", line.passed},
                  {"failed", line.failed},
                  {"errors", line.errors},
                  {"seconds", std::round(line.seconds * 100) / 100}});
}

std::optional<BatchScriptLine> readBatchScriptLine(const std::string& line) {
  const size_t start = line.find("{\"script\":");
  if (start == std::string::npos) return std::nullopt;
  const json j = json::parse(line.begin() + static_cast<std::ptrdiff_t>(start), line.end(), nullptr, false);
  if (!j.is_object() || !j.contains("script") || !j["script"].is_string() || !j.contains("status") ||
      !j["status"].is_string() || !j.contains("ms") || !j["ms"].is_number())
    return std::nullopt;
  BatchScriptLine read;
  const std::string word = j["status"].get<std::string>();
  const StatusWord* known = nullptr;
  for (const StatusWord& s : kStatusWords)
    if (word == s.word) known = &s;
  if (!known) return std::nullopt;
  read.status = known->status;
  read.script = j["script"].get<std::string>();
  read.milliseconds = j["ms"].get<double>();
  if (j.contains("problem") && j["problem"].is_string()) read.problem = j["problem"].get<std::string>();
  if (j.contains("failures") && j["failures"].is_number_integer()) read.failures = j["failures"].get<int>();
  return read;
}

std::vector<BatchScriptLine> readBatchScriptLines(const std::string& summary) {
  std::vector<BatchScriptLine> lines;
  std::istringstream in(summary);
  for (std::string line; std::getline(in, line);)
    if (std::optional<BatchScriptLine> read = readBatchScriptLine(line)) lines.push_back(std::move(*read));
  return lines;
}
