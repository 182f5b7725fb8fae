// Tests of the headless runner: the real build/asst4-headless run as a child process (exit codes,
// stdout, files written or not), checked against the App driven in-process on an OSMesa context.
// Pixels to click are found by projecting a part's centre with the App's own eye and projection,
// never hard-coded. Relies on ASST4_HEADLESS and ASST4_TEST_SCRIPTS from tests/CMakeLists.txt.
#include "app/app.h"
#include "app/files/fileio.h"
#include "app/files/image.h"
#include "app/graph/paths.h"
#include "front/headless/offscreen.h"
#include "session/replay/replay.h"
#include "session/replay/script.h"
#include "session/statejson.h"
#include "support/test_files.h"
#include "support/test_process.h"
#include "support/window_pixel.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kHeadless = ASST4_HEADLESS;
const std::string kScripts = ASST4_TEST_SCRIPTS;

using RunResult = ProcessResult;

// Runs asst4-headless with args in directory cwd, stdinText on its stdin; captures stdout/stderr.
RunResult runHeadless(const std::vector<std::string>& args, const std::string& cwd, const std::string& stdinText = "") {
  return runProcess(kHeadless, args, cwd, stdinText);
}

std::set<std::string> entriesOf(const std::string& folder) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.insert(e.path().filename().string());
  return names;
}

// ---- where things are on screen, from the App's own scene, eye and projection

const unsigned char* pixelAt(const Image& img, Pixel p) {
  return &img.rgb[(static_cast<size_t>(p.y) * static_cast<size_t>(img.width) + static_cast<size_t>(p.x)) * 3];
}

const json* findNode(const json& state, const std::string& name) {
  for (const json& node : state["nodes"])
    if (node["name"] == name) return &node;
  return nullptr;
}

// ---- the pick-and-drag session the determinism tests replay

struct Session {
  Pixel elbow = partPixel("robot1/right-elbow");  // the right lower arm's centre (the left arm is off screen)
  Pixel torso = partPixel("robot1");

  std::string script() const {
    std::ostringstream s;
    s << "# pick robot1's right elbow, turn it, then pick the robot and move it\n"
      << "key p\n"
      << "click left " << elbow.x << " " << elbow.y << "\n"
      << "drag left " << elbow.x << " " << elbow.y << " " << elbow.x + 40 << " " << elbow.y + 20 << " 4\n"
      << "state mid.json\n"
      << "key p\n"
      << "click left " << torso.x << " " << torso.y << "\n"
      << "drag right " << torso.x << " " << torso.y << " " << torso.x - 30 << " " << torso.y + 12 << " 3\n"
      << "keydown space\n"
      << "drag left 256 100 256 140 2\n"
      << "keyup space\n";
    return s.str();
  }

  // The same events as the GLUT callbacks would deliver them, straight to the App.
  void replayDirectly(App& app) const {
    const auto click = [&app](MouseButton b, Pixel p) {
      app.mouse(b, true, p.x, p.y);
      app.mouse(b, false, p.x, p.y);
    };
    app.keyboard('p');
    app.keyboardUp('p');
    click(MouseButton::Left, elbow);
    app.mouse(MouseButton::Left, true, elbow.x, elbow.y);
    for (int i = 1; i <= 4; ++i) app.motion(elbow.x + 10 * i, elbow.y + 5 * i);
    app.mouse(MouseButton::Left, false, elbow.x + 40, elbow.y + 20);
    app.keyboard('p');
    app.keyboardUp('p');
    click(MouseButton::Left, torso);
    app.mouse(MouseButton::Right, true, torso.x, torso.y);
    for (int i = 1; i <= 3; ++i) app.motion(torso.x - 10 * i, torso.y + 4 * i);
    app.mouse(MouseButton::Right, false, torso.x - 30, torso.y + 12);
    app.keyboard(' ');
    app.mouse(MouseButton::Left, true, 256, 100);
    app.motion(256, 120);
    app.motion(256, 140);
    app.mouse(MouseButton::Left, false, 256, 140);
    app.keyboardUp(' ');
  }
};

const char* const kSessionStdout =
    "picking: left-click a part\n"
    "picked: robot1/right-elbow\n"
    "picking: left-click a part\n"
    "picked: robot1\n";

RunResult runSession(const TempDir& dir, const Session& session, const std::vector<std::string>& extra = {}) {
  writeWholeFile(dir.file("s.txt"), session.script());
  std::vector<std::string> args{"--script", "s.txt", "--screenshot", "out.png", "--state-out", "out.json"};
  args.insert(args.end(), extra.begin(), extra.end());
  return runHeadless(args, dir.path());
}

}  // namespace

// ---------------------------------------------------------------- determinism, in-process agreement

TEST(Headless, PickDragSessionIsDeterministic) {
  const Session session;
  TempDir a, b;
  const RunResult first = runSession(a, session), second = runSession(b, session);
  ASSERT_EQ(first.status, 0) << first.err;
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_EQ(first.out, kSessionStdout);
  EXPECT_EQ(second.out, first.out);
  for (const char* name : {"mid.json", "out.json", "out.png"}) {
    const std::string bytes = readWholeFile(a.file(name));
    EXPECT_FALSE(bytes.empty()) << name;
    EXPECT_TRUE(bytes == readWholeFile(b.file(name))) << name << " differs between two runs";
  }
  EXPECT_EQ(a.entries(), (std::set<std::string>{"s.txt", "mid.json", "out.json", "out.png"}));
}

