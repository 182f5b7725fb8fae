// The grader's own parts (grading/): check files and the child's script, the judging of probe
// answers, states and images, and the report (valid UTF-8 whatever a submission prints, written whole).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "files/fileio.h"
#include "files/image.h"
#include "grading/grader/checkfile.h"
#include "grading/grader/judge.h"
#include "grading/probe/probe_graph.h"
#include "grading/grader/report.h"
#include "replay/script.h"
#include "support/test_files.h"

namespace {

const char* kPickCheck =
    "# task: 2\n# what: sky\n# needs: 2 1\n# options: --size 64x32\n"
    "key p\nclick left 5 5\nexpect picked none\nexpect image sky.png 0.01\n";

TEST(CheckFile, HeaderAndExpectationsAreRead) {
  const Check c = parseCheck(kPickCheck, "dir/t2_sky.check", true);
  EXPECT_EQ(c.name, "t2_sky");
  EXPECT_EQ(c.task, 2);
  EXPECT_EQ(c.needs, (std::vector<int>{2, 1}));
  EXPECT_EQ(c.options, (std::vector<std::string>{"--size", "64x32"}));
  ASSERT_EQ(c.expectations.size(), 2u);
  EXPECT_EQ(c.expectations[0].kind, CheckExpectKind::Picked);
  EXPECT_EQ(c.expectations[0].line, 7);
  EXPECT_EQ(c.expectations[1].kind, CheckExpectKind::Image);
  EXPECT_DOUBLE_EQ(c.expectations[1].tolerance, 0.01);
}

TEST(CheckFile, TheProgramUnderTestGetsNoExpectationOnlyOutputLines) {
  const Check c = parseCheck(kPickCheck, "t2_sky.check", true);
  const std::string child = childScript(c, false);
  EXPECT_EQ(child.find("expect "), std::string::npos);
  EXPECT_NE(child.find("state expect-1.json\nscreenshot expect-2.png\nscreenshot final.png\n"), std::string::npos);
  const std::string reference = childScript(c, true);
  EXPECT_NE(reference.find("screenshot sky.png\n"), std::string::npos);
  EXPECT_EQ(reference.find("expect-"), std::string::npos);
}

TEST(CheckFile, BadChecksAreErrorsNamingTheLine) {
  EXPECT_THROW(parseCheck("key p\nexpect picked none\n", "x.check", true), CheckError);  // no task
  EXPECT_THROW(parseCheck("# task: 5\nexpect picked none\n", "x.check", true), CheckError);
  EXPECT_THROW(parseCheck("# task: 1\nkey p\n", "x.check", true), CheckError);  // expects nothing
  EXPECT_THROW(parseCheck("# task: 1\nexpect image ../x.png\n", "x.check", true), CheckError);
  // needs: names tasks, the check's own among them
  EXPECT_THROW(parseCheck("# task: 2\n# needs: picker.cpp\nexpect picked none\n", "x.check", true), CheckError);
  EXPECT_THROW(parseCheck("# task: 2\n# needs: 1 4\nexpect picked none\n", "x.check", true), CheckError);
  try {
    parseCheck("# task: 1\n\nexpect colour red\n", "x.check", true);
    FAIL() << "no error";
  } catch (const CheckError& e) {
    EXPECT_NE(std::string(e.what()).find("x.check:3"), std::string::npos) << e.what();
  }
}

// The check files' expect lines are the runner's: a line is a good expectation in a check exactly
// when the runner's script parser takes it, and both read the same values from it.
TEST(CheckFile, ExpectLinesAreReadByTheRunnersParser) {
  const std::vector<std::string> lines = {
      "expect picked none", "expect picked robot1/left-elbow", "expect eye robot2", "expect mode sky-sky",
      "expect state a.json", "expect state a.json 0.001 0.5", "expect image b.png 0.01", "expect image b.png 0.01 # c",
      "expect picked", "expect mode up", "expect state a.json -1", "expect image b.png 2", "expect colour red",
      "expect state a.json 1 2 3", "expect image"};
  for (const std::string& line : lines) {
    bool runner = true, check = true;
    ScriptEvent event;
    Expectation e;
    try {
      event = parseScript(line + "\n", "s.txt").at(0);
    } catch (const ScriptError&) {
      runner = false;
    }
    try {
      e = parseCheck("# task: 2\n" + line + "\n", "c.check", true).expectations.at(0);
    } catch (const CheckError& error) {
      check = false;
      EXPECT_NE(std::string(error.what()).find("c.check:2"), std::string::npos) << error.what();
    }
    EXPECT_EQ(runner, check) << line;
    if (!runner || !check) continue;
    EXPECT_EQ(e.text, expectationText(event)) << line;
    if (event.expect == ExpectKind::State) {
      EXPECT_EQ(e.value, event.path);
      EXPECT_DOUBLE_EQ(e.tolerance, event.translationTolerance.value_or(-1)) << line;
      EXPECT_DOUBLE_EQ(e.angleTolerance, event.angleTolerance.value_or(-1)) << line;
    }
    if (event.expect == ExpectKind::Image) {
      EXPECT_DOUBLE_EQ(e.tolerance, event.maxFraction.value_or(-1)) << line;
    }
    if (event.expect == ExpectKind::Picked) {
      EXPECT_EQ(e.value, event.name.empty() ? "none" : event.name) << line;
    }
  }
}

std::string okLine(const RigTForm& r) {
  const Cvec3 t = r.getTranslation();
  const Quat q = r.getRotation();
  char line[256];
  std::snprintf(line, sizeof line, "ok %.17g %.17g %.17g %.17g %.17g %.17g %.17g", t[0], t[1], t[2], q[0], q[1], q[2],
                q[3]);
  return line;
}

RigTForm rbtOf(const std::string& name) {
  for (const auto& n : probeGraph())
    if (n.name == name) return n.rbt;
  throw std::logic_error("no probe node " + name);
}

TEST(Probe, OffsetAnswersAreJudgedAgainstTheHandoutsProducts) {
  const Check c = parseCheck("# task: 3\n# probe: path-accum\nexpect accum w l\nexpect accum w l 1\nexpect accum o l\n",
                             "p.check", false);
  const RigTForm o = rbtOf("o"), s = rbtOf("s"), l = rbtOf("l");
  EXPECT_TRUE(judgeProbe(c, {okLine(o * s * l), okLine(o * s), okLine(s * l)}).empty());
  // getPathAccumRbt ignoring the offset answers C(l) for (w, l, 1).
  const auto failures = judgeProbe(c, {okLine(o * s * l), okLine(o * s * l), okLine(s * l)});
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0].line, 4);
  // A probe that died answers nothing for the later calls.
  EXPECT_EQ(judgeProbe(c, {okLine(o * s * l)}).size(), 2u);
}

