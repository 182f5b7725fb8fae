// Batch runs (asst4-headless --batch), through the real program as a child process: each script's
// outputs and logs are byte for byte those of the same script run alone, in any order; one
// script's keys (v, m, f, a, c, t, a pick) do not reach the next; one summary line per script, a
// JSON object, which the grader's reader reads back; the exit status says whether any failed; bad
// batch command lines exit 2. Relies on ASST4_HEADLESS from
// tests/CMakeLists.txt.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/app.h"
#include "front/headless/batchsummary.h"
#include "session/replay/exitstatus.h"
#include "session/statejson.h"
#include "support/window_pixel.h"
#include "support/test_files.h"
#include "support/test_process.h"

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // keys in the order the summary writes them

namespace {

const std::string kHeadless = ASST4_HEADLESS;

// Scripts that between them leave every kind of state behind: a pick, a drag, other eyes, the
// sky-sky mode, the solid shader, a hidden arcball, the ID views and triads, a resized window, a
// failed expectation, Esc, a runtime error and a malformed line.
std::map<std::string, std::string> variedScripts() {
  const Pixel elbow = partPixel("robot1/right-elbow"), torso = partPixel("robot2");
  std::map<std::string, std::string> scripts;
  scripts["pose"] = "key p\nclick left " + at(elbow) + "\ndrag left " + at(elbow) + " " + std::to_string(elbow.x + 30) +
                    " " + std::to_string(elbow.y + 25) +
                    "\nexpect picked robot1/right-elbow\nstate posed.json\n"
                    "key f\nkey a\nkey s\nscreenshot posed.png\n";
  scripts["eyes"] = "key m\nexpect mode sky-sky\nkey v\nkey v\nkey m\nexpect eye robot2\nkey p\nclick left " +
                    at(torso) + "\nscreenshot eyes.png\n";
  scripts["fresh"] =
      "expect eye sky\nexpect picked none\nexpect mode world-sky\nstate fresh.json\nscreenshot fresh.png\n";
  scripts["resized"] = "resize 300 200\nkey h\nscreenshot small.png\nstate small.json\n";
  scripts["views"] =
      "key c\nscreenshot raw-ids.png\nkey c\nmove 200 200\nscreenshot ids.png\nkey t\n"
      "screenshot ids-triads.png\n";
  scripts["failing"] = "expect eye robot1\nkey v\nexpect image ref.png\nstate after.json\n";
  scripts["esc"] = "key v\nkey Esc\nexpect eye sky\n";
  scripts["runtime"] = "key v\nscreenshot missing-folder/x.png\n";
  scripts["malformed"] = "key v\nclick left 1\n";
  return scripts;
}

// Every file under folder (relative path -> bytes); an absent folder is empty.
std::map<std::string, std::string> filesUnder(const fs::path& folder) {
  std::map<std::string, std::string> files;
  if (!fs::exists(folder)) return files;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file()) files[fs::relative(e.path(), folder).string()] = readWholeFile(e.path().string());
  return files;
}

struct BatchSession {
  TempDir dir;
  std::vector<std::string> write(const std::map<std::string, std::string>& scripts) const {
    std::vector<std::string> names;
    for (const auto& [name, text] : scripts) {
      writeWholeFile(dir.file(name + ".txt"), text);
      names.push_back(name + ".txt");
    }
    return names;
  }
  ProcessResult run(const std::vector<std::string>& args) const { return runProcess(kHeadless, args, dir.path()); }
  ProcessResult batch(const std::vector<std::string>& scripts, const std::string& outDir,
                      const std::vector<std::string>& extra = {}) const {
    std::vector<std::string> args{"--out-dir", outDir};
    args.insert(args.end(), extra.begin(), extra.end());
    args.push_back("--batch");
    args.insert(args.end(), scripts.begin(), scripts.end());
    return run(args);
  }
};

// Every line of a summary, each a JSON object (a failure for any other line).
std::vector<json> summaryObjects(const std::string& summary) {
  std::vector<json> objects;
  std::istringstream in(summary);
  for (std::string line; std::getline(in, line);) {
    json j = json::parse(line, nullptr, false);
    EXPECT_TRUE(j.is_object()) << "not a JSON object: " << line;
    if (j.is_object()) objects.push_back(std::move(j));
  }
  return objects;
}

// The summary's object for a script, or null if there is none.
json summaryLine(const std::string& summary, const std::string& name) {
  for (const json& j : summaryObjects(summary))
    if (j.value("script", "") == name) return j;
  return nullptr;
}

// The keys of a JSON object, in order.
std::vector<std::string> keysOf(const json& j) {
  std::vector<std::string> keys;
  for (auto it = j.begin(); j.is_object() && it != j.end(); ++it) keys.push_back(it.key());
  return keys;
}

}  // namespace