TEST(Headless, PickDragSessionMatchesTheAppInProcess) {
  const Session session;
  TempDir dir;
  const RunResult run = runSession(dir, session);
  ASSERT_EQ(run.status, 0) << run.err;

  OffscreenContext context(512, 512, GlProfile::Core);
  std::ostringstream messages;
  App app(AppOptions(), messages);
  app.initGL();
  session.replayDirectly(app);
  EXPECT_EQ(run.out, messages.str());
  EXPECT_EQ(readWholeFile(dir.file("out.json")), stateToJson(app));
  app.saveScreenshot(dir.file("in-process.png"));
  EXPECT_TRUE(readWholeFile(dir.file("out.png")) == readWholeFile(dir.file("in-process.png")))
      << "the runner's final frame differs from the in-process App's";

  // The events did something: the elbow turned, the robot moved, and the file says so.
  const json mid = json::parse(readWholeFile(dir.file("mid.json")));
  EXPECT_EQ(mid["picked"], "robot1/right-elbow");
  const json state = json::parse(readWholeFile(dir.file("out.json")));
  EXPECT_EQ(state["picked"], "robot1");
  const json* elbow = findNode(state, "robot1/right-elbow");
  const json* robot = findNode(state, "robot1");
  ASSERT_TRUE(elbow && robot);
  EXPECT_LT(std::abs((*elbow)["rbt"]["q"][0].get<double>()), 1.0 - 1e-6) << "the elbow did not turn";
  const Cvec3 start(-2, 1, 0);
  double moved = 0;
  for (int i = 0; i < 3; ++i) moved += std::abs((*robot)["rbt"]["t"][i].get<double>() - start[i]);
  EXPECT_GT(moved, 0.05) << "robot1 did not move";
}

TEST(Headless, RayPickingGivesTheSameSession) {
  const Session session;
  TempDir id, ray;
  const RunResult byId = runSession(id, session), byRay = runSession(ray, session, {"--pick", "ray"});
  ASSERT_EQ(byId.status, 0) << byId.err;
  ASSERT_EQ(byRay.status, 0) << byRay.err;
  EXPECT_EQ(byRay.out, kSessionStdout);
  EXPECT_EQ(readWholeFile(id.file("out.json")), readWholeFile(ray.file("out.json")));
}

TEST(Headless, RunScriptMatchesDirectAppCalls) {
  TempDir dir;
  // The session's `state mid.json` is relative: keep it in the temporary folder, not the caller's.
  struct WorkIn {
    fs::path previous = fs::current_path();
    explicit WorkIn(const std::string& folder) { fs::current_path(folder); }
    ~WorkIn() { fs::current_path(previous); }
  } workIn(dir.path());
  const Session session;
  const std::string text = session.script() + "resize 300 200\nstate " + dir.file("replayed.json") + "\n";
  const std::vector<ScriptEvent> events = parseScript(text, "session.txt");

  OffscreenContext context(512, 512, GlProfile::Core);
  std::ostringstream replayedMessages, directMessages, log;
  App replayed(AppOptions(), replayedMessages);
  replayed.initGL();
  EXPECT_EQ(runScript(replayed, context, events, log), events.size());
  EXPECT_EQ(context.width(), 300);
  EXPECT_EQ(context.height(), 200);
  EXPECT_TRUE(contains(log.str(), "wrote " + dir.file("replayed.json"))) << log.str();

  context.resize(512, 512);
  App direct(AppOptions(), directMessages);
  direct.initGL();
  session.replayDirectly(direct);
  context.resize(300, 200);
  direct.reshape(300, 200);
  EXPECT_EQ(replayedMessages.str(), directMessages.str());
  EXPECT_EQ(readWholeFile(dir.file("replayed.json")), stateToJson(direct));
  EXPECT_EQ(stateToJson(replayed), stateToJson(direct));
}

TEST(Headless, RunScriptStopsAtEscAndReportsWhere) {
  OffscreenContext context(64, 64, GlProfile::Core);
  std::ostringstream messages, log;
  AppOptions options;
  options.width = options.height = 64;
  App app(options, messages);
  app.initGL();
  const auto events = parseScript("key v\n\nkey Esc\nkey v\nkey v\n", "esc.txt");
  EXPECT_EQ(runScript(app, context, events, log), 2u);
  EXPECT_EQ(messages.str(), "eye: robot1\n");
  EXPECT_EQ(app.eyeNode()->getName(), "robot1");
  EXPECT_TRUE(contains(log.str(), "esc.txt:3: Esc")) << log.str();
}

TEST(Headless, RunScriptErrorNamesTheLine) {
  TempDir dir;
  OffscreenContext context(64, 64, GlProfile::Core);
  std::ostringstream messages, log;
  AppOptions options;
  options.width = options.height = 64;
  App app(options, messages);
  app.initGL();
  const std::string bad = dir.file("no-such-dir/x.png");
  const auto events = parseScript("key p\nscreenshot " + bad + "\nkey v\n", "w.txt");
  try {
    runScript(app, context, events, log);
    FAIL() << "expected a ReplayError";
  } catch (const ReplayError& e) {
    EXPECT_TRUE(contains(e.what(), "w.txt:2: ")) << e.what();
    EXPECT_TRUE(contains(e.what(), bad)) << e.what();
  }
  EXPECT_EQ(app.eyeNode()->getName(), "sky") << "the event after the failing one ran";
  EXPECT_TRUE(dir.entries().empty());
}

