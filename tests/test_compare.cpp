// Comparing states and frames (session/compare/): distances and angles between RBTs against their
// definitions, poses changed by less or more than the tolerance, images differing by known pixels;
// and the asst4-compare program's exit codes (0 same, 1 different, 2 bad input) and output. The
// states are made by posing an App in-process (no GL) by known amounts. Relies on ASST4_COMPARE
// and ASST4_HEADLESS from tests/CMakeLists.txt.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/graph/paths.h"
#include "app/app.h"
#include "session/compare/imagecompare.h"
#include "session/compare/statecompare.h"
#include "app/files/fileio.h"
#include "app/files/image.h"
#include "session/statefile/statefile.h"
#include "session/statejson.h"
#include "support/test_files.h"
#include "support/test_process.h"

namespace {

const std::string kCompare = ASST4_COMPARE;
const std::string kHeadless = ASST4_HEADLESS;

// A fresh default scene; `pose` changes it before its state is taken.
struct PosedApp {
  std::ostringstream out;
  App app{AppOptions(), out};

  std::shared_ptr<SgRbtNode> node(const std::string& name) {
    return std::dynamic_pointer_cast<SgRbtNode>(findNodeByName(app.scene().world, name));
  }
  void move(const std::string& name, const Cvec3& by) {
    auto n = node(name);
    n->setRbt(RigTForm(by) * n->getRbt());
  }
  void turn(const std::string& name, const Cvec3& axis, double degrees) {
    auto n = node(name);
    n->setRbt(n->getRbt() * RigTForm(Quat::makeAxisAngle(axis, degrees)));
  }
  SceneState state() const { return parseStateFile(stateToJson(app), "posed.json"); }
};

StateComparison compare(const SceneState& a, const SceneState& b, const StateTolerance& t = StateTolerance()) {
  return compareStates(a, b, t, "a.json", "b.json");
}

Image solidImage(int width, int height, unsigned char r, unsigned char g, unsigned char b) {
  Image img;
  img.width = width;
  img.height = height;
  for (int i = 0; i < width * height; ++i) img.rgb.insert(img.rgb.end(), {r, g, b});
  return img;
}

unsigned char* pixel(Image& img, int x, int y) {
  return &img.rgb[(static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x)) * 3];
}

}  // namespace

// ---------------------------------------------------------------- rbtDifference: the definitions

TEST(RbtDifference, DistanceIsTheLengthBetweenTheOrigins) {
  const RbtDifference d = rbtDifference(RigTForm(Cvec3(1, 2, 3)), RigTForm(Cvec3(4, 6, 3)));
  EXPECT_DOUBLE_EQ(d.distance, 5);  // a 3-4-5 triangle
  EXPECT_DOUBLE_EQ(d.angleDegrees, 0);
}

TEST(RbtDifference, AngleIsTheRotationBetweenThem) {
  const Quat a = Quat::makeAxisAngle(Cvec3(1, 2, 3), 40);
  for (double degrees : {0.5, 30.0, 90.0, 179.0}) {
    const Quat b = a * Quat::makeAxisAngle(Cvec3(-2, 1, 0.5), degrees);
    EXPECT_NEAR(rbtDifference(RigTForm(a), RigTForm(b)).angleDegrees, degrees, 1e-9) << degrees;
  }
}

TEST(RbtDifference, QAndMinusQAreOneRotation) {
  const Quat q = Quat::makeAxisAngle(Cvec3(0, 1, 1), 70);
  EXPECT_NEAR(rbtDifference(RigTForm(q), RigTForm(-q)).angleDegrees, 0, 1e-12);
}

TEST(RbtDifference, TinyAnglesKeepTheirDigits) {
  // acos(w) could not tell 1e-7 degrees from 0 (cos(1e-9 rad) rounds to 1); atan2 can.
  const Quat b = Quat::makeZRotation(1e-7);
  EXPECT_NEAR(rbtDifference(RigTForm(), RigTForm(b)).angleDegrees, 1e-7, 1e-13);
}

// ---------------------------------------------------------------- compareStates

TEST(CompareStates, AStateIsTheSameAsItself) {
  PosedApp a;
  const StateComparison c = compare(a.state(), a.state());
  EXPECT_TRUE(c.same());
  EXPECT_EQ(c.nodesOff, 0);
  EXPECT_EQ(c.nodes.size(), a.state().nodes.size());
  EXPECT_EQ(stateSummaryLine(c).rfind("same: ", 0), 0u) << stateSummaryLine(c);
}