// Three folders with the same scripts and reference: a batch in order, a batch in reverse order,
// and each script alone, all into out/NAME (the logs name the paths they wrote).
TEST(Batch, EachScriptsOutputIsByteForByteItsOutputAlone) {
  const auto scripts = variedScripts();
  const std::vector<std::string> extra{"--strict", "--screenshot", "final.png", "--state-out", "final.json"};
  BatchSession forward, backward, alone;
  std::vector<std::string> names;
  for (const BatchSession* s : {&forward, &backward, &alone}) {
    ASSERT_EQ(s->run({"--screenshot", "ref.png"}).status, 0);  // "failing" expects this frame from robot1: it differs
    names = s->write(scripts);
  }
  const ProcessResult inOrder = forward.batch(names, "out", extra);
  EXPECT_EQ(inOrder.status, 2) << inOrder.out << inOrder.err;  // a malformed script is among them
  std::reverse(names.begin(), names.end());
  EXPECT_EQ(backward.batch(names, "out", extra).status, 2);

  for (const auto& [name, text] : scripts) {
    std::vector<std::string> args{"--script", name + ".txt", "--out-dir", "out/" + name};
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult run = alone.run(args);
    std::map<std::string, std::string> expected = filesUnder(alone.dir.file("out/" + name));
    expected["stdout.txt"] = run.out;
    expected["stderr.txt"] = run.err;
    for (const BatchSession* batch : {&forward, &backward}) {
      const char* which = batch == &forward ? "in order" : "reversed";
      const auto seen = filesUnder(batch->dir.file("out/" + name));
      std::set<std::string> expectedNames, seenNames;
      for (const auto& [file, bytes] : expected) expectedNames.insert(file);
      for (const auto& [file, bytes] : seen) seenNames.insert(file);
      EXPECT_EQ(seenNames, expectedNames) << which << ": " << name;
      for (const auto& [file, bytes] : expected) {
        const auto it = seen.find(file);
        if (it == seen.end()) continue;
        EXPECT_TRUE(it->second == bytes) << which << ": " << name << "/" << file << " differs from the run alone:\n"
                                         << it->second << "\nalone:\n"
                                         << bytes;
      }
    }
  }
  // The runs did what the scripts say (so "the same" is not "both empty").
  EXPECT_TRUE(fs::exists(forward.dir.file("out/pose/screenshot-0000.png")));
  EXPECT_TRUE(fs::exists(forward.dir.file("out/failing/expect-3-diff.png")));
  EXPECT_TRUE(contains(readWholeFile(forward.dir.file("out/resized/stdout.txt")), "Keys:"));
  EXPECT_TRUE(contains(readWholeFile(forward.dir.file("out/malformed/stderr.txt")), "malformed.txt:2: expected"));
}

TEST(Batch, AScriptsKeysDoNotReachTheNext) {
  BatchSession s;
  const Pixel elbow = partPixel("robot1/right-elbow");
  const auto names = s.write({
      {"1-changes", "key m\nkey v\nkey p\nclick left " + at(elbow) + "\nkey f\nkey a\nkey c\nkey t\nresize 200 100\n"},
      {"2-checks",
       "expect eye sky\nexpect picked none\nexpect mode world-sky\nstate fresh.json\nscreenshot fresh.png\n"},
  });
  const ProcessResult r = s.batch(names, "out");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(summaryLine(r.out, "2-checks").value("status", ""), "passed") << r.out;
  std::ostringstream ignored;
  const App fresh(AppOptions(), ignored);
  EXPECT_EQ(readWholeFile(s.dir.file("out/2-checks/fresh.json")), stateToJson(fresh));
  // The frame too: the default scene's, drawn by a fresh run of its own.
  writeWholeFile(s.dir.file("alone.txt"), "screenshot fresh.png\n");
  ASSERT_EQ(s.run({"--script", "alone.txt", "--out-dir", "alone"}).status, 0);
  EXPECT_TRUE(readWholeFile(s.dir.file("out/2-checks/fresh.png")) == readWholeFile(s.dir.file("alone/fresh.png")));
}