// click-part clicks where the part's shape is drawn: it picks that part from wherever the eye
// is, and a part the scene lacks (or one behind the eye) is a runtime error naming the line.
TEST(Headless, ClickPartPicksThePartFromAnyEye) {
  OffscreenContext context(512, 512, GlProfile::Core);
  std::ostringstream messages, log;
  App app(AppOptions(), messages);
  app.initGL();
  runScript(
      app, context,
      parseScript(
          "key p\nclick-part left robot2/left-knee\nkey v\nkey v\nkey p\nclick left 256 2\ndrag left 256 256 166 256\n"
          "key p\nclick-part left robot1/right-elbow\n",
          "parts.txt"),
      log);
  EXPECT_TRUE(contains(messages.str(), "picked: robot2/left-knee\n")) << messages.str();
  EXPECT_EQ(app.eyeNode()->getName(), "robot2");
  EXPECT_TRUE(contains(messages.str(), "picked: robot1/right-elbow\n")) << messages.str();
  for (const auto& [script, message] :
       {std::pair<std::string, std::string>{"click-part left robot1/tail\n", "no node called 'robot1/tail'"},
        {"click-part left world\n", "'world' has no shape directly under it"}}) {
    try {
      runScript(app, context, parseScript(script, "bad.txt"), log);
      FAIL() << "expected a ReplayError for " << script;
    } catch (const ReplayError& e) {
      EXPECT_TRUE(contains(e.what(), "bad.txt:1: ")) << e.what();
      EXPECT_TRUE(contains(e.what(), message)) << e.what();
    }
  }
}

// ---------------------------------------------------------------- set-up events

// The script's set-up events act on the scene graph and the App directly: set-eye and set-mode
// print nothing (v and m would), a turn is about the node's own origin and axis, a shift is in its
// parent's frame, and each turn or shift is one undoable step.
TEST(Headless, SetUpEventsActOnTheSceneDirectly) {
  OffscreenContext context(64, 64, GlProfile::Core);
  std::ostringstream messages, log;
  AppOptions options;
  options.width = options.height = 64;
  App app(options, messages);
  app.initGL();
  const auto rbtNode = [&app](const std::string& name) {
    return std::dynamic_pointer_cast<SgRbtNode>(findNodeByName(app.scene().world, name));
  };
  const auto robot = rbtNode("robot1"), shoulder = rbtNode("robot1/right-shoulder"),
             elbow = rbtNode("robot1/right-elbow");
  ASSERT_TRUE(robot && shoulder && elbow);
  const RigTForm shoulderBefore = shoulder->getRbt();
  runScript(
      app, context,
      parseScript("set-eye robot2\nset-mode sky-sky\nturn robot1/right-shoulder z 90\nshift robot1 1 2 3\n", "s.txt"),
      log);
  EXPECT_EQ(app.eyeNode()->getName(), "robot2");
  EXPECT_FALSE(app.worldSkyMode()) << "set-mode sets the mode whatever the eye";
  EXPECT_EQ(messages.str(), "") << "set-up events are no key presses";
  // turn: RBT * R_z(90), so the shoulder stays where it is and the elbow swings from +x to +y.
  const RigTForm expectedShoulder = shoulderBefore * RigTForm(Quat::makeZRotation(90));
  EXPECT_LT(norm(shoulder->getRbt().getTranslation() - expectedShoulder.getTranslation()), 1e-12);
  EXPECT_LT(std::abs(std::abs(dot(shoulder->getRbt().getRotation(), expectedShoulder.getRotation())) - 1), 1e-12);
  // shift: T(1, 2, 3) * RBT, in the world's frame: robot1 from (-2, 1, 0) to (-1, 3, 3).
  const Cvec3 elbowWorld = (robot->getRbt() * shoulder->getRbt() * elbow->getRbt()).getTranslation();
  EXPECT_LT(norm(elbowWorld - Cvec3(-1 + 0.5, 3 + 0.75 + 0.7, 3)), 1e-12);

  // After the robot turns, a shift is still along the parent's (the world's) axes, not the robot's.
  runScript(app, context, parseScript("turn robot1 y 90\nshift robot1 1 0 0\n", "t.txt"), log);
  EXPECT_LT(norm(robot->getRbt().getTranslation() - Cvec3(0, 3, 3)), 1e-12);

  // Each turn or shift is one step of the pose's history: Ctrl-Z undoes the last shift only.
  messages.str("");
  runScript(app, context, parseScript("key ctrl-z\n", "u.txt"), log);
  EXPECT_EQ(messages.str(), "undo: robot1\n");
  EXPECT_LT(norm(robot->getRbt().getTranslation() - Cvec3(-1, 3, 3)), 1e-12);
}