TEST(CompareStates, ATranslationBelowTheToleranceIsTheSameAboveItDifferent) {
  PosedApp base, below, above;
  const double t = kDefaultTranslationTolerance;
  below.move("robot1/left-elbow", Cvec3(0.5 * t, 0, 0));
  above.move("robot1/left-elbow", Cvec3(0, 2 * t, 0));
  EXPECT_TRUE(compare(base.state(), below.state()).same());
  const StateComparison c = compare(base.state(), above.state());
  EXPECT_FALSE(c.same());
  EXPECT_EQ(c.nodesOff, 1);  // the elbow's RBT and world frame; the lower arm's shape is no node
  for (const NodeComparison& n : c.nodes) {
    EXPECT_EQ(n.within, n.name != "robot1/left-elbow") << n.name;
    if (n.name == "robot1/left-elbow") {
      EXPECT_NEAR(n.rbt.distance, 2 * t, 1e-12);
    }
  }
  StateTolerance looser;
  looser.translation = 3 * t;
  EXPECT_TRUE(compare(base.state(), above.state(), looser).same());
}

TEST(CompareStates, ARotationBelowTheToleranceIsTheSameAboveItDifferent) {
  PosedApp base, below, above;
  const double a = kDefaultAngleToleranceDegrees;
  below.turn("robot2/right-knee", Cvec3(1, 0, 0), 0.5 * a);
  above.turn("robot2/right-knee", Cvec3(1, 0, 0), 2 * a);
  EXPECT_TRUE(compare(base.state(), below.state()).same());
  const StateComparison c = compare(base.state(), above.state());
  ASSERT_FALSE(c.same());
  EXPECT_EQ(c.nodesOff, 1);
  EXPECT_TRUE(contains(stateDifferences(c), "robot2/right-knee")) << stateDifferences(c);
  StateTolerance looser;
  looser.angleDegrees = 3 * a;
  EXPECT_TRUE(compare(base.state(), above.state(), looser).same());
}

TEST(CompareStates, AParentsTurnMovesItsChildrensWorldFrames) {
  PosedApp base, turned;
  turned.turn("robot1", Cvec3(0, 1, 0), 10);
  const StateComparison c = compare(base.state(), turned.state());
  for (const NodeComparison& n : c.nodes) {
    if (n.name.rfind("robot1/", 0) != 0) continue;
    EXPECT_EQ(n.rbt.distance, 0) << n.name;                 // their own RBTs did not change...
    EXPECT_NEAR(n.world.angleDegrees, 10, 1e-9) << n.name;  // ... their world frames turned with robot1
    EXPECT_FALSE(n.within) << n.name;
  }
}

TEST(CompareStates, TheEyeThePickedNodeAndTheWindowCount) {
  PosedApp a;
  SceneState eye = a.state(), picked = a.state(), window = a.state();
  eye.eye = "robot1";
  picked.picked = "robot2/neck";
  window.width = 640;
  EXPECT_FALSE(compare(a.state(), eye).sameEye);
  EXPECT_FALSE(compare(a.state(), eye).same());
  EXPECT_FALSE(compare(a.state(), picked).same());
  EXPECT_TRUE(contains(stateDifferences(compare(a.state(), picked)), "picked robot2/neck (expected none)"));
  EXPECT_FALSE(compare(a.state(), window).same());
  EXPECT_TRUE(contains(stateSummaryLine(compare(a.state(), window)), "window 512x512 vs 640x512"));
}

TEST(CompareStates, DifferentScenesAreNotComparable) {
  PosedApp two;
  AppOptions three;
  three.robots = 3;
  std::ostringstream out;
  const App crowd(three, out);
  const SceneState other = parseStateFile(stateToJson(crowd), "crowd.json");
  EXPECT_THROW(compare(two.state(), other), StatesNotComparable);
  SceneState renamed = two.state();
  renamed.nodes[4].name = "robot1/antenna";
  try {
    compare(two.state(), renamed);
    ADD_FAILURE() << "compared two scenes";
  } catch (const StatesNotComparable& e) {
    EXPECT_TRUE(contains(e.what(), "robot1/antenna")) << e.what();
  }
}

TEST(CompareStates, CaptureStateIsWhatTheStateFileReadsBack) {
  PosedApp a;
  a.turn("robot1/right-elbow", Cvec3(1, 1, 0), 33);
  a.move("robot2", Cvec3(0.1, 0.2, -0.3));
  StateTolerance exact;
  exact.translation = 1e-15;
  exact.angleDegrees = 1e-12;
  const StateComparison c = compare(a.state(), captureState(a.app), exact);
  EXPECT_TRUE(c.same()) << stateDifferences(c);
}

// ---------------------------------------------------------------- compareImages

