// Expectations in scripts, --strict and --out-dir, through the real asst4-headless run as a child
// process: every expectation kind passing and failing (the message names the line, what was
// expected and what was seen; the run goes on; exit 3), bad expectations (exit 2, nothing runs),
// --strict's clicks outside the window and picks of nothing, and every kind of output under
// --out-dir. Pixels to click come from the App's own projection (support/window_pixel.h). Relies
// on ASST4_HEADLESS from tests/CMakeLists.txt.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/app.h"
#include "app/files/fileio.h"
#include "app/files/image.h"
#include "support/window_pixel.h"
#include "support/test_files.h"
#include "support/test_process.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kHeadless = ASST4_HEADLESS;

// The right lower arm's centre (the left arm is off screen).
Pixel elbowPixel() { return partPixel("robot1/right-elbow"); }

// A pixel of sky in a width x height window: one where the ray caster (the ID pass's oracle) finds
// no part.
Pixel skyPixel(int width = 512, int height = 512) {
  AppOptions options;
  options.width = width;
  options.height = height;
  std::ostringstream ignored;
  App app(options, ignored);
  const Pixel p{width / 2, 0};
  EXPECT_FALSE(app.pick(PickMethod::Ray, p.x, p.y)) << "(" << p.x << ", " << p.y << ") is not sky";
  return p;
}

// A folder to run in: write scripts and references, run asst4-headless there.
struct Session {
  TempDir dir;
  void write(const std::string& name, const std::string& text) const { writeWholeFile(dir.file(name), text); }
  ProcessResult run(const std::string& script, std::vector<std::string> args = {}) const {
    write("s.txt", script);
    args.insert(args.begin(), {"--script", "s.txt"});
    return runProcess(kHeadless, args, dir.path());
  }
  bool exists(const std::string& name) const { return fs::exists(dir.file(name)); }
};

// Lines of err that report failures ("FILE:LINE: failed: ...").
std::vector<std::string> failures(const std::string& err) {
  std::vector<std::string> lines;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);)
    if (contains(line, ": failed: ")) lines.push_back(line);
  return lines;
}

}  // namespace

// ---------------------------------------------------------------- each kind, passing and failing

TEST(Expect, PickedNameOrNone) {
  Session s;
  const ProcessResult r = s.run(
      "expect picked none\n"
      "key p\n"
      "click left " +
      at(elbowPixel()) +
      "\n"
      "expect picked robot1/right-elbow\n"
      "expect picked robot1\n"
      "expect picked none\n");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_EQ(failures(r.err),
            (std::vector<std::string>{"s.txt:5: failed: expected picked robot1, saw picked robot1/right-elbow",
                                      "s.txt:6: failed: expected picked none, saw picked robot1/right-elbow"}));
  EXPECT_TRUE(contains(r.err, "s.txt: 2 of 4 expectations failed\n")) << r.err;
  EXPECT_EQ(r.out, "picking: left-click a part\npicked: robot1/right-elbow\n");

  const ProcessResult sky = s.run("key p\nclick left " + at(skyPixel()) + "\nexpect picked none\n");
  EXPECT_EQ(sky.status, 0) << sky.err;
  EXPECT_TRUE(contains(sky.err, "s.txt: 1 expectation passed\n")) << sky.err;
}

TEST(Expect, EyeAndMode) {
  Session s;
  const ProcessResult r = s.run(
      "expect eye sky\n"
      "expect mode world-sky\n"
      "key m\n"
      "expect mode sky-sky\n"
      "expect mode world-sky\n"
      "key v\n"
      "expect eye robot1\n"
      "expect eye sky\n");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_EQ(failures(r.err), (std::vector<std::string>{"s.txt:5: failed: expected mode world-sky, saw mode sky-sky",
                                                       "s.txt:8: failed: expected eye sky, saw eye robot1"}));
  EXPECT_TRUE(contains(r.err, "s.txt: 2 of 6 expectations failed\n")) << r.err;
  EXPECT_EQ(s.run("key v\nkey v\nexpect eye robot2\nkey v\nexpect eye sky\n").status, 0);
}

