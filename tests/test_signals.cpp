// SIGINT, SIGTERM and SIGHUP stop build/asst4-headless the way Esc ends the window: --state-out is
// written whole and the exit status is 128 + the signal. The program runs as a child process; each
// test signals it while it blocks reading its script from stdin, while it replays a long script,
// while it draws --frames, or in the middle of a batch. Relies on ASST4_HEADLESS from tests/CMakeLists.txt.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/test_files.h"
#include "support/test_process.h"

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string kHeadless = ASST4_HEADLESS;

const json* findNode(const json& state, const std::string& name) {
  for (const json& node : state["nodes"])
    if (node["name"] == name) return &node;
  return nullptr;
}

// robot1's right shoulder in the default scene: p, a click on the upper arm, and a middle drag up
// that moves it along the eye's z.
const char* const kMoveTheShoulder = "key p\nclick left 113 94\ndrag middle 113 94 113 154 3\n";

double shoulderZ(const json& state) { return (*findNode(state, "robot1/right-shoulder"))["rbt"]["t"][2].get<double>(); }

// The state the program writes when nothing has moved.
json startingState(const TempDir& dir) {
  const ProcessResult run = runProcess(kHeadless, {"--state-out", "start.json"}, dir.path());
  EXPECT_EQ(run.status, 0) << run.err;
  return json::parse(readWholeFile(dir.file("start.json")));
}

}  // namespace

// The script comes from a pipe that stays open: the program blocks reading it until the signal.
TEST(StopSignals, EachSignalWhileTheScriptIsReadWritesTheStateAndExitsWith128PlusItsNumber) {
  for (const int signalNumber : {SIGINT, SIGTERM, SIGHUP}) {
    SCOPED_TRACE(signalNumber);
    TempDir dir;
    const json expected = startingState(dir);
    ChildProcess child(kHeadless, {"--script", "-", "--state-out", "state.json", "--screenshot", "shot.png"},
                       dir.path());
    child.writeStdin("key p\n");  // part of a script; the pipe stays open
    ASSERT_TRUE(child.waitUntilCatchingAndAsleep(signalNumber)) << "the program never waited on its stdin";
    child.signal(signalNumber);
    const ProcessResult run = child.wait();
    EXPECT_EQ(run.status, 128 + signalNumber) << run.err;
    const char* name = signalNumber == SIGINT ? "SIGINT" : signalNumber == SIGTERM ? "SIGTERM" : "SIGHUP";
    EXPECT_TRUE(contains(run.err, std::string("asst4-headless: stopped by ") + name + "\n")) << run.err;
    EXPECT_TRUE(contains(run.err, "wrote state.json\n")) << run.err;
    const json state = json::parse(readWholeFile(dir.file("state.json")));
    EXPECT_EQ(state["nodes"], expected["nodes"]);
    EXPECT_EQ(dir.entries(), (std::set<std::string>{"start.json", "state.json"}));  // no screenshot, no temporary
  }
}

// --pose applies before the script is read: the state written on a signal is that pose.
TEST(StopSignals, TheStateWrittenOnASignalKeepsTheStartingPose) {
  TempDir dir;
  writeWholeFile(dir.file("move.txt"), kMoveTheShoulder);
  ASSERT_EQ(runProcess(kHeadless, {"--script", "move.txt", "--state-out", "posed.json"}, dir.path()).status, 0);
  const json posed = json::parse(readWholeFile(dir.file("posed.json")));
  ChildProcess child(kHeadless, {"--pose", "posed.json", "--script", "-", "--state-out", "state.json"}, dir.path());
  ASSERT_TRUE(child.waitUntilCatchingAndAsleep(SIGTERM));
  child.signal(SIGTERM);
  const ProcessResult run = child.wait();
  EXPECT_EQ(run.status, 143) << run.err;
  EXPECT_EQ(json::parse(readWholeFile(dir.file("state.json")))["nodes"], posed["nodes"]);
}