TEST(CompareImages, CountsPixelsBeyondTheThreshold) {
  const Image expected = solidImage(10, 10, 100, 100, 100);
  Image seen = expected;
  pixel(seen, 2, 3)[1] = 100 + kDefaultChannelThreshold;      // at the threshold: the same
  pixel(seen, 7, 1)[0] = 100 + kDefaultChannelThreshold + 1;  // beyond it
  pixel(seen, 4, 8)[2] = 0;
  const ImageComparison c = compareImages(expected, seen, ImageTolerance());
  EXPECT_EQ(c.differing, 2);
  EXPECT_DOUBLE_EQ(c.fraction, 0.02);
  EXPECT_EQ(c.maxDifference, 100);
  EXPECT_EQ(c.left, 4);
  EXPECT_EQ(c.right, 7);
  EXPECT_EQ(c.top, 1);
  EXPECT_EQ(c.bottom, 8);
  EXPECT_FALSE(c.same());  // 2% > 0.01%
  ImageTolerance loose;
  loose.maxFraction = 0.02;
  EXPECT_TRUE(compareImages(expected, seen, loose).same());
  loose.maxFraction = 0.019;
  EXPECT_FALSE(compareImages(expected, seen, loose).same());
}

TEST(CompareImages, DiffImageIsRedWhereTheyDifferAndDimGreyElsewhere) {
  const Image expected = solidImage(4, 2, 90, 180, 30);
  Image seen = expected;
  pixel(seen, 3, 1)[0] = 255;
  Image diff = diffImage(expected, seen, kDefaultChannelThreshold);
  ASSERT_EQ(diff.width, 4);
  ASSERT_EQ(diff.height, 2);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) {
      const unsigned char* p = pixel(diff, x, y);
      if (x == 3 && y == 1) {
        EXPECT_EQ(p[0], 255);
        EXPECT_EQ(p[1], 0);
        EXPECT_EQ(p[2], 0);
      } else {
        EXPECT_EQ(p[0], (90 + 180 + 30) / 9);  // the mean grey at a third of its brightness
        EXPECT_EQ(p[0], p[1]);
        EXPECT_EQ(p[1], p[2]);
      }
    }
  }
}

TEST(CompareImages, DifferentSizesAreNotComparable) {
  EXPECT_THROW(compareImages(solidImage(4, 4, 0, 0, 0), solidImage(4, 5, 0, 0, 0), ImageTolerance()),
               ImagesNotComparable);
}

// ---------------------------------------------------------------- asst4-compare

namespace {

struct CompareFiles {
  TempDir dir;
  std::string write(const std::string& name, const std::string& text) const {
    writeWholeFile(dir.file(name), text);
    return dir.file(name);
  }
  std::string writePng(const std::string& name, const Image& img) const {
    writePngAtomic(dir.file(name), img);
    return dir.file(name);
  }
  ProcessResult run(const std::vector<std::string>& args) const { return runProcess(kCompare, args, dir.path()); }
};

}  // namespace

TEST(CompareProgram, SameStatesExitZeroWithASummaryAndANodeTable) {
  CompareFiles f;
  PosedApp a;
  const std::string one = f.write("a.json", stateToJson(a.app)), two = f.write("b.json", stateToJson(a.app));
  const ProcessResult r = f.run({one, two});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(
      r.out.rfind("same: 23 nodes within 1e-06 units and 1e-05 degrees, window 512x512, eye sky, picked none\n", 0), 0u)
      << r.out;
  for (const char* row : {"world", "sky", "robot1/left-elbow", "robot2/right-knee", "eye", "picked"})
    EXPECT_TRUE(contains(r.out, std::string("\n") + row + " ")) << row << "\n" << r.out;
}

TEST(CompareProgram, APoseBeyondTheToleranceIsDifferentExitOne) {
  CompareFiles f;
  PosedApp base, moved;
  moved.move("robot2/left-shoulder", Cvec3(0, 0, 0.004));
  const std::string a = f.write("a.json", stateToJson(base.app)), b = f.write("b.json", stateToJson(moved.app));
  const ProcessResult r = f.run({a, b});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.out.rfind("different: 2 of 23 nodes", 0), 0u) << r.out;  // the shoulder and the elbow below it
  EXPECT_TRUE(contains(r.out, "DIFFERENT")) << r.out;
  const ProcessResult loose = f.run({a, b, "--translation", "0.005"});
  EXPECT_EQ(loose.status, 0) << loose.out;
  const ProcessResult tight = f.run({a, b, "--translation", "0.003"});
  EXPECT_EQ(tight.status, 1) << tight.out;
}

TEST(CompareProgram, AnAngleToleranceFromTheCommandLine) {
  CompareFiles f;
  PosedApp base, turned;
  turned.turn("robot1/neck", Cvec3(0, 1, 0), 0.25);
  const std::string a = f.write("a.json", stateToJson(base.app)), b = f.write("b.json", stateToJson(turned.app));
  EXPECT_EQ(f.run({a, b}).status, 1);
  EXPECT_EQ(f.run({a, b, "--angle", "0.3"}).status, 0);
  EXPECT_EQ(f.run({a, b, "--angle", "0.2"}).status, 1);
}

