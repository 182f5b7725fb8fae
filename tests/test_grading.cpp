// The grader's own parts (grading/): check files and the child's script, the time limit and crash
// reports of the child runner, the judging of probe answers, states and images.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "files/image.h"
#include "grading/checkfile.h"
#include "grading/judge.h"
#include "grading/probe_graph.h"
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
  std::string frame;
  EXPECT_TRUE(judgeScriptExpectation(e, dir.file("seen.png"), dir.file("want.png"), f, frame));
  e.tolerance = 0.01;
  EXPECT_FALSE(judgeScriptExpectation(e, dir.file("seen.png"), dir.file("want.png"), f, frame));
  EXPECT_NE(f.seen.find("2.00%"), std::string::npos) << f.seen;
  EXPECT_FALSE(judgeScriptExpectation(e, dir.file("missing.png"), dir.file("want.png"), f, frame));
}

TEST(Judge, StatesDifferByNodeBeyondTheTolerance) {
  TempDir dir;
  const auto state = [](double x) {
    return "{\"picked\": null, \"nodes\": [{\"name\": \"robot1\", \"rbt\": {\"t\": [" + std::to_string(x) +
           ", 1, 0], \"q\": [1, 0, 0, 0]}}]}";
  };
  writeWholeFile(dir.file("want.json"), state(-2));
  writeWholeFile(dir.file("close.json"), state(-2.0005));
  writeWholeFile(dir.file("far.json"), state(-2.1));
  Expectation e;
  e.kind = CheckExpectKind::State;
  Failure f;
  std::string frame;
  EXPECT_TRUE(judgeScriptExpectation(e, dir.file("close.json"), dir.file("want.json"), f, frame));
  EXPECT_FALSE(judgeScriptExpectation(e, dir.file("far.json"), dir.file("want.json"), f, frame));
  EXPECT_NE(f.seen.find("robot1"), std::string::npos) << f.seen;
  e.kind = CheckExpectKind::Picked;
  e.value = "none";
  EXPECT_TRUE(judgeScriptExpectation(e, dir.file("far.json"), "", f, frame));
}

}  // namespace