TEST(Expect, StateOfTheSamePosePassesAnotherFailsNamingTheNodes) {
  Session s;
  const std::string pose = "key p\nclick left " + at(elbowPixel()) + "\ndrag left " + at(elbowPixel()) + " " +
                           std::to_string(elbowPixel().x + 40) + " " + std::to_string(elbowPixel().y + 20) + "\n";
  ASSERT_EQ(s.run(pose + "state ref.json\n").status, 0);
  const ProcessResult same = s.run(pose + "expect state ref.json\n");
  EXPECT_EQ(same.status, 0) << same.err;
  EXPECT_TRUE(failures(same.err).empty()) << same.err;

  const std::string otherPose = "key p\nclick left " + at(elbowPixel()) + "\ndrag left " + at(elbowPixel()) + " " +
                                std::to_string(elbowPixel().x - 30) + " " + std::to_string(elbowPixel().y) + "\n";
  const ProcessResult other = s.run(otherPose + "expect state ref.json\n");
  EXPECT_EQ(other.status, 3) << other.err;
  const auto lines = failures(other.err);
  ASSERT_EQ(lines.size(), 1u) << other.err;
  EXPECT_EQ(lines[0].rfind("s.txt:4: failed: expected state ref.json within 1e-06 units and 1e-05 degrees, saw 1 of "
                           "23 nodes off: robot1/right-elbow (rbt ",
                           0),
            0u)
      << lines[0];

  const ProcessResult eye = s.run(pose + "key v\nexpect state ref.json\n");
  EXPECT_EQ(eye.status, 3);
  EXPECT_TRUE(contains(eye.err, "saw eye robot1 (expected sky)")) << eye.err;
}

namespace {

// ref.json with node `name`'s RBT L (not its world frame) replaced by L * change, written as `file`:
// the node's origin moves by |change's translation|, and it turns by change's angle.
void writeChangedState(const Session& s, const std::string& name, const RigTForm& change, const std::string& file) {
  json state = json::parse(readWholeFile(s.dir.file("ref.json")));
  for (json& node : state["nodes"]) {
    if (node["name"] != name) continue;
    const auto& t = node["rbt"]["t"];
    const auto& q = node["rbt"]["q"];
    const RigTForm rbt(Cvec3(t[0], t[1], t[2]), Quat(q[0], q[1], q[2], q[3]));
    const RigTForm changed = rbt * change;
    const Cvec3 t2 = changed.getTranslation();
    const Quat q2 = changed.getRotation();
    node["rbt"]["t"] = {t2[0], t2[1], t2[2]};
    node["rbt"]["q"] = {q2[0], q2[1], q2[2], q2[3]};
  }
  s.write(file, state.dump(1));
}

}  // namespace

TEST(Expect, StateTolerancesFromTheLine) {
  Session s;
  ASSERT_EQ(s.run("state ref.json\n").status, 0);
  writeChangedState(s, "robot2/neck", RigTForm(Cvec3(0.5e-6, 0, 0)), "small-move.json");
  writeChangedState(s, "robot2/neck", RigTForm(Cvec3(2e-6, 0, 0)), "move.json");
  writeChangedState(s, "robot2/neck", RigTForm(Quat::makeXRotation(0.5e-5)), "small-turn.json");
  writeChangedState(s, "robot2/neck", RigTForm(Quat::makeXRotation(2e-5)), "turn.json");
  EXPECT_EQ(s.run("expect state small-move.json\n").status, 0);
  EXPECT_EQ(s.run("expect state small-turn.json\n").status, 0);

  const ProcessResult moved = s.run("expect state move.json\n");
  EXPECT_EQ(moved.status, 3);
  EXPECT_TRUE(contains(moved.err,
                       "saw 1 of 23 nodes off: robot2/neck (rbt 2e-06 units, 0 degrees; world 0 units, 0 "
                       "degrees)"))
      << moved.err;
  EXPECT_EQ(s.run("expect state move.json 3e-6\n").status, 0);
  EXPECT_EQ(s.run("expect state move.json 1.5e-6\n").status, 3);

  const ProcessResult turned = s.run("expect state turn.json\n");
  EXPECT_EQ(turned.status, 3);
  EXPECT_TRUE(contains(turned.err, "robot2/neck (rbt 0 units, 2e-05 degrees")) << turned.err;
  EXPECT_EQ(s.run("expect state turn.json 1e-6 3e-5\n").status, 0);
  EXPECT_EQ(s.run("expect state turn.json 1e-6 1.5e-5\n").status, 3);
}