TEST(CompareProgram, BadInputExitsTwo) {
  CompareFiles f;
  PosedApp a;
  AppOptions three;
  three.robots = 3;
  std::ostringstream out;
  const App crowd(three, out);
  const std::string good = f.write("good.json", stateToJson(a.app));
  const std::string format2 = f.write("format2.json", "{\"format\": 2, \"nodes\": []}");
  const std::string notJson = f.write("broken.json", "{ nodes");
  const std::string crowdState = f.write("crowd.json", stateToJson(crowd));
  const std::string png = f.writePng("frame.png", solidImage(8, 8, 1, 2, 3));
  nlohmann::json partial = nlohmann::json::parse(stateToJson(a.app));
  partial["nodes"][3].erase("world");
  const std::string incomplete = f.write("partial.json", partial.dump());
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{good, f.dir.file("missing.json")}, "cannot read"},
      {{good, format2}, "\"format\": 1"},
      {{notJson, good}, "not valid JSON"},
      {{good, crowdState}, "different scenes"},
      {{good, incomplete}, "needs an \"rbt\" and a \"world\""},
      {{good, png}, "is a PNG image but"},
      {{good, good, "--diff", f.dir.file("d.png")}, "--diff is for two PNG images"},
      {{good, good, "--translation", "-1"}, "--translation"},
      {{good, good, "--angle", "nan"}, "--angle"},
      {{good}, "seen"},
  };
  for (const auto& [args, message] : cases) {
    const ProcessResult r = f.run(args);
    EXPECT_EQ(r.status, 2) << message << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, "asst4-compare: ")) << r.err;
    EXPECT_TRUE(contains(r.err, message)) << message << "\n" << r.err;
  }
}

TEST(CompareProgram, ImagesWithTheirDiffImage) {
  CompareFiles f;
  const Image expected = solidImage(20, 10, 128, 200, 255);
  Image seen = expected;
  for (int x = 5; x < 9; ++x) pixel(seen, x, 2)[0] = 10;  // 4 pixels of 200: 2%
  const std::string a = f.writePng("a.png", expected), b = f.writePng("b.png", seen);
  EXPECT_EQ(f.run({a, a}).status, 0);
  const ProcessResult r = f.run({a, b, "--diff", "diff.png"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.out.rfind("different: 4 of 200 pixels (2%)", 0), 0u) << r.out;
  EXPECT_TRUE(contains(r.out, "in x 5..8 y 2..2")) << r.out;
  Image diff = readPng(f.dir.file("diff.png"));
  ASSERT_EQ(diff.width, 20);
  for (int x = 0; x < 20; ++x) {
    const unsigned char* p = pixel(diff, x, 2);
    EXPECT_EQ(p[0] == 255 && p[1] == 0, x >= 5 && x < 9) << x;
  }
  EXPECT_EQ(f.run({a, b, "--max-fraction", "0.02"}).status, 0);
  EXPECT_EQ(f.run({a, b, "--threshold", "200"}).status, 0);  // 128 -> 10 is a difference of 118
}

TEST(CompareProgram, ImagesOfDifferentSizesAreBadInput) {
  CompareFiles f;
  const std::string a = f.writePng("a.png", solidImage(8, 8, 0, 0, 0)),
                    b = f.writePng("b.png", solidImage(8, 9, 0, 0, 0));
  const ProcessResult r = f.run({a, b});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "different sizes: expected 8x8, seen 8x9")) << r.err;
}

// A grader's case: one drag in 1 step and in 100 gives the same frame, states that differ in
// their last bits, and compare calls them the same.
TEST(CompareProgram, ADragInOneStepOrAHundredIsTheSame) {
  CompareFiles f;
  for (const char* steps : {"1", "100"}) {
    const std::string script = std::string("key p\nclick left 109 206\ndrag left 109 206 150 230 ") + steps +
                               "\ndrag left 300 300 340 320 " + steps + "\n";
    f.write(std::string("drag") + steps + ".txt", script);
    const ProcessResult r =
        runProcess(kHeadless,
                   {"--script", std::string("drag") + steps + ".txt", "--state-out",
                    std::string("drag") + steps + ".json", "--screenshot", std::string("drag") + steps + ".png"},
                   f.dir.path());
    ASSERT_EQ(r.status, 0) << r.err;
  }
  EXPECT_NE(readWholeFile(f.dir.file("drag1.json")), readWholeFile(f.dir.file("drag100.json")));
  EXPECT_EQ(f.run({"drag1.json", "drag100.json"}).status, 0);
  EXPECT_EQ(f.run({"drag1.png", "drag100.png"}).status, 0);
  EXPECT_EQ(f.run({"drag1.json", "drag100.json", "--translation", "0", "--angle", "0"}).status, 1);
}