// A set-up event naming what the scene lacks is a bad script, found before anything replays.
TEST(Headless, SetUpEventsNameTheSkyARobotOrANodeWithAnRbt) {
  OffscreenContext context(64, 64, GlProfile::Core);
  std::ostringstream messages, log;
  AppOptions options;
  options.width = options.height = 64;
  App app(options, messages);
  app.initGL();
  for (const auto& [script, message] :
       {std::pair<std::string, std::string>{"key v\nset-eye ground\n",
                                            "bad.txt:2: set-eye ground: 'ground' is not the sky or a robot"},
        {"key v\nturn robot1/tail x 30\n", "bad.txt:2: turn robot1/tail: this scene has no node called 'robot1/tail'"},
        {"key v\nshift world 1 0 0\n", "bad.txt:2: shift world: this scene has no node called 'world' with an RBT"}}) {
    try {
      runScript(app, context, parseScript(script, "bad.txt"), log);
      FAIL() << "expected a ScriptError for " << script;
    } catch (const ScriptError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
    }
  }
  EXPECT_EQ(app.eyeNode()->getName(), "sky") << "an event before the bad line was replayed";
}

// ---------------------------------------------------------------- the picture

class HeadlessColours : public ::testing::TestWithParam<const char*> {};

TEST_P(HeadlessColours, PngHasTheSizeAskedAndEachRobotsColour) {
  TempDir dir;
  const RunResult run =
      runHeadless({"--size", "320x240", "--shaders", GetParam(), "--screenshot", "shot.png"}, dir.path());
  ASSERT_EQ(run.status, 0) << run.err;
  const Image img = readPng(dir.file("shot.png"));
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);

  const unsigned char* red = pixelAt(img, partPixel("robot1", 320, 240));
  const unsigned char* blue = pixelAt(img, partPixel("robot2", 320, 240));
  EXPECT_GT(red[0], 100);  // lit: the red channel dominates
  EXPECT_GT(red[0], 2 * red[1]);
  EXPECT_GT(red[0], 2 * red[2]);
  EXPECT_GT(blue[2], 100);
  EXPECT_GT(blue[2], 2 * blue[0]);
  EXPECT_GT(blue[2], 2 * blue[1]);
  // The right way up: sky-blue clear colour in the top row, green ground in the bottom row.
  const unsigned char* top = pixelAt(img, {0, 0});
  EXPECT_EQ(top[0], 128);
  EXPECT_EQ(top[1], 200);
  EXPECT_EQ(top[2], 255);
  const unsigned char* bottom = pixelAt(img, {160, 239});
  EXPECT_GT(bottom[1], 2 * bottom[0]);
  EXPECT_GT(bottom[1], 2 * bottom[2]);
}

INSTANTIATE_TEST_SUITE_P(Shaders, HeadlessColours, ::testing::Values("gl2", "gl3"));

TEST(Headless, ResizeInTheScriptResizesFramesAndState) {
  TempDir dir;
  writeWholeFile(dir.file("r.txt"),
                 "resize 200 100\nscreenshot small.png\nstate small.json\nresize 0 0\nstate min.json\n");
  const RunResult run = runHeadless({"--script", "r.txt", "--state-out", "end.json"}, dir.path());
  ASSERT_EQ(run.status, 0) << run.err;
  const Image img = readPng(dir.file("small.png"));
  EXPECT_EQ(img.width, 200);
  EXPECT_EQ(img.height, 100);
  EXPECT_EQ(json::parse(readWholeFile(dir.file("small.json")))["window"], (json{{"width", 200}, {"height", 100}}));
  EXPECT_EQ(json::parse(readWholeFile(dir.file("min.json")))["window"], (json{{"width", 0}, {"height", 0}}));
  EXPECT_EQ(readWholeFile(dir.file("end.json")), readWholeFile(dir.file("min.json")));
}

TEST(Headless, EveryEventKindRuns) {
  TempDir dir;
  const RunResult run = runHeadless({"--script", kScripts + "/every-event.txt", "--state-out", "end.json"}, dir.path());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(contains(run.out, App::helpText())) << "key h prints the help";
  EXPECT_TRUE(contains(run.out, "fragment shader: solid\n"));
  EXPECT_TRUE(contains(run.out, "sky camera frame: sky-sky (ego motion)\n"));
  EXPECT_TRUE(contains(run.out, "eye: robot1\n"));
  EXPECT_EQ(readPng(dir.file("every.png")).width, 320);
  const json state = json::parse(readWholeFile(dir.file("end.json")));
  EXPECT_EQ(state["window"], (json{{"width", 512}, {"height", 512}}));
  EXPECT_EQ(state["eye"], "robot1");
  const json* sky = findNode(state, "sky");
  ASSERT_TRUE(sky);
  EXPECT_NE((*sky)["rbt"]["t"], (json{0.0, 0.25, 4.0})) << "the drags moved the sky camera";
  const json* robot2 = findNode(state, "robot2");
  ASSERT_TRUE(robot2);
  EXPECT_EQ((*robot2)["rbt"]["t"], (json{2.0, 1.0, 1.0})) << "the set-up's shift moved robot2";
}

TEST(Headless, ScriptFromStdin) {
  TempDir dir;
  const Pixel torso = partPixel("robot2");
  const std::string script = "key p\nclick left " + std::to_string(torso.x) + " " + std::to_string(torso.y) + "\n";
  const RunResult run = runHeadless({"--script", "-", "--state-out", "s.json"}, dir.path(), script);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "picking: left-click a part\npicked: robot2\n");
  EXPECT_EQ(json::parse(readWholeFile(dir.file("s.json")))["picked"], "robot2");
}