TEST(Judge, ImagesDifferWhenMoreThanTheFractionOfPixelsDo) {
  TempDir dir;
  Image a;
  a.width = 10;
  a.height = 10;
  a.rgb.assign(300, 100);
  writePngAtomic(dir.file("want.png"), a);
  a.rgb[0] = a.rgb[3] = 200;  // two pixels of 100
  writePngAtomic(dir.file("seen.png"), a);
  Expectation e;
  e.kind = CheckExpectKind::Image;
  e.tolerance = 0.05;
  Failure f;
  EXPECT_TRUE(judgeScriptExpectation(e, dir.file("seen.png"), dir.file("want.png"), f));
  e.tolerance = 0.01;
  EXPECT_FALSE(judgeScriptExpectation(e, dir.file("seen.png"), dir.file("want.png"), f));
  EXPECT_NE(f.seen.find("2.00%"), std::string::npos) << f.seen;
  EXPECT_DOUBLE_EQ(f.fraction, 0.02);
  // The student sees expected | seen | difference: three 10-pixel frames and two 4-pixel gaps.
  ASSERT_EQ(f.comparison.width, 38);
  ASSERT_EQ(f.comparison.height, 10);
  const auto pixel = [&](int x, int y) { return &f.comparison.rgb[(static_cast<size_t>(y) * 38 + x) * 3]; };
  EXPECT_EQ(pixel(0, 0)[0], 100);   // expected
  EXPECT_EQ(pixel(14, 0)[0], 200);  // seen
  EXPECT_EQ(pixel(28, 0)[0], 255);  // difference: red
  EXPECT_EQ(pixel(28, 0)[1], 0);
  EXPECT_EQ(pixel(30, 0)[0], pixel(30, 0)[1]);  // the same pixels: grey
  EXPECT_EQ(pixel(11, 5)[1], 255);  // the gap: white
  f = Failure();
  EXPECT_FALSE(judgeScriptExpectation(e, dir.file("missing.png"), dir.file("want.png"), f));
}