TEST(Batch, OneSummaryLinePerScriptAndTheWorstStatus) {
  BatchSession s;
  const auto files = s.write({
      {"a-passes", "key v\nexpect eye robot1\n"},
      {"b-fails", "expect eye robot1\nexpect eye robot2\n"},
      {"c-malformed", "drag left 1 2\n"},
      {"d-runtime", "screenshot no-folder/x.png\n"},
      {"e-after", "expect eye sky\n"},
  });
  const ProcessResult r = s.batch(files, "out");
  EXPECT_EQ(r.status, 2) << r.out;  // bad input outranks a runtime error, which outranks a failure
  const std::vector<json> objects = summaryObjects(r.out);
  ASSERT_EQ(objects.size(), 6u) << r.out;  // one per script, in order, then the batch's
  const std::vector<std::string> names{"a-passes", "b-fails", "c-malformed", "d-runtime", "e-after"};
  for (size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(objects[i].value("script", ""), names[i]) << r.out;
    ASSERT_TRUE(objects[i].contains("ms") && objects[i]["ms"].is_number()) << objects[i];
    const double ms = objects[i]["ms"].get<double>();
    EXPECT_GE(ms, 0);
    EXPECT_NEAR(ms * 10, std::round(ms * 10), 1e-6) << "to 0.1 ms: " << ms;
  }
  const json& a = objects[0];
  EXPECT_EQ(keysOf(a), (std::vector<std::string>{"script", "status", "ms"})) << a;
  EXPECT_EQ(a["status"], "passed");
  const json& b = objects[1];
  EXPECT_EQ(keysOf(b), (std::vector<std::string>{"script", "status", "ms", "problem", "failures"})) << b;
  EXPECT_EQ(b["status"], "failed");
  EXPECT_EQ(b["problem"], "b-fails.txt:1: failed: expected eye robot1, saw eye sky");
  EXPECT_EQ(b["failures"], 2);
  EXPECT_EQ(objects[2]["status"], "bad-input");
  EXPECT_TRUE(std::regex_match(objects[2].value("problem", ""), std::regex(R"(c-malformed\.txt:1: expected 'drag .*)")))
      << objects[2];
  EXPECT_EQ(objects[3]["status"], "error");
  EXPECT_EQ(objects[3].value("problem", "").rfind("d-runtime.txt:1: cannot write ", 0), 0u) << objects[3];
  EXPECT_EQ(objects[4]["status"], "passed");  // the batch went on
  const json& total = objects[5];
  EXPECT_EQ(keysOf(total), (std::vector<std::string>{"batch", "scripts", "passed", "failed", "errors", "seconds"}))
      << total;
  EXPECT_EQ(total["batch"], "done");
  EXPECT_EQ(total["scripts"], 5);
  EXPECT_EQ(total["passed"], 2);
  EXPECT_EQ(total["failed"], 1);
  EXPECT_EQ(total["errors"], 2);
  EXPECT_TRUE(total["seconds"].is_number()) << total;

  // The grader's reader (grading/grader/grade.cpp) reads the same lines back.
  const std::vector<BatchScriptLine> read = readBatchScriptLines(r.out);
  ASSERT_EQ(read.size(), 5u) << r.out;
  const BatchStatus statuses[] = {BatchStatus::Passed, BatchStatus::Failed, BatchStatus::BadInput, BatchStatus::Error,
                                  BatchStatus::Passed};
  for (size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].script, names[i]);
    EXPECT_EQ(read[i].status, statuses[i]) << names[i];
    EXPECT_EQ(read[i].milliseconds, objects[i]["ms"].get<double>()) << names[i];
    EXPECT_EQ(read[i].problem, objects[i].value("problem", "")) << names[i];
  }
  EXPECT_EQ(read[1].failures, 2);

  EXPECT_EQ(s.batch({"a-passes.txt", "e-after.txt"}, "ok").status, 0);
  EXPECT_EQ(s.batch({"a-passes.txt", "b-fails.txt"}, "fails").status, 3);
  EXPECT_EQ(s.batch({"b-fails.txt", "d-runtime.txt"}, "runtime").status, 1);
}

TEST(Batch, BadBatchCommandLinesExitTwoAndRunNothing) {
  BatchSession s;
  fs::create_directories(s.dir.file("x"));
  writeWholeFile(s.dir.file("a.txt"), "key v\n");
  writeWholeFile(s.dir.file("x/a.txt"), "key v\n");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"--batch", "a.txt"}, "--batch needs --out-dir"},
      {{"--out-dir", "out", "--batch", "a.txt", "x/a.txt"}, "would both write into the folder 'a'"},
      {{"--out-dir", "out", "--batch", "-"}, "not stdin"},
      {{"--out-dir", "out", "--script", "a.txt", "--batch", "a.txt"}, "excludes"},
      {{"--out-dir", "out", "--frames", "3", "--batch", "a.txt"}, "excludes"},
      {{"--out-dir", "out", "--batch"}, "--batch"},
  };
  for (const auto& [args, message] : cases) {
    const ProcessResult r = s.run(args);
    EXPECT_EQ(r.status, 2) << message;
    EXPECT_TRUE(contains(r.err, message)) << message << "\n" << r.err;
    EXPECT_FALSE(fs::exists(s.dir.file("out"))) << message;
  }
}

