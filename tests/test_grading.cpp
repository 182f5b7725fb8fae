// The grader's own parts (grading/): check files and the child's script, the judging of probe
// answers, states and images, and the report (valid UTF-8 whatever a submission prints, written whole).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <nlohmann/json.hpp>

#include "app/files/fileio.h"
#include "app/files/image.h"
#include "grading/grader/checkfile.h"
#include "grading/grader/diagnose.h"
#include "grading/grader/judge.h"
#include "grading/probe/probe_graph.h"
#include "grading/grader/report.h"
#include "grading/grader/rubric.h"
#include "session/replay/script.h"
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
  const std::vector<std::string> lines = {"expect picked none",
                                          "expect picked robot1/left-elbow",
                                          "expect eye robot2",
                                          "expect mode sky-sky",
                                          "expect state a.json",
                                          "expect state a.json 0.001 0.5",
                                          "expect image b.png 0.01",
                                          "expect image b.png 0.01 # c",
                                          "expect picked",
                                          "expect mode up",
                                          "expect state a.json -1",
                                          "expect image b.png 2",
                                          "expect colour red",
                                          "expect state a.json 1 2 3",
                                          "expect image"};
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
  EXPECT_EQ(pixel(11, 5)[1], 255);              // the gap: white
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
  EXPECT_EQ(validUtf8("caf\xe9 au lait"), "caf\\xE9 au lait");  // Latin-1
  EXPECT_EQ(validUtf8("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\xa4\x96"), "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\xa4\x96");
  EXPECT_EQ(validUtf8("\xc0\xaf"), "\\xC0\\xAF");                    // an overlong '/'
  EXPECT_EQ(validUtf8("\xed\xa0\x80"), "\\xED\\xA0\\x80");           // a surrogate
  EXPECT_EQ(validUtf8("\xf4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // above U+10FFFF
  EXPECT_EQ(validUtf8("x\xe2\x82"), "x\\xE2\\x82");                  // cut short
  EXPECT_EQ(validUtf8("\x80"
                      "a"),
            "\\x80a");                                                   // a stray continuation
  EXPECT_EQ(validUtf8(std::string("a\0b", 3)), std::string("a\0b", 3));  // NUL is UTF-8 (JSON escapes it)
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
  report.notBuilt["asst4.cpp"] = "asst4.cpp:1:1: error: stray '\\351' in program: caf\xe9";
  return report;
}

TEST(Report, JsonAndMarkdownAreValidUtf8WhateverTheSubmissionPrinted) {
  const Check check = parseCheck(kPickCheck, "t2_sky.check", true);
  const GradeReport report = hostileReport(check);
  const std::string text = reportJson(report);
  const nlohmann::json j = nlohmann::json::parse(text);  // throws on invalid UTF-8
  EXPECT_EQ(j["checks"][0]["reason"], "crashed: SIGABRT: \\xFF\\xFE garbage \\xE9");
  EXPECT_EQ(j["checks"][0]["failures"][0]["seen"], "robot1\\xC0");
  EXPECT_EQ(j["compile_errors"][0]["error"], "asst4.cpp:1:1: error: stray '\\351' in program: caf\\xE9");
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

// ---- naming the mistake (grading/grader/diagnose.h): two runs that both ended before writing any
// output are the same mistake only when they ended for the same reason

// A mistake's signature on kPickCheck's check (t2_sky) that wrote no output and ended for `reason`
// (kept as the grader keeps it); std::nullopt: a signature kept before reasons were.
std::string emptySignature(const TempDir& dir, const std::string& mistake, const std::optional<std::string>& reason) {
  const Check check = parseCheck(kPickCheck, "t2_sky.check", true);
  const std::string signatures = dir.file("signatures");
  std::filesystem::create_directories(signatures + "/" + mistake);
  writeWholeFile(signatures + "/" + mistake + "/what.txt", "the mistake " + mistake + "\n");
  std::filesystem::create_directories(dir.file("empty-run"));
  if (reason)
    keepScriptOutputs(check, dir.file("empty-run"), *reason, signatures + "/" + mistake + "/t2_sky");
  else
    std::filesystem::create_directories(signatures + "/" + mistake + "/t2_sky");
  return signatures;
}

std::vector<std::string> named(const std::vector<Diagnosis>& found) {
  std::vector<std::string> names;
  for (const auto& d : found) names.push_back(d.mistake);
  return names;
}

TEST(Diagnose, ReasonsAreComparedWithoutPathsProcessIdsOrAddresses) {
  EXPECT_EQ(normalisedReason("exit status 3: cannot read /tmp/run-81/shaders/basic.fshader (pid 4711)\nmore"),
            "exit status 3: cannot read basic.fshader (pid ?)");
  EXPECT_EQ(normalisedReason("crashed: SIGSEGV: at 0x7ffd3a2c, thread 12 of '/a/b/asst4-headless'"),
            "crashed: SIGSEGV: at 0x?, thread ? of 'asst4-headless'");
  EXPECT_EQ(normalisedReason("exit status 3: t2_sky.check:6: click left 5 5: ID 0 is the background's  "),
            "exit status 3: t2_sky.check:6: click left 5 5: ID 0 is the background's");
  EXPECT_EQ(normalisedReason("exit status 3: /x/run.txt:6: no such node"),
            normalisedReason("exit status 3: /y/z/run.txt:6: no such node"));
}

TEST(Diagnose, RunsThatWroteNothingMatchOnlyForTheSameReason) {
  TempDir dir;
  const Check check = parseCheck(kPickCheck, "t2_sky.check", true);
  const std::string addToMap =
      "exit status 3: t2_sky.check:6: click left 5 5: Picker::addToMap: ID 0 is the background's";
  const std::string signatures = emptySignature(dir, "06-ids-from-zero", addToMap + " (pid 77)");
  EXPECT_EQ(readWholeFile(signatures + "/06-ids-from-zero/t2_sky/" + kSignatureReasonFile), addToMap + " (pid ?)\n");
  const std::string outputs = dir.file("empty-run");
  // the same reason, from another process: the mistake is named
  EXPECT_EQ(named(diagnoseScript(signatures, check, outputs, addToMap + " (pid 4242)")),
            std::vector<std::string>{"06-ids-from-zero"});
  // another reason (a crash at start-up), or none, with nothing written: no mistake in particular
  EXPECT_TRUE(diagnoseScript(signatures, check, outputs, "crashed: SIGABRT").empty());
  EXPECT_TRUE(diagnoseScript(signatures, check, outputs, "exit status 3: t2_sky.check:5: key p: no GL").empty());
  EXPECT_TRUE(diagnoseScript(signatures, check, outputs, "").empty());
  // a run that wrote an output is not a mistake whose run wrote none
  writeWholeFile(outputs + "/expect-1.json", "{}");
  EXPECT_TRUE(diagnoseScript(signatures, check, outputs, addToMap).empty());
}

TEST(Diagnose, ASignatureKeptWithoutItsReasonMatchesNoRunThatWroteNothing) {
  TempDir dir;
  const Check check = parseCheck(kPickCheck, "t2_sky.check", true);
  const std::string signatures = emptySignature(dir, "06-ids-from-zero", std::nullopt);
  EXPECT_TRUE(diagnoseScript(signatures, check, dir.file("empty-run"), "crashed: SIGABRT").empty());
  EXPECT_TRUE(diagnoseScript(signatures, check, dir.file("empty-run"), "").empty());
}

TEST(Diagnose, ProbesThatAnsweredNothingMatchOnlyForTheSameReason) {
  TempDir dir;
  const Check check = parseCheck("# task: 3\n# probe: path-accum\nexpect accum w l\n", "p_accum.check", false);
  const std::string signatures = dir.file("signatures");
  std::filesystem::create_directories(signatures + "/03-no-pop");
  writeWholeFile(signatures + "/03-no-pop/what.txt", "postVisit does not pop\n");
  keepProbeOutputs({}, "exit status 3: stack underflow", signatures + "/03-no-pop/p_accum");
  EXPECT_EQ(named(diagnoseProbe(signatures, check, {}, "exit status 3: stack underflow")),
            std::vector<std::string>{"03-no-pop"});
  EXPECT_TRUE(diagnoseProbe(signatures, check, {}, "crashed: SIGABRT").empty());
  EXPECT_TRUE(diagnoseProbe(signatures, check, {"error no such node"}, "exit status 3: stack underflow").empty());
}

// ---- the rubric (grading/grader/rubric.h): the handout's parts, their points and stand-ins

const char* kRubric =
    "# a comment\n"
    "part draw 1 20 eye,accumulator Task 1\n"
    "part picking 2 35 eye,view,draw,accumulator Task 2\n"
    "part accumulator 3 12 - the RBT accumulator\n"
    "part view 3 8 view,draw,accumulator viewing from any node\n"
    "part manipulate 3 15 eye,view,draw,accumulator manipulating any node\n"
    "part robot 4 10 eye,view,draw,accumulator Task 4\n";

TEST(Rubric, PartsPointsAndStandInsAreRead) {
  const Rubric r = parseRubric(kRubric, "rubric.txt");
  ASSERT_EQ(r.parts.size(), 6u);
  EXPECT_EQ(r.partsOf(3).size(), 3u);
  EXPECT_DOUBLE_EQ(r.taskPoints(3), 35);
  EXPECT_DOUBLE_EQ(r.taskPoints(1), 20);
  EXPECT_EQ(r.find("accumulator")->standIns, "");
  EXPECT_EQ(r.find("view")->standIns, "view,draw,accumulator");
  EXPECT_EQ(r.find("manipulate")->what, "manipulating any node");
  EXPECT_EQ(r.find("nothing"), nullptr);
}

TEST(Rubric, BadRubricsAreErrorsNamingTheLine) {
  const std::string good = kRubric;
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  EXPECT_THROW(parseRubric(replaced("part robot 4 10", "part robot 4 11"), "r"), CheckError);  // 101 points
  EXPECT_THROW(parseRubric(replaced("part robot 4", "part draw 4"), "r"), CheckError);         // named twice
  EXPECT_THROW(parseRubric(replaced("part robot 4 10", "part robot 3 10"), "r"), CheckError);  // no Task 4
  EXPECT_THROW(parseRubric(replaced("- the RBT", "peek the RBT"), "r"), CheckError);           // no such stand-in
  EXPECT_THROW(parseRubric(replaced("part view 3 8", "part view 3 x"), "r"), CheckError);
  try {
    parseRubric(replaced("part picking 2 35 eye,view,draw,accumulator Task 2", "part picking 2 35"), "r.txt");
    FAIL() << "no error";
  } catch (const CheckError& e) {
    EXPECT_NE(std::string(e.what()).find("r.txt:3"), std::string::npos) << e.what();
  }
}

TEST(Rubric, EachCheckGetsItsPartAndItsPartsStandIns) {
  const Rubric r = parseRubric(kRubric, "rubric.txt");
  std::vector<Check> checks = {
      parseCheck(kPickCheck, "t2_sky.check", true),  // Task 2 has one part
      parseCheck("# task: 3\n# part: view\n# options: --size 64x32\nexpect eye sky\n", "t3_v.check", true),
      parseCheck("# task: 3\n# part: accumulator\n# probe: path-accum\nexpect accum w l\n", "t3_accum.check", true)};
  assignParts(r, checks, false);
  EXPECT_EQ(checks[0].part, "picking");
  EXPECT_EQ(checks[0].options,
            (std::vector<std::string>{"--size", "64x32", "--stand-in", "eye,view,draw,accumulator"}));
  EXPECT_EQ(checks[1].options, (std::vector<std::string>{"--size", "64x32", "--stand-in", "view,draw,accumulator"}));
  EXPECT_TRUE(checks[2].options.empty());  // a probe runs no app: nothing to stand in
  // every part counted for: the draw and robot parts have no check here
  std::vector<Check> again = {parseCheck(kPickCheck, "t2_sky.check", true)};
  EXPECT_THROW(assignParts(r, again, true), CheckError);
  // a Task 3 check must say which of its task's three parts it is; and a part must be its task's
  std::vector<Check> unnamed = {parseCheck("# task: 3\nexpect eye sky\n", "t3_x.check", true)};
  EXPECT_THROW(assignParts(r, unnamed, false), CheckError);
  std::vector<Check> wrong = {parseCheck("# task: 1\n# part: view\nexpect eye sky\n", "t1_x.check", true)};
  EXPECT_THROW(assignParts(r, wrong, false), CheckError);
}

// One mistake in the accumulator that fails two of its three checks costs two thirds of the
// accumulator's points and nothing of the view's or the manipulation's; report.json shows every
// part and each check's share, which add up to 100.
TEST(Rubric, AMistakeCostsItsPartOnly) {
  GradeReport report;
  report.rubric = parseRubric(kRubric, "rubric.txt");
  std::vector<Check> checks;
  const char* parts[] = {"accumulator", "accumulator", "accumulator", "view", "manipulate", "manipulate"};
  for (int i = 0; i < 6; ++i)
    checks.push_back(parseCheck(std::string("# task: 3\n# part: ") + parts[i] + "\nexpect eye sky\n",
                                "t3_" + std::to_string(i) + ".check", true));
  for (int t : {1, 2, 4})
    checks.push_back(
        parseCheck("# task: " + std::to_string(t) + "\nexpect eye sky\n", "t" + std::to_string(t) + ".check", true));
  assignParts(report.rubric, checks, true);
  for (size_t i = 0; i < checks.size(); ++i) {
    CheckResult r;
    r.check = &checks[i];
    r.passed = i != 0 && i != 1;  // the first two accumulator checks fail
    report.results.push_back(r);
  }
  const Summary s = summarize(report.results, report.rubric);
  EXPECT_NEAR(s.score, 100 - 12.0 * 2 / 3, 1e-9);
  EXPECT_NEAR(s.tasks[3].score, 35 - 8, 1e-9);
  const nlohmann::json j = nlohmann::json::parse(reportJson(report));
  ASSERT_EQ(j["parts"].size(), 6u);
  double shares = 0;
  for (const auto& c : j["checks"]) shares += c["max_points"].get<double>();
  EXPECT_NEAR(shares, 100, 1e-9);
  for (const auto& p : j["parts"]) {
    if (p["part"] == "accumulator")
      EXPECT_NEAR(p["score"].get<double>(), 4, 1e-9);
    else
      EXPECT_DOUBLE_EQ(p["score"].get<double>(), p["points"].get<double>()) << p.dump();
  }
  const std::string md = reportMarkdown(report);
  EXPECT_NE(md.find("| Task 3 | accumulator | 12.0 | 1 / 3 | 4.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("### view: 8.0 of 8.0 points"), std::string::npos) << md;
}

}  // namespace