TEST(Judge, StatesDifferByNodeBeyondTheTolerance) {
  TempDir dir;
  const auto state = [](double x) {
    return "{\"format\": 1, \"picked\": null, \"nodes\": [{\"name\": \"robot1\", \"rbt\": {\"t\": [" +
           std::to_string(x) + ", 1, 0], \"q\": [1, 0, 0, 0]}}]}";
  };
  writeWholeFile(dir.file("want.json"), state(-2));
  writeWholeFile(dir.file("close.json"), state(-2.0005));
  writeWholeFile(dir.file("far.json"), state(-2.1));
  Expectation e;
  e.kind = CheckExpectKind::State;
  Failure f;
  std::string frame;
  EXPECT_TRUE(judgeScriptExpectation(e, dir.file("close.json"), dir.file("want.json"), f));
  EXPECT_FALSE(judgeScriptExpectation(e, dir.file("far.json"), dir.file("want.json"), f));
  EXPECT_NE(f.seen.find("robot1 is 0.1000 world units and 0.00 degrees off"), std::string::npos) << f.seen;
  ASSERT_EQ(f.nodesOff.size(), 1u);
  EXPECT_EQ(f.nodesOff[0].name, "robot1");
  EXPECT_NEAR(f.nodesOff[0].units, 0.1, 1e-9);
  writeWholeFile(dir.file("junk.json"), "{\"nodes\": 3}");
  EXPECT_FALSE(judgeScriptExpectation(e, dir.file("junk.json"), dir.file("want.json"), f));
  EXPECT_NE(f.seen.find("not a state file"), std::string::npos) << f.seen;
  e.kind = CheckExpectKind::Picked;
  e.value = "none";
  EXPECT_TRUE(judgeScriptExpectation(e, dir.file("far.json"), "", f));
}