TEST(Expect, ImageOfTheSameFramePassesAnotherFailsWithADiffImage) {
  Session s;
  ASSERT_EQ(s.run("screenshot ref.png\n").status, 0);
  const ProcessResult same = s.run("expect image ref.png\n");
  EXPECT_EQ(same.status, 0) << same.err;

  const std::string turnElbow = "key p\nclick left " + at(elbowPixel()) + "\ndrag left " + at(elbowPixel()) + " " +
                                std::to_string(elbowPixel().x + 40) + " " + std::to_string(elbowPixel().y + 20) + "\n";
  const ProcessResult other = s.run(turnElbow + "expect image ref.png\n");
  EXPECT_EQ(other.status, 3);
  const auto lines = failures(other.err);
  ASSERT_EQ(lines.size(), 1u) << other.err;
  EXPECT_EQ(lines[0].rfind("s.txt:4: failed: expected image ref.png with at most 0.01% of its pixels off by more than "
                           "8, saw ",
                           0),
            0u)
      << lines[0];
  EXPECT_TRUE(contains(lines[0], "; diff image expect-4-diff.png")) << lines[0];
  const Image diff = readPng(s.dir.file("expect-4-diff.png"));
  int red = 0;
  for (size_t i = 0; i < diff.rgb.size(); i += 3) red += diff.rgb[i] == 255 && diff.rgb[i + 1] == 0;
  EXPECT_GT(red, 100) << "the turned arm and the arcball differ";

  EXPECT_EQ(s.run(turnElbow + "expect image ref.png 1\n").status, 0);  // any fraction may differ
  const ProcessResult resized = s.run("resize 256 256\nexpect image ref.png\n");
  EXPECT_EQ(resized.status, 3);
  EXPECT_TRUE(contains(resized.err, "saw a 256x256 frame (the file is 512x512)")) << resized.err;
}

// ---------------------------------------------------------------- the run goes on; other statuses

TEST(Expect, AFailureDoesNotStopTheRun) {
  Session s;
  const ProcessResult r = s.run("expect eye robot2\nkey v\nscreenshot mid.png\nexpect eye sky\nstate mid.json\n",
                                {"--state-out", "final.json"});
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(failures(r.err).size(), 2u) << r.err;
  EXPECT_EQ(r.out, "eye: robot1\n");
  for (const char* name : {"mid.png", "mid.json", "final.json"}) EXPECT_TRUE(s.exists(name)) << name;
  EXPECT_EQ(json::parse(readWholeFile(s.dir.file("final.json")))["eye"], "robot1");
}

TEST(Expect, ExpectationsAfterEscFailAsNotReached) {
  Session s;
  const ProcessResult r = s.run("key Esc\nexpect eye sky\n");
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(
      failures(r.err),
      (std::vector<std::string>{"s.txt:2: failed: expect eye sky was not reached: Esc at s.txt:1 closed the window"}));
}