TEST(Headless, KeyEscEndsTheReplayAndTheStateIsStillWritten) {
  TempDir dir;
  writeWholeFile(dir.file("e.txt"), "key v\nkey Esc\nkey v\n");
  const RunResult run = runHeadless({"--script", "e.txt", "--state-out", "s.json"}, dir.path());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "eye: robot1\n");
  EXPECT_EQ(json::parse(readWholeFile(dir.file("s.json")))["eye"], "robot1");
  EXPECT_TRUE(contains(run.err, "e.txt:2: Esc")) << run.err;
}

TEST(Headless, KeySSavesANumberedScreenshotInTheWorkingDirectory) {
  TempDir dir;
  writeWholeFile(dir.file("k.txt"), "key s\nkey s\n");
  const RunResult run = runHeadless({"--size", "64x48", "--script", "k.txt"}, dir.path());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "screenshot: screenshot-0000.png\nscreenshot: screenshot-0001.png\n");
  EXPECT_EQ(readPng(dir.file("screenshot-0001.png")).height, 48);
}

// Every line on stdout is whole: a screenshot that cannot be written prints no "screenshot: " of
// its own, only the error on stderr. /proc takes no new files, even from root.
TEST(Headless, AFailedScreenshotKeyLeavesNoHalfLineOnStdout) {
  TempDir dir;
  writeWholeFile(dir.file("k.txt"), "key v\nkey s\nkey v\n");
  const RunResult run = runHeadless({"--script", dir.file("k.txt")}, "/proc");
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.out, "eye: robot1\n");
  EXPECT_TRUE(contains(run.err, "k.txt:2: cannot write screenshot 'screenshot-0000.png'")) << run.err;
}

TEST(Headless, AScriptStartingWithAByteOrderMarkRuns) {
  TempDir dir;
  writeWholeFile(dir.file("bom.txt"), "\xEF\xBB\xBFkey v\nkey v\n");
  const RunResult run = runHeadless({"--script", "bom.txt"}, dir.path());
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "eye: robot1\neye: robot2\n");
}

// The window's undo, redo, reset and pose keys, pressed by a script: Ctrl-Z is "key ctrl-z".
TEST(Headless, AScriptPressesUndoRedoResetAndThePoseKeys) {
  TempDir dir;
  const Pixel elbow = partPixel("robot1/right-elbow");
  const std::string pick = "key p\nclick left " + std::to_string(elbow.x) + " " + std::to_string(elbow.y) + "\n";
  const std::string turn = "drag left " + std::to_string(elbow.x) + " " + std::to_string(elbow.y) + " " +
                           std::to_string(elbow.x + 30) + " " + std::to_string(elbow.y + 20) + "\n";
  writeWholeFile(dir.file("turned.txt"), pick + turn);
  ASSERT_EQ(runHeadless({"--script", "turned.txt", "--state-out", "turned.json"}, dir.path()).status, 0);
  ASSERT_EQ(runHeadless({"--state-out", "start.json"}, dir.path()).status, 0);
  const json turned = json::parse(readWholeFile(dir.file("turned.json")));
  const json start = json::parse(readWholeFile(dir.file("start.json")));
  ASSERT_NE(turned["nodes"], start["nodes"]);

  const auto runKeys = [&](const std::string& keys, const std::string& out) {
    writeWholeFile(dir.file("keys.txt"), pick + turn + keys);
    const RunResult run = runHeadless({"--script", "keys.txt", "--state-out", out}, dir.path());
    EXPECT_EQ(run.status, 0) << run.err;
    return std::make_pair(run.out, json::parse(readWholeFile(dir.file(out)))["nodes"]);
  };
  const auto [undoOut, undone] = runKeys("key ctrl-z\n", "undone.json");
  EXPECT_TRUE(contains(undoOut, "undo: robot1/right-elbow\n")) << undoOut;
  EXPECT_EQ(undone, start["nodes"]);
  const auto [redoOut, redone] = runKeys("key ctrl-z\nkey ctrl-y\n", "redone.json");
  EXPECT_EQ(redone, turned["nodes"]);
  const auto [resetOut, reset] = runKeys("key r\n", "reset.json");
  EXPECT_TRUE(contains(resetOut, "reset: every robot as in the starting scene\n")) << resetOut;
  EXPECT_EQ(reset, start["nodes"]);
  const auto [poseOut, loaded] = runKeys("key ctrl-s\nkey r\nkey ctrl-o\n", "loaded.json");
  EXPECT_TRUE(contains(poseOut, "pose saved: pose-0000.json\n")) << poseOut;
  EXPECT_TRUE(contains(poseOut, "pose loaded: pose-0000.json\n")) << poseOut;
  EXPECT_EQ(loaded, turned["nodes"]);
  EXPECT_EQ(json::parse(readWholeFile(dir.file("pose-0000.json")))["nodes"], turned["nodes"]);
}