TEST(Report, BytesThatAreNotUtf8AreEscapedAndUtf8IsKept) {
  EXPECT_EQ(validUtf8("caf\xe9 au lait"), "caf\\xE9 au lait");               // Latin-1
  EXPECT_EQ(validUtf8("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\xa4\x96"), "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\xa4\x96");
  EXPECT_EQ(validUtf8("\xc0\xaf"), "\\xC0\\xAF");                           // an overlong '/'
  EXPECT_EQ(validUtf8("\xed\xa0\x80"), "\\xED\\xA0\\x80");                  // a surrogate
  EXPECT_EQ(validUtf8("\xf4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");         // above U+10FFFF
  EXPECT_EQ(validUtf8("x\xe2\x82"), "x\\xE2\\x82");                         // cut short
  EXPECT_EQ(validUtf8("\x80" "a"), "\\x80a");                               // a stray continuation
  EXPECT_EQ(validUtf8(std::string("a\0b", 3)), std::string("a\0b", 3));     // NUL is UTF-8 (JSON escapes it)
}

// A report of one failed check whose every string holds bytes that are not UTF-8.
GradeReport hostileReport(const Check& check) {
  GradeReport report;
  CheckResult r;
  r.check = &check;
  r.reason = "crashed: SIGABRT: \xff\xfe garbage \xe9";
  Failure f;
  f.line = 3;
  f.expectation = "expect picked none";
  f.expected = "none";
  f.seen = "robot1\xc0";
  r.failures.push_back(f);
  report.results.push_back(r);
  report.notBuilt["scene.cpp"] = "scene.cpp:1:1: error: stray '\\351' in program: caf\xe9";
  return report;
}

TEST(Report, JsonAndMarkdownAreValidUtf8WhateverTheSubmissionPrinted) {
  const Check check = parseCheck(kPickCheck, "t2_sky.check", true);
  const GradeReport report = hostileReport(check);
  const std::string text = reportJson(report);
  const nlohmann::json j = nlohmann::json::parse(text);  // throws on invalid UTF-8
  EXPECT_EQ(j["checks"][0]["reason"], "crashed: SIGABRT: \\xFF\\xFE garbage \\xE9");
  EXPECT_EQ(j["checks"][0]["failures"][0]["seen"], "robot1\\xC0");
  EXPECT_EQ(j["compile_errors"][0]["error"], "scene.cpp:1:1: error: stray '\\351' in program: caf\\xE9");
  EXPECT_EQ(j["complete"], true);
  const std::string md = reportMarkdown(report);
  EXPECT_EQ(validUtf8(md), md);
  EXPECT_NE(md.find("SIGABRT: \\\\xFF\\\\xFE garbage"), std::string::npos) << md;
}

TEST(Report, AGraderFailureAndAFileThatDoesNotCompileAreSaid) {
  const Check check = parseCheck(kPickCheck, "t2_sky.check", true);
  GradeReport report;
  CheckResult r;
  r.check = &check;
  r.notCompiled = "picker.cpp";
  r.reason = "not run: picker.cpp does not compile: picker.cpp:3:1: error: x";
  report.results.push_back(r);
  report.graderError = "the reference program failed on check t2_other";
  const nlohmann::json j = nlohmann::json::parse(reportJson(report));
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["grader_error"], report.graderError);
  EXPECT_EQ(j["checks"][0]["not_compiled"], "picker.cpp");
  const std::string md = reportMarkdown(report);
  EXPECT_NE(md.find("failed because `picker.cpp` does not compile"), std::string::npos) << md;
  EXPECT_NE(md.find("The grade is incomplete"), std::string::npos) << md;
}

TEST(Report, AFolderReusedForANewGradeKeepsNoFileOfTheOldOne) {
  TempDir dir;
  const std::string out = dir.file("report");
  std::filesystem::create_directories(out + "/runs");
  writeWholeFile(out + "/report.md", "old");
  writeWholeFile(out + "/t1_old_check.png", "old frame");
  const Check check = parseCheck(kPickCheck, "t2_sky.check", true);
  {
    ReportFolder folder(out);
    writeWholeFile(folder.staging() + "/t2_sky.png", "new frame");
    EXPECT_EQ(readWholeFile(out + "/report.md"), "old");  // until commit, the old report stays whole
    folder.commit(hostileReport(check));
  }
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(out)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"report.json", "report.md", "t2_sky.png"}));
  int beside = 0;  // nothing left next to it: no temporary or old folder
  for (const auto& entry : std::filesystem::directory_iterator(dir.file(""))) beside += entry.path() != out;
  EXPECT_EQ(beside, 0);
  {
    ReportFolder abandoned(dir.file("never"));  // a grade that stops before its report leaves nothing
    writeWholeFile(abandoned.staging() + "/x.png", "x");
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("never")));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.file("")), {}), 1);
  writeWholeFile(dir.file("a-file"), "x");
  EXPECT_THROW(ReportFolder(dir.file("a-file")), std::runtime_error);
}

}  // namespace