TEST(Batch, AScriptMayNotWriteOverItsLogs) {
  BatchSession s;
  writeWholeFile(s.dir.file("a.txt"), "state stdout.txt\n");
  const ProcessResult r = s.batch({"a.txt"}, "out");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(summaryLine(r.out, "a").value("problem", ""),
                       "'stdout.txt' is where --batch keeps the script's stdout.txt"))
      << r.out;
}

// ---------------------------------------------------------------- the summary's format

// Each status word stands for the exit status the script had alone, and back.
TEST(BatchSummary, TheStatusWordsAndTheExitStatusesAgree) {
  EXPECT_STREQ(batchStatusWord(batchStatusOfExit(kExitOk)), "passed");
  EXPECT_STREQ(batchStatusWord(batchStatusOfExit(kExitExpectationFailed)), "failed");
  EXPECT_STREQ(batchStatusWord(batchStatusOfExit(kExitBadInput)), "bad-input");
  EXPECT_STREQ(batchStatusWord(batchStatusOfExit(kExitRuntimeError)), "error");
  EXPECT_STREQ(batchStatusWord(batchStatusOfExit(143)), "stopped");
  EXPECT_STREQ(batchStatusWord(batchStatusOfExit(7)), "error");
  for (const BatchStatus status : {BatchStatus::Passed, BatchStatus::Failed, BatchStatus::Error, BatchStatus::BadInput})
    EXPECT_EQ(batchStatusOfExit(batchExitStatus(status)), status) << batchStatusWord(status);
  EXPECT_EQ(batchExitStatus(BatchStatus::Stopped), -1);
}

// What the batch writes, the reader reads back, whatever the script's name and problem hold.
TEST(BatchSummary, LinesRoundTripThroughTheReader) {
  std::string summary;
  std::vector<BatchScriptLine> written;
  for (const BatchStatus status :
       {BatchStatus::Passed, BatchStatus::Failed, BatchStatus::Error, BatchStatus::BadInput, BatchStatus::Stopped}) {
    BatchScriptLine line;
    line.script = std::string("s \"quoted\"  two spaces ") + batchStatusWord(status);
    line.status = status;
    line.milliseconds = 12.3;
    if (status != BatchStatus::Passed) {
      line.problem = "s.txt:2: expected 'x', got \"{\"script\": 1}\"\ttab";
      line.failures = 3;
    }
    const std::string text = batchLineText(line);
    EXPECT_EQ(text.find('\n'), std::string::npos) << text;
    summary += text + "\n";
    written.push_back(line);
  }
  BatchTotalLine total;
  total.scripts = 5;
  summary += batchLineText(total) + "\n";
  const std::vector<BatchScriptLine> read = readBatchScriptLines(summary);
  ASSERT_EQ(read.size(), written.size()) << summary;
  for (size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].script, written[i].script);
    EXPECT_EQ(read[i].status, written[i].status);
    EXPECT_EQ(read[i].milliseconds, 12.3);
    EXPECT_EQ(read[i].problem, written[i].problem);
    EXPECT_EQ(read[i].failures, written[i].failures);
  }
}

// A script's own stray output shares the batch's stdout: the reader finds the objects among it, and
// passes over what holds none (text, a line cut off, an unknown status, the batch's own object).
TEST(BatchSummary, TheReaderPassesOverWhatIsNoScriptsObject) {
  BatchScriptLine line;
  line.script = "a";
  line.status = BatchStatus::Failed;
  line.milliseconds = 1.5;
  line.problem = "a.txt:1: failed";
  line.failures = 1;
  const std::string object = batchLineText(line);
  const std::string summary = "debug print\nno newline before it" + object + "\n" +
                              R"({"script":"b","status":"exploded","ms":1})" + "\n" +
                              R"({"script":"c","status":"passed"})" + "\n" +
                              R"({"batch":"done","scripts":3,"passed":0,"failed":1,"errors":0,"seconds":0.0})" + "\n" +
                              object.substr(0, object.size() / 2);
  const std::vector<BatchScriptLine> read = readBatchScriptLines(summary);
  ASSERT_EQ(read.size(), 1u) << summary;
  EXPECT_EQ(read[0].script, "a");
  EXPECT_EQ(read[0].status, BatchStatus::Failed);
  EXPECT_EQ(read[0].problem, "a.txt:1: failed");
}

// A problem quoting bytes that are not UTF-8 still makes one valid JSON line.
TEST(BatchSummary, BytesThatAreNotUtf8AreReplaced) {
  BatchScriptLine line;
  line.script = "bad\xff";
  line.status = BatchStatus::BadInput;
  line.problem = "s.txt:1: expected K, got '\xfe\xff'";
  const std::string text = batchLineText(line);
  const json j = json::parse(text, nullptr, false);
  ASSERT_TRUE(j.is_object()) << text;
  EXPECT_EQ(j["script"], "bad\xEF\xBF\xBD");
  ASSERT_EQ(readBatchScriptLines(text).size(), 1u);
}