// A signal after the script moved the shoulder (while --frames draws): the state has the move.
TEST(StopSignals, ASignalAfterTheReplayWritesTheStateTheScriptLeft) {
  TempDir dir;
  const double startZ = shoulderZ(startingState(dir));
  // The script ends with a state event: once its file is there, the drag before it has been
  // replayed (the pick's line on stdout comes before the drag, so waiting for it races the drag).
  writeWholeFile(dir.file("move.txt"), std::string(kMoveTheShoulder) + "state replayed.json\n");
  ChildProcess child(kHeadless, {"--script", "move.txt", "--frames", "1000000", "--state-out", "state.json"},
                     dir.path());
  child.closeStdin();
  ASSERT_TRUE(child.waitForOutput("picked: robot1/right-shoulder\n"));
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!fs::exists(dir.file("replayed.json")) && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(dir.file("replayed.json"))) << "the script did not reach its end";
  child.signal(SIGINT);
  const ProcessResult run = child.wait();
  EXPECT_EQ(run.status, 130) << run.err;
  const json state = json::parse(readWholeFile(dir.file("state.json")));
  EXPECT_GT(shoulderZ(state), startZ + 0.1) << "the script's drag is not in the state";
}

// A signal in the middle of a long replay stops it between two events: the state is whole and has
// the events before it.
TEST(StopSignals, ASignalDuringTheReplayStopsBetweenEvents) {
  TempDir dir;
  const double startZ = shoulderZ(startingState(dir));
  std::ostringstream script;
  script << kMoveTheShoulder << "key v\n";
  for (int i = 0; i < 100000; ++i) script << "drag right 200 200 210 200 10000\n";  // minutes of work
  writeWholeFile(dir.file("long.txt"), script.str());
  ChildProcess child(kHeadless, {"--script", "long.txt", "--state-out", "state.json"}, dir.path());
  child.closeStdin();
  ASSERT_TRUE(child.waitForOutput("eye: robot1\n"));
  child.signal(SIGTERM);
  const ProcessResult run = child.wait();
  EXPECT_EQ(run.status, 143) << run.err;
  const json state = json::parse(readWholeFile(dir.file("state.json")));
  EXPECT_EQ(state["eye"], "robot1");
  EXPECT_GT(shoulderZ(state), startZ + 0.1);
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"start.json", "long.txt", "state.json"}));
}

// A batch stops after the script the signal came in: that script's state is written in its folder,
// its summary line says "stopped", and the scripts after it do not run.
TEST(StopSignals, ABatchStopsAfterTheScriptTheSignalCameIn) {
  TempDir dir;
  std::ostringstream script;
  script << "key v\nstate early.json\n";  // tells the test that the replay is under way
  for (int i = 0; i < 100000; ++i) script << "drag right 200 200 210 200 10000\n";
  writeWholeFile(dir.file("long.txt"), script.str());
  writeWholeFile(dir.file("next.txt"), "key v\n");
  ChildProcess child(kHeadless, {"--out-dir", "out", "--state-out", "state.json", "--batch", "long.txt", "next.txt"},
                     dir.path());
  child.closeStdin();
  // The batch keeps a script's stdout until it ends: wait for the file it writes instead.
  for (int i = 0; i < 3000 && !fs::exists(dir.file("out/long/early.json")); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(dir.file("out/long/early.json"))) << "the long script never started";
  child.signal(SIGTERM);
  const ProcessResult run = child.wait();
  EXPECT_EQ(run.status, 143) << run.err;
  EXPECT_EQ(run.out.rfind("{\"script\":\"long\",\"status\":\"stopped\",", 0), 0u) << run.out;
  EXPECT_TRUE(contains(run.out, "\n{\"batch\":\"stopped\",\"signal\":\"SIGTERM\",\"after\":1,\"scripts\":2}\n"))
      << run.out;
  EXPECT_FALSE(fs::exists(dir.file("out/next"))) << "the script after the signal ran";
  EXPECT_EQ(json::parse(readWholeFile(dir.file("out/long/state.json")))["eye"], "robot1");
}