// With --out-dir, Ctrl-S saves and Ctrl-O loads under it, as `s` saves its screenshots there.
TEST(Headless, ThePoseKeysUseTheOutputFolder) {
  TempDir dir;
  fs::create_directory(dir.file("out"));
  writeWholeFile(dir.file("out/pose-0000.json"), "taken");
  writeWholeFile(dir.file("k.txt"), "key v\nkey ctrl-s\nkey ctrl-o\n");
  const RunResult run = runHeadless({"--script", "k.txt", "--out-dir", "out"}, dir.path());
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "eye: robot1\npose saved: out/pose-0001.json\npose loaded: out/pose-0001.json\n");
  EXPECT_EQ(readWholeFile(dir.file("out/pose-0000.json")), "taken");
  EXPECT_EQ(json::parse(readWholeFile(dir.file("out/pose-0001.json")))["eye"], "robot1");
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"k.txt", "out"}));
}

// Under an existing --out-dir, a final output in a folder that is not there is refused up front.
TEST(Headless, AnOutputInAMissingFolderUnderTheOutputFolderExitsTwo) {
  TempDir dir;
  fs::create_directory(dir.file("out"));
  const RunResult run = runHeadless({"--out-dir", "out", "--state-out", "sub/s.json"}, dir.path());
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err, "--state-out: cannot write 'out/sub/s.json': the folder 'out/sub' does not exist"))
      << run.err;
  EXPECT_TRUE(entriesOf(dir.file("out")).empty());
}

TEST(Headless, CrowdNamesRobotsOneToN) {
  TempDir dir;
  const RunResult run = runHeadless({"--crowd", "7", "--state-out", "s.json"}, dir.path());
  ASSERT_EQ(run.status, 0) << run.err;
  const json state = json::parse(readWholeFile(dir.file("s.json")));
  std::set<std::string> robots;
  for (const json& node : state["nodes"])
    if (node["parent"] == "world" && node["name"].get<std::string>().rfind("robot", 0) == 0)
      robots.insert(node["name"].get<std::string>());
  EXPECT_EQ(robots, (std::set<std::string>{"robot1", "robot2", "robot3", "robot4", "robot5", "robot6", "robot7"}));
}

// --course-robot: each robot is the course's given torso and right arm, nothing of Task 4's.
TEST(Headless, CourseRobotHasTheCoursesThreePartsOnly) {
  TempDir dir;
  const RunResult run = runHeadless({"--course-robot", "--state-out", "s.json"}, dir.path());
  ASSERT_EQ(run.status, 0) << run.err;
  const json state = json::parse(readWholeFile(dir.file("s.json")));
  std::multiset<std::string> shapesUnder;
  for (const json& shape : state["shapes"]) shapesUnder.insert(shape["parent"].get<std::string>());
  EXPECT_EQ(shapesUnder, (std::multiset<std::string>{"ground", "robot1", "robot1/right-shoulder", "robot1/right-elbow",
                                                     "robot2", "robot2/right-shoulder", "robot2/right-elbow"}));
  for (const json& node : state["nodes"]) EXPECT_EQ(node["name"].get<std::string>().find("neck"), std::string::npos);
}

TEST(Headless, FramesReportTheMeanFrameTime) {
  TempDir dir;
  const RunResult run = runHeadless({"--size", "320x240", "--frames", "3"}, dir.path());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(std::regex_search(run.err, std::regex(R"(frames: 3, mean [0-9]+\.[0-9]{3} ms/frame \(320x240, .+\)\n)")))
      << run.err;
  EXPECT_EQ(run.out, "");
}

// ---------------------------------------------------------------- malformed scripts: exit 2, nothing written

struct BadScript {
  const char* file;
  const char* message;  // expected on stderr
};

void PrintTo(const BadScript& script, std::ostream* os) { *os << script.file; }  // for test names

class HeadlessBadScript : public ::testing::TestWithParam<BadScript> {};

TEST_P(HeadlessBadScript, ExitsTwoNamingTheLineAndWritesNothing) {
  TempDir dir;
  const std::string script = kScripts + "/" + GetParam().file;
  const RunResult run =
      runHeadless({"--script", script, "--screenshot", "out.png", "--state-out", "out.json"}, dir.path());
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_EQ(run.err, "asst4-headless: " + script + ":" + GetParam().message + "\n");
  EXPECT_EQ(run.out, "");
  EXPECT_TRUE(dir.entries().empty()) << "a malformed script left files behind";
}