TEST(Expect, ARuntimeErrorAfterAFailureExitsOne) {
  Session s;
  const ProcessResult r = s.run("expect eye robot1\nscreenshot no-such-folder/x.png\n");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "s.txt:1: failed: expected eye robot1, saw eye sky\n")) << r.err;
  EXPECT_TRUE(contains(r.err, "asst4-headless: s.txt:2: cannot write")) << r.err;
}

TEST(Expect, BadExpectationsExitTwoBeforeAnythingRuns) {
  Session s;
  ASSERT_EQ(s.run("state good.json\n").status, 0);
  ASSERT_EQ(runProcess(kHeadless, {"--crowd", "3", "--state-out", "crowd.json"}, s.dir.path()).status, 0);
  s.write("format2.json", "{\"format\": 2, \"nodes\": []}");
  s.write("fake.png", "not a PNG");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"expect state missing.json", "expect state missing.json: cannot read state file 'missing.json'"},
      {"expect state format2.json", "expect state format2.json: format2.json: expected \"format\": 1"},
      {"expect state crowd.json", "expect state crowd.json: different scenes"},
      {"expect image missing.png", "expect image missing.png: "},
      {"expect image fake.png", "expect image fake.png: "},
      {"expect eye robot3", "expect eye robot3: 'robot3' is not the sky or a robot"},
      {"expect eye robot1/neck", "expect eye robot1/neck: 'robot1/neck' is not the sky or a robot"},
      {"expect picked robot1/antenna", "expect picked robot1/antenna: this scene has no part called 'robot1/antenna'"},
  };
  for (const auto& [line, message] : cases) {
    const ProcessResult r = s.run("screenshot first.png\n" + line + "\n");
    EXPECT_EQ(r.status, 2) << line << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("asst4-headless: s.txt:2: " + message, 0), 0u) << r.err;
    EXPECT_FALSE(s.exists("first.png")) << line;
    EXPECT_EQ(r.out, "");
  }
}

// ---------------------------------------------------------------- --strict

TEST(Strict, ClicksAndDragsThatStartOutsideTheWindowFail) {
  Session s;
  const std::string script =
      "click left 600 10\ndrag left -5 10 100 100\ndown right 10 512\nup right 10 512\n"
      "drag left 100 100 700 100\n";  // the last starts inside: fine
  const ProcessResult strict = s.run(script, {"--strict"});
  EXPECT_EQ(strict.status, 3) << strict.err;
  EXPECT_EQ(
      failures(strict.err),
      (std::vector<std::string>{"s.txt:1: failed: (--strict) click at (600, 10) starts outside the 512x512 window",
                                "s.txt:2: failed: (--strict) drag at (-5, 10) starts outside the 512x512 window",
                                "s.txt:3: failed: (--strict) press at (10, 512) starts outside the 512x512 window"}));
  EXPECT_TRUE(contains(strict.err, "s.txt: 3 --strict failures\n")) << strict.err;
  const ProcessResult lenient = s.run(script);
  EXPECT_EQ(lenient.status, 0) << lenient.err;
  EXPECT_TRUE(failures(lenient.err).empty());
}

TEST(Strict, APickOfNothingFailsUnlessAnExpectPickedFollows) {
  Session s;
  const std::string sky = at(skyPixel());
  const std::string missed = "key p\nclick left " + sky + "\ndrag left 200 200 240 220\n";
  const ProcessResult strict = s.run(missed, {"--strict"});
  EXPECT_EQ(strict.status, 3);
  EXPECT_EQ(failures(strict.err), (std::vector<std::string>{"s.txt:2: failed: (--strict) the pick activated nothing, "
                                                            "and no 'expect picked' line follows it"}));
  EXPECT_EQ(s.run(missed).status, 0);
  EXPECT_EQ(s.run("key p\nclick left " + sky + "\nexpect picked none\n", {"--strict"}).status, 0);

  // Settled at the next pick: the first pick is the one named.
  const ProcessResult twice = s.run(
      "key p\nclick left " + sky + "\nkey p\nclick left " + at(elbowPixel()) + "\nexpect picked robot1/right-elbow\n",
      {"--strict"});
  EXPECT_EQ(twice.status, 3);
  ASSERT_EQ(failures(twice.err).size(), 1u) << twice.err;
  EXPECT_EQ(failures(twice.err)[0].rfind("s.txt:2: failed: (--strict) the pick activated nothing", 0), 0u);

  // An `expect picked` that names a part reports the miss itself, once.
  const ProcessResult named = s.run("key p\nclick left " + sky + "\nexpect picked robot1\n", {"--strict"});
  EXPECT_EQ(named.status, 3);
  EXPECT_EQ(failures(named.err),
            (std::vector<std::string>{"s.txt:3: failed: expected picked robot1, saw picked none"}));
}

// At 1x1 the click lands on the sky, and the drags after it silently move the eye.
TEST(Strict, AOnePixelWindowsMissedPickIsCaught) {
  Session s;
  const Pixel only = skyPixel(1, 1);
  ASSERT_EQ(only.x, 0);
  const std::string script = "key p\nclick left 0 0\ndrag left 0 0 0 0\n";
  EXPECT_EQ(s.run(script, {"--size", "1x1"}).status, 0);
  const ProcessResult strict = s.run(script, {"--size", "1x1", "--strict"});
  EXPECT_EQ(strict.status, 3);
  EXPECT_EQ(failures(strict.err).size(), 1u) << strict.err;
}

// ---------------------------------------------------------------- --out-dir

TEST(OutDir, EveryKindOfOutputLandsUnderItAndNothingElsewhere) {
  Session s;
  ASSERT_EQ(s.run("key v\nscreenshot ref.png\n").status, 0);  // a reference the next run will not match
  fs::remove(s.dir.file("s.txt"));
  const ProcessResult r =
      s.run("screenshot shot.png\nstate st.json\nkey s\nexpect image ref.png\n",
            {"--out-dir", "results/run1", "--screenshot", "final.png", "--state-out", "final.json"});
  EXPECT_EQ(r.status, 3) << r.err;
  std::set<std::string> written;
  for (const auto& e : fs::directory_iterator(s.dir.file("results/run1"))) written.insert(e.path().filename().string());
  EXPECT_EQ(written, (std::set<std::string>{"shot.png", "st.json", "screenshot-0000.png", "expect-4-diff.png",
                                            "final.png", "final.json"}));
  EXPECT_EQ(s.dir.entries(), (std::set<std::string>{"s.txt", "ref.png", "results"}));
  EXPECT_EQ(r.out, "screenshot: results/run1/screenshot-0000.png\n");
  for (const char* name : {"shot.png", "st.json", "expect-4-diff.png", "final.png", "final.json"})
    EXPECT_TRUE(contains(r.err, std::string("wrote results/run1/") + name + "\n")) << name << "\n" << r.err;
  EXPECT_EQ(readPng(s.dir.file("results/run1/final.png")).width, 512);
  EXPECT_EQ(json::parse(readWholeFile(s.dir.file("results/run1/st.json")))["format"], 1);
}

TEST(OutDir, PathsThatWouldLeaveItAreBadInput) {
  Session s;
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{}, "screenshot /tmp/asst4-out-dir-test.png"},
      {{}, "state ../up.json"},
      {{}, "state a/../../up.json"},
      {{"--screenshot", "../up.png"}, ""},
      {{"--state-out", "/tmp/asst4-out-dir-test.json"}, ""},
  };
  for (const auto& [extra, line] : cases) {
    std::vector<std::string> args{"--out-dir", "out"};
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult r = s.run(line + "\n", args);
    EXPECT_EQ(r.status, 2) << line << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, "--out-dir")) << r.err;
    EXPECT_FALSE(s.exists("out")) << line;
  }
  EXPECT_FALSE(fs::exists("/tmp/asst4-out-dir-test.png"));
}