INSTANTIATE_TEST_SUITE_P(
    Scripts, HeadlessBadScript,
    ::testing::Values(
        BadScript{"bad-unknown-event.txt",
                  "3: expected an event (key, keydown, keyup, click, click-part, drag, down, move, up, resize, "
                  "screenshot, state, expect, set-eye, set-mode, turn, shift), got 'jump 1 2'"},
        BadScript{"bad-missing-numbers.txt", "2: expected 'click BUTTON X Y', got 'click left 10'"},
        BadScript{"bad-not-a-number.txt",
                  "4: expected Y to be an integer in -100000..100000, got 'abc' in 'move 10 abc'"},
        BadScript{"bad-trailing-junk.txt",
                  "2: expected Y1 to be an integer in -100000..100000, got '4x' in 'drag left 1 2 3 4x'"},
        BadScript{"bad-negative-size.txt",
                  "3: expected W to be an integer in 0..16384, got '-640' in 'resize -640 480'"},
        BadScript{"bad-huge-coordinate.txt",
                  "2: expected X to be an integer in -100000..100000, got '100001' in 'click left 100001 5'"},
        BadScript{"bad-overflow.txt",
                  "2: expected X to be an integer in -100000..100000, got '99999999999999999999' in 'move "
                  "99999999999999999999 1'"},
        BadScript{"bad-button.txt", "2: expected BUTTON to be left, middle or right, got 'lft' in 'down lft 1 2'"},
        BadScript{"bad-key.txt",
                  "2: expected K to be one printable character or a key name (Esc, space, tab, enter, backspace, "
                  "delete, hash, Ctrl-A .. Ctrl-Z), got 'ctrl' in 'key ctrl'"},
        BadScript{"bad-steps.txt",
                  "2: expected STEPS to be an integer in 1..10000, got '0' in 'drag left 0 0 10 10 0'"},
        BadScript{"bad-missing-file.txt", "2: expected 'screenshot FILE', got 'screenshot'"},
        BadScript{"bad-screenshot-not-png.txt",
                  "2: expected FILE to end in .png, got 'frame.jpg' in 'screenshot frame.jpg'"},
        BadScript{"bad-turn-axis.txt", "3: expected AXIS to be x, y or z, got 'w' in 'turn robot1 w 30'"},
        BadScript{"bad-set-up-node.txt",
                  "3: turn robot1/tail: this scene has no node called 'robot1/tail' with an RBT to turn"}),
    [](const ::testing::TestParamInfo<BadScript>& param) {
      std::string name = param.param.file;
      name = name.substr(0, name.find('.'));
      for (char& c : name)
        if (c == '-') c = '_';
      return name;
    });

TEST(Headless, MalformedScriptOnStdinNamesStdin) {
  TempDir dir;
  const RunResult run = runHeadless({"--script", "-", "--state-out", "s.json"}, dir.path(), "key p\nmove 1\n");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "asst4-headless: <stdin>:2: expected 'move X Y', got 'move 1'\n");
  EXPECT_TRUE(dir.entries().empty());
}

// Unreadable scripts are bad input, like malformed ones: exit 2, the path in the message.
TEST(Headless, MissingScriptFileExitsTwoNamingThePath) {
  TempDir dir;
  const RunResult run = runHeadless({"--script", "no-such-script.txt", "--state-out", "s.json"}, dir.path());
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "asst4-headless: cannot read script 'no-such-script.txt': No such file or directory\n");
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Headless, DirectoryAsScriptExitsTwoNamingThePath) {
  TempDir dir;
  fs::create_directory(dir.file("adir"));
  const RunResult run = runHeadless({"--script", "adir", "--state-out", "s.json"}, dir.path());
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err, "cannot read script 'adir'")) << run.err;
  EXPECT_EQ(dir.entries(), std::set<std::string>{"adir"});
}

// ---------------------------------------------------------------- --pose: start from a saved state

TEST(Headless, PoseRestoresTheStateAScriptLeft) {
  const Session session;
  TempDir dir;
  ASSERT_EQ(runSession(dir, session).status, 0);
  const RunResult run = runHeadless({"--pose", "out.json", "--state-out", "again.json"}, dir.path());
  ASSERT_EQ(run.status, 0) << run.err;
  const json before = json::parse(readWholeFile(dir.file("out.json")));
  const json after = json::parse(readWholeFile(dir.file("again.json")));
  EXPECT_EQ(after["eye"], before["eye"]);
  ASSERT_EQ(after["nodes"].size(), before["nodes"].size());
  for (size_t i = 0; i < before["nodes"].size(); ++i) {
    const json &b = before["nodes"][i], &a = after["nodes"][i];
    ASSERT_EQ(a["name"], b["name"]);
    for (const char* frame : {"rbt", "world"})
      for (const char* part : {"t", "q"})
        for (size_t k = 0; k < b[frame][part].size(); ++k)
          EXPECT_NEAR(a[frame][part][k].get<double>(), b[frame][part][k].get<double>(), 1e-12)
              << b["name"] << " " << frame << "." << part << "[" << k << "]";
  }
}

TEST(Headless, BadPoseFileExitsTwoAndWritesNothing) {
  TempDir dir;
  writeWholeFile(dir.file("pose.json"), "{ not json");
  const RunResult run =
      runHeadless({"--pose", "pose.json", "--screenshot", "out.png", "--state-out", "s.json"}, dir.path());
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err, "asst4-headless: pose.json: ")) << run.err;
  EXPECT_EQ(dir.entries(), std::set<std::string>{"pose.json"});
}

// ---------------------------------------------------------------- the command line

TEST(Headless, BadOptionsPrintUsageAndExitTwo) {
  TempDir dir;
  const std::vector<std::vector<std::string>> bad{
      {"--bogus"},         {"--size", "0x5"}, {"--size", "512"},   {"--shaders", "gl4"},
      {"--pick", "maybe"}, {"--crowd", "0"},  {"--crowd", "5001"}, {"--crowd", "many"},
      {"--frames", "0"},   {"--script"},      {"extra-argument"},  {"--shader-dir", "no-such-dir"},
  };
  for (std::vector<std::string> args : bad) {
    args.insert(args.end(), {"--state-out", "s.json"});
    const RunResult run = runHeadless(args, dir.path());
    EXPECT_EQ(run.status, 2) << args[0] << ": " << run.err;
    EXPECT_TRUE(contains(run.err, "Usage:")) << args[0] << ": " << run.err;
    EXPECT_TRUE(contains(run.err, "--script")) << args[0];
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Headless, HelpAndVersion) {
  TempDir dir;
  const RunResult help = runHeadless({"--help"}, dir.path());
  EXPECT_EQ(help.status, 0);
  for (const char* option : {"--size", "--shaders", "--shader-dir", "--pick", "--script", "--screenshot", "--state-out",
                             "--crowd", "--frames", "--version"})
    EXPECT_TRUE(contains(help.out, option)) << option;
  const RunResult version = runHeadless({"--version"}, dir.path());
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out, std::string(ASST4_PROJECT_VERSION) + "\n") << "the version CMakeLists.txt's project() gives";
}

// ---------------------------------------------------------------- runtime errors: exit 1, whole files only

// Output paths are checked with the command line: a run that could not write its end is not
// started (exit 2, before a frame is drawn or a script line replayed).
TEST(Headless, AStateOutInAMissingFolderExitsTwoBeforeAnythingRuns) {
  TempDir dir;
  writeWholeFile(dir.file("s.txt"), "screenshot early.png\n");
  const RunResult run =
      runHeadless({"--script", "s.txt", "--state-out", "no-such-dir/s.json", "--screenshot", "shot.png"}, dir.path());
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.err,
                       "--state-out: cannot write 'no-such-dir/s.json': the folder 'no-such-dir' does not "
                       "exist"))
      << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(dir.entries(), std::set<std::string>{"s.txt"});  // neither the script's screenshot nor the final one
}

TEST(Headless, OutputsInAFolderThatTakesNoFilesExitTwoNamingThePath) {
  TempDir dir;
  // /proc refuses new files even to root, whom permission bits do not stop.
  for (const auto& [option, path] : std::vector<std::pair<std::string, std::string>>{
           {"--state-out", "/proc/asst4-state.json"}, {"--screenshot", "/proc/asst4-shot.png"}}) {
    const RunResult run = runHeadless({option, path}, dir.path());
    EXPECT_EQ(run.status, 2) << option;
    EXPECT_TRUE(contains(run.err, option + ": cannot write '" + path + "'")) << run.err;
  }
  if (geteuid() != 0) {  // a folder without write permission
    fs::create_directory(dir.file("locked"));
    fs::permissions(dir.file("locked"), fs::perms::owner_read | fs::perms::owner_exec);
    const RunResult run = runHeadless({"--state-out", "locked/s.json"}, dir.path());
    EXPECT_EQ(run.status, 2);
    EXPECT_TRUE(contains(run.err, "cannot write 'locked/s.json': Permission denied")) << run.err;
    fs::permissions(dir.file("locked"), fs::perms::owner_all);
  }
  EXPECT_TRUE(entriesOf(dir.path()).size() <= 1);  // at most "locked", empty
}

TEST(Headless, AScreenshotNotEndingInPngIsRefused) {
  TempDir dir;
  for (const std::string name : {"out.jpg", "out", "out.png.bak"}) {
    const RunResult run = runHeadless({"--screenshot", name}, dir.path());
    EXPECT_EQ(run.status, 2) << name;
    EXPECT_TRUE(contains(run.err, "--screenshot: '" + name + "' does not end in .png")) << run.err;
  }
  EXPECT_EQ(runHeadless({"--screenshot", "OUT.PNG"}, dir.path()).status, 0);
  EXPECT_EQ(dir.entries(), std::set<std::string>{"OUT.PNG"});
}

TEST(Headless, UnwritableScreenshotInTheScriptStopsTheRun) {
  TempDir dir;
  writeWholeFile(dir.file("w.txt"), "state first.json\nscreenshot no-such-dir/x.png\nstate never.json\n");
  const RunResult run = runHeadless({"--script", "w.txt", "--state-out", "end.json"}, dir.path());
  EXPECT_EQ(run.status, 1);
  EXPECT_TRUE(contains(run.err, "asst4-headless: w.txt:2: ")) << run.err;
  EXPECT_TRUE(contains(run.err, "no-such-dir/x.png")) << run.err;
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"w.txt", "first.json"}));
}

TEST(Headless, ScreenshotOfAMinimisedWindowExitsOne) {
  TempDir dir;
  writeWholeFile(dir.file("m.txt"), "resize 0 0\n");
  const RunResult run = runHeadless({"--script", "m.txt", "--screenshot", "shot.png"}, dir.path());
  EXPECT_EQ(run.status, 1);
  EXPECT_TRUE(contains(run.err, "nothing to save")) << run.err;
  EXPECT_EQ(dir.entries(), std::set<std::string>{"m.txt"});
}

TEST(Headless, MissingShadersExitOneNamingTheFile) {
  TempDir dir;
  fs::create_directory(dir.file("empty"));
  const RunResult run = runHeadless({"--shader-dir", "empty", "--state-out", "s.json"}, dir.path());
  EXPECT_EQ(run.status, 1);
  EXPECT_TRUE(contains(run.err, "empty/basic-gl3.vshader")) << run.err;
  EXPECT_EQ(dir.entries(), std::set<std::string>{"empty"});
}
