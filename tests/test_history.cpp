// Undo, redo and reset of the pose (app/history.h, App), and the pose keys Ctrl-S / Ctrl-O
// (session/posefile.h SavedPoses): a drag is one step, a pick or an eye change is none, undo and
// redo put every RBT back bit for bit, the history is bounded and holds only the RBTs its steps
// changed. The App runs without a GL context here (picks use the ray cast), as it may.
#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/crowd.h"
#include "app/graph/paths.h"
#include "app/oracle/pathproduct.h"
#include "app/app.h"
#include "arcball.h"
#include "session/posefile.h"
#include "session/statejson.h"
#include "support/memory_probe.h"
#include "support/test_files.h"
#include "support/scene_rbts.h"

namespace fs = std::filesystem;

namespace {

std::shared_ptr<SgRbtNode> rbtNode(const App& app, const std::string& name) {
  return std::dynamic_pointer_cast<SgRbtNode>(findNodeByName(app.scene().world, name));
}

struct Pixel {
  int x, y;
};

// The window pixel where the centre of the first shape under `joint` is drawn.
Pixel partPixel(const App& app, const std::string& joint) {
  for (const auto& visit : listPaths(app.scene().world)) {
    if (!visit.shape || visit.path.back()->getName() != joint) continue;
    const Cvec4 world =
        rigTFormToMatrix(pathProductRbt(visit.path)) * visit.shape->getAffineMatrix() * Cvec4(0, 0, 0, 1);
    const Cvec2 s = getScreenSpaceCoord(Cvec3(app.invEyeRbt() * world), app.projection(), app.framebufferWidth(),
                                        app.framebufferHeight());
    return {static_cast<int>(std::lround(s[0])), app.windowHeight() - 1 - static_cast<int>(std::lround(s[1]))};
  }
  throw std::runtime_error("no shape under " + joint);
}

void pick(App& app, const std::string& joint) {
  const Pixel p = partPixel(app, joint);
  app.keyboard('p');
  app.mouse(MouseButton::Left, true, p.x, p.y);
  app.mouse(MouseButton::Left, false, p.x, p.y);
  ASSERT_TRUE(app.pickedNode());
  ASSERT_EQ(app.pickedNode()->getName(), joint);
}

void drag(App& app, MouseButton button, Pixel from, Pixel to, int steps = 4) {
  app.mouse(button, true, from.x, from.y);
  for (int i = 1; i <= steps; ++i)
    app.motion(from.x + (to.x - from.x) * i / steps, from.y + (to.y - from.y) * i / steps);
  app.mouse(button, false, to.x, to.y);
}

// No GL context here: clicks pick with the ray caster (the ID pass needs one).
AppOptions rayPicking() {
  AppOptions options;
  options.pickMethod = PickMethod::Ray;
  return options;
}

struct Session {
  std::ostringstream out;
  App app{rayPicking(), out};
  std::string lastLine() const {
    const std::string text = out.str();
    const size_t end = text.size() - 1, start = text.rfind('\n', end - 1);
    return text.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1));
  }
};

// Runs the test in a fresh temporary folder (pose files are saved in the working folder).
class InTempFolder : public ::testing::Test {
protected:
  void SetUp() override {
    home_ = fs::current_path();
    fs::current_path(dir_.path());
  }
  void TearDown() override { fs::current_path(home_); }
  TempDir dir_;

private:
  fs::path home_;
};

}  // namespace

// ---------------------------------------------------------------- steps

TEST(Undo, ADragIsOneStepAndUndoAndRedoPutTheRbtsBackExactly) {
  Session s;
  App& app = s.app;
  const auto p0 = allRbts(app);
  pick(app, "robot1/right-elbow");
  drag(app, MouseButton::Left, {120, 200}, {160, 230}, 8);  // the arcball turns the elbow
  const auto p1 = allRbts(app);
  drag(app, MouseButton::Right, {300, 300}, {280, 260});
  const auto p2 = allRbts(app);
  ASSERT_FALSE(identicalRbts(p0, p1));
  ASSERT_FALSE(identicalRbts(p1, p2));
  EXPECT_EQ(app.history().undoCount(), 2u);

  app.keyboard(keyFor(KeyCommand::Undo));
  EXPECT_EQ(s.lastLine(), "undo: robot1/right-elbow");
  EXPECT_TRUE(identicalRbts(allRbts(app), p1));
  app.keyboard(keyFor(KeyCommand::Undo));
  EXPECT_TRUE(identicalRbts(allRbts(app), p0));
  app.keyboard(keyFor(KeyCommand::Undo));
  EXPECT_EQ(s.lastLine(), "undo: nothing to undo");
  EXPECT_TRUE(identicalRbts(allRbts(app), p0));

  app.keyboard(keyFor(KeyCommand::Redo));
  EXPECT_EQ(s.lastLine(), "redo: robot1/right-elbow");
  EXPECT_TRUE(identicalRbts(allRbts(app), p1));
  app.keyboard(keyFor(KeyCommand::Redo));
  EXPECT_TRUE(identicalRbts(allRbts(app), p2));
  app.keyboard(keyFor(KeyCommand::Redo));
  EXPECT_EQ(s.lastLine(), "redo: nothing to redo");
  EXPECT_TRUE(identicalRbts(allRbts(app), p2));
  EXPECT_EQ(app.pickedNode()->getName(), "robot1/right-elbow") << "undo changes the pose, not the pick";
}

TEST(Undo, EveryKindOfDragOfThePartOrTheEyeIsOneStep) {
  Session s;
  App& app = s.app;
  std::vector<std::vector<RigTForm>> poses{allRbts(app)};
  drag(app, MouseButton::Left, {250, 250}, {290, 230});  // world-sky orbit of the sky camera
  poses.push_back(allRbts(app));
  drag(app, MouseButton::Middle, {250, 250}, {250, 200});  // the sky camera along its z
  poses.push_back(allRbts(app));
  pick(app, "robot2");
  app.keyboard(' ');
  drag(app, MouseButton::Left, {250, 250}, {250, 230});  // space+left: z
  app.keyboardUp(' ');
  poses.push_back(allRbts(app));
  app.mouse(MouseButton::Left, true, 250, 250);  // left+right: z
  app.mouse(MouseButton::Right, true, 250, 250);
  app.motion(250, 240);
  app.motion(250, 220);
  app.mouse(MouseButton::Left, false, 250, 220);
  app.motion(260, 220);  // right alone: x/y, still the same drag
  app.mouse(MouseButton::Right, false, 260, 220);
  poses.push_back(allRbts(app));
  app.keyboard('v');  // robot1 is the eye; nothing picked after a click on the sky: ego motion
  app.keyboard('p');
  app.mouse(MouseButton::Left, true, 256, 5);
  app.mouse(MouseButton::Left, false, 256, 5);
  ASSERT_EQ(app.manipulatedNode()->getName(), "robot1");
  drag(app, MouseButton::Left, {250, 250}, {270, 250});
  poses.push_back(allRbts(app));

  EXPECT_EQ(app.history().undoCount(), poses.size() - 1);
  for (size_t i = poses.size() - 1; i > 0; --i) {
    ASSERT_FALSE(identicalRbts(poses[i], poses[i - 1])) << "drag " << i << " moved nothing";
    ASSERT_TRUE(app.undo());
    EXPECT_TRUE(identicalRbts(allRbts(app), poses[i - 1])) << "undo of drag " << i;
  }
  EXPECT_FALSE(app.undo());
}

TEST(Undo, APickTheEyeTheSkyModeAndAStillClickAreNotSteps) {
  Session s;
  App& app = s.app;
  pick(app, "robot1/left-knee");
  const Pixel knee = partPixel(app, "robot1/left-knee");
  app.keyboard('p');
  drag(app, MouseButton::Left, knee, {knee.x + 30, knee.y});  // the press that picks moves nothing
  app.keyboard('v');
  app.keyboard('v');
  app.keyboard('v');
  app.keyboard('p');
  app.mouse(MouseButton::Left, true, 256, 5);  // the sky: nothing picked
  app.mouse(MouseButton::Left, false, 256, 5);
  app.keyboard('m');
  app.mouse(MouseButton::Right, true, 100, 100);  // pressed and released without moving
  app.mouse(MouseButton::Right, false, 100, 100);
  app.keyboard('f');
  app.keyboard('a');
  EXPECT_EQ(app.history().undoCount(), 0u);
  EXPECT_FALSE(app.undo());
}

TEST(Undo, ANewStepAfterAnUndoDropsWhatCouldBeRedone) {
  Session s;
  App& app = s.app;
  drag(app, MouseButton::Left, {250, 250}, {290, 230});
  drag(app, MouseButton::Left, {250, 250}, {210, 230});
  app.undo();
  EXPECT_EQ(app.history().redoCount(), 1u);
  const auto p = allRbts(app);
  drag(app, MouseButton::Right, {250, 250}, {270, 240});
  EXPECT_EQ(app.history().redoCount(), 0u);
  EXPECT_FALSE(app.redo());
  app.undo();
  EXPECT_TRUE(identicalRbts(allRbts(app), p));
}

// An undo while a button is down ends that drag: what it moved is a step (and is what is undone
// here), and the rest of the drag moves nothing.
TEST(Undo, AnUndoDuringADragEndsTheDrag) {
  Session s;
  App& app = s.app;
  const auto p0 = allRbts(app);
  app.mouse(MouseButton::Left, true, 250, 250);
  app.motion(270, 250);
  app.motion(290, 240);
  const auto partial = allRbts(app);
  ASSERT_FALSE(identicalRbts(p0, partial));
  app.keyboard(keyFor(KeyCommand::Undo));
  EXPECT_TRUE(identicalRbts(allRbts(app), p0));
  app.motion(320, 200);
  app.mouse(MouseButton::Left, false, 320, 200);
  EXPECT_TRUE(identicalRbts(allRbts(app), p0)) << "the drag went on after the undo";
  EXPECT_EQ(app.history().undoCount(), 0u);
  app.keyboard(keyFor(KeyCommand::Redo));
  EXPECT_TRUE(identicalRbts(allRbts(app), partial));
  drag(app, MouseButton::Left, {250, 250}, {260, 260});  // the next drag works again
  EXPECT_EQ(app.history().undoCount(), 2u);
}

// ---------------------------------------------------------------- bounds and cost

TEST(Undo, TheHistoryKeepsTheLastThousandSteps) {
  Session s;
  App& app = s.app;
  std::vector<std::vector<RigTForm>> poses{allRbts(app)};
  for (int i = 0; i < 1500; ++i) {
    drag(app, MouseButton::Left, {250, 250}, {250 + (i % 7) - 3, 240 + (i % 5)}, 2);
    poses.push_back(allRbts(app));
  }
  EXPECT_EQ(app.history().undoCount(), 1000u);
  EXPECT_EQ(app.history().changeCount(), 1000u) << "each orbit changes one RBT, the sky camera's";
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(app.undo()) << i;
  EXPECT_TRUE(identicalRbts(allRbts(app), poses[500]));
  EXPECT_FALSE(app.undo());
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(app.redo()) << i;
  EXPECT_TRUE(identicalRbts(allRbts(app), poses[1500]));
}

TEST(Undo, TheOldestStepsGoFirstWhenTheChangesHeldReachTheirBound) {
  Scene scene = makeCrowdScene(2);
  PoseHistory history(/*maxSteps=*/10, /*maxChanges=*/25);
  std::vector<std::shared_ptr<SgRbtNode>> nodes{scene.sky, scene.robots[0], scene.robots[1]};
  for (const char* joint : {"robot1/neck", "robot1/left-elbow", "robot2/left-knee", "robot2/right-hip"})
    nodes.push_back(std::dynamic_pointer_cast<SgRbtNode>(findNodeByName(scene.world, joint)));
  for (int step = 1; step <= 6; ++step) {  // 7 changes each: at most 3 steps fit in 25
    for (const auto& node : nodes) {
      history.noteBeforeChange(node);
      node->setRbt(RigTForm(Cvec3(step, 0, 0)));
    }
    history.commit();
  }
  EXPECT_EQ(history.undoCount(), 3u);
  EXPECT_EQ(history.changeCount(), 21u);
  // A step larger than the bound is still kept, alone.
  for (int i = 0; i < 30; ++i) {
    auto node = std::make_shared<SgRbtNode>("n" + std::to_string(i));
    history.noteBeforeChange(node);
    node->setRbt(RigTForm(Cvec3(1, 2, 3)));
  }
  history.commit();
  EXPECT_EQ(history.undoCount(), 1u);
  EXPECT_EQ(history.changeCount(), 30u);
}

// In a crowd of 1,000 robots (11,000 nodes) a thousand drags of one part cost what a thousand RBT
// changes cost: a step holds the node it changed, not the scene.
TEST(Undo, AThousandStepsInACrowdCostOnlyTheRbtsTheyChanged) {
  if (!kResidentMemoryIsMeaningful) GTEST_SKIP() << "the sanitizer's allocator keeps its own books";
  std::ostringstream out;
  AppOptions options;
  options.robots = 1000;
  App app(options, out);
  drag(app, MouseButton::Left, {250, 250}, {260, 250});  // a first step: the history's own set-up
  const size_t before = mallinfo2().uordblks;
  for (int i = 0; i < 1000; ++i) drag(app, MouseButton::Left, {250, 250}, {250 + (i % 9) - 4, 245}, 2);
  const size_t grown = mallinfo2().uordblks - before;
  EXPECT_EQ(app.history().undoCount(), 1000u);
  EXPECT_EQ(app.history().changeCount(), 1000u);
  const size_t scene = listPaths(app.scene().world).size() * sizeof(RigTForm);
  EXPECT_LT(grown, 1000u * 512u) << "1,000 steps took " << grown << " bytes; one copy of the scene's RBTs is " << scene;
}

// ---------------------------------------------------------------- reset

TEST(Reset, RPutsEveryRobotAsInTheStartingSceneAsOneUndoableStep) {
  Session s;
  App& app = s.app;
  std::ostringstream ignored;
  const App fresh(AppOptions(), ignored);
  pick(app, "robot1");
  drag(app, MouseButton::Right, {200, 200}, {230, 180});
  pick(app, "robot2/left-elbow");
  drag(app, MouseButton::Left, {380, 200}, {400, 240});
  app.keyboard('p');
  app.mouse(MouseButton::Left, true, 256, 5);  // the sky
  app.mouse(MouseButton::Left, false, 256, 5);
  drag(app, MouseButton::Left, {250, 250}, {300, 240});  // the sky camera orbits
  const auto moved = allRbts(app);
  const RigTForm sky = app.scene().sky->getRbt();
  const size_t steps = app.history().undoCount();

  app.keyboard(keyFor(KeyCommand::Reset));
  EXPECT_EQ(s.lastLine(), "reset: every robot as in the starting scene");
  for (const auto& visit : listPaths(fresh.scene().world)) {
    if (visit.shape) continue;
    const std::string name = visit.path.back()->getName();
    if (name == "sky" || name == "world") continue;
    const RigTForm a = rbtNode(app, name)->getRbt(), b = visit.path.back()->getRbt();
    EXPECT_TRUE(a.getTranslation() == b.getTranslation() && a.getRotation() == b.getRotation()) << name;
  }
  EXPECT_TRUE(app.scene().sky->getRbt().getTranslation() == sky.getTranslation()) << "the view stays";
  EXPECT_EQ(app.history().undoCount(), steps + 1);

  app.keyboard(keyFor(KeyCommand::Reset));
  EXPECT_EQ(s.lastLine(), "reset: every robot is already as in the starting scene");
  EXPECT_EQ(app.history().undoCount(), steps + 1);
  app.keyboard(keyFor(KeyCommand::Undo));
  EXPECT_EQ(s.lastLine(), "undo: 2 nodes");  // robot1 and robot2/left-elbow
  EXPECT_TRUE(identicalRbts(allRbts(app), moved));
}

// ---------------------------------------------------------------- keys

// The new keys are not the course's (Esc h s f v m p a space) nor those its next assignment takes
// for keyframes (space u n d i w y + - > <); those do nothing here.
TEST(Keys, TheNewKeysLeaveTheCoursesAndTheNextAssignmentsKeysFree) {
  const std::string taken = std::string("\x1bhsfvmpa ") + "undiwy+-><";
  for (const unsigned char key : {keyFor(KeyCommand::Undo), keyFor(KeyCommand::Redo), keyFor(KeyCommand::SavePose),
                                  keyFor(KeyCommand::LoadPose), keyFor(KeyCommand::Reset)})
    EXPECT_EQ(taken.find(static_cast<char>(key)), std::string::npos) << static_cast<int>(key);
  Session s;
  App& app = s.app;
  drag(app, MouseButton::Left, {250, 250}, {290, 230});
  const auto p = allRbts(app);
  for (const char key : std::string("undiwy+-><")) {
    EXPECT_EQ(app.keyboard(static_cast<unsigned char>(key)), KeyAction::None) << key;
    app.keyboardUp(static_cast<unsigned char>(key));
  }
  EXPECT_EQ(s.out.str(), "");
  EXPECT_TRUE(identicalRbts(allRbts(app), p));
  EXPECT_EQ(app.history().undoCount(), 1u);
  EXPECT_EQ(app.keyboard(keyFor(KeyCommand::SavePose)), KeyAction::SavePose);
  EXPECT_EQ(app.keyboard(keyFor(KeyCommand::LoadPose)), KeyAction::LoadPose);
}

TEST(Keys, HelpListsTheNewKeysAndSaysWhereARobotLooksAndHowFarTheBallTurns) {
  Session s;
  s.app.keyboard('h');
  const std::string help = s.out.str();
  // Each key's name, then its words on the same line (app/keys.h's table, whatever the padding).
  for (const auto& [key, words] :
       std::vector<std::pair<std::string, std::string>>{{"r", "reset every robot"},
                                                        {"Ctrl-Z", "undo"},
                                                        {"Ctrl-Y", "redo"},
                                                        {"Ctrl-S", "save the pose as pose-NNNN.json"},
                                                        {"Ctrl-O", "load the pose saved last"}}) {
    std::istringstream lines(help);
    bool found = false;
    for (std::string line; std::getline(lines, line);) {
      const size_t at = line.find_first_not_of(' ');
      if (at != std::string::npos && line.compare(at, key.size() + 1, key + " ") == 0 &&
          line.find(words) != std::string::npos)
        found = true;
    }
    EXPECT_TRUE(found) << key << " with '" << words << "' in:\n" << help;
  }
  for (const char* words : {"twice the angle", "between the two points on the ball",
                            "A robot's eye looks along its -z, away from the sky camera", "shows sky and ground only"})
    EXPECT_NE(help.find(words), std::string::npos) << words;
}

// ---------------------------------------------------------------- saving and loading poses

TEST_F(InTempFolder, CtrlSSavesNumberedStateFilesAndNeverOverwritesOne) {
  Session s;
  writeWholeFile("pose-0000.json", "an older file");
  SavedPoses poses;
  poses.run(s.app.keyboard(keyFor(KeyCommand::SavePose)), s.app, s.out);
  EXPECT_EQ(s.lastLine(), "pose saved: pose-0001.json");
  drag(s.app, MouseButton::Left, {250, 250}, {290, 230});
  poses.run(s.app.keyboard(keyFor(KeyCommand::SavePose)), s.app, s.out);
  EXPECT_EQ(s.lastLine(), "pose saved: pose-0002.json");
  EXPECT_EQ(readWholeFile("pose-0000.json"), "an older file");
  EXPECT_EQ(readWholeFile("pose-0002.json"), stateToJson(s.app)) << "the whole state, as --state-out writes it";
  EXPECT_EQ(nlohmann::json::parse(readWholeFile("pose-0001.json"))["format"], 1);
  EXPECT_EQ(dir_.entries(), (std::set<std::string>{"pose-0000.json", "pose-0001.json", "pose-0002.json"}));
}

TEST_F(InTempFolder, CtrlOLoadsTheLastSavedPoseAsOneUndoableStep) {
  Session s;
  App& app = s.app;
  SavedPoses poses;
  poses.run(KeyAction::LoadPose, app, s.out);
  EXPECT_EQ(s.lastLine(), "pose: no pose-NNNN.json to load here (Ctrl-S saves one)");
  pick(app, "robot1/right-elbow");
  drag(app, MouseButton::Left, {120, 200}, {160, 230});
  const auto saved = allRbts(app);
  poses.run(KeyAction::SavePose, app, s.out);
  app.keyboard(keyFor(KeyCommand::Reset));
  drag(app, MouseButton::Left, {250, 250}, {200, 250});
  const auto before = allRbts(app);
  const size_t steps = app.history().undoCount();

  poses.run(app.keyboard(keyFor(KeyCommand::LoadPose)), app, s.out);
  EXPECT_EQ(s.lastLine(), "pose loaded: pose-0000.json");
  EXPECT_TRUE(identicalRbts(allRbts(app), saved));
  EXPECT_EQ(app.history().undoCount(), steps + 1);
  app.undo();
  EXPECT_TRUE(identicalRbts(allRbts(app), before));

  // Another session (the program started again) loads the newest file of the folder.
  poses.run(KeyAction::SavePose, app, s.out);  // pose-0001.json: the current pose
  Session next;
  SavedPoses fresh;
  fresh.run(KeyAction::LoadPose, next.app, next.out);
  EXPECT_EQ(next.lastLine(), "pose loaded: pose-0001.json");
  EXPECT_TRUE(identicalRbts(allRbts(next.app), before));
}

TEST_F(InTempFolder, ABrokenSavedPoseIsAnErrorThatChangesNothing) {
  Session s;
  writeWholeFile("pose-0007.json", "{\"format\": 1, \"nodes\": [{\"name\": \"robot9\"}]}");
  const auto p = allRbts(s.app);
  SavedPoses poses;
  EXPECT_THROW(poses.run(KeyAction::LoadPose, s.app, s.out), PoseError);
  EXPECT_TRUE(identicalRbts(allRbts(s.app), p));
  EXPECT_EQ(s.app.history().undoCount(), 0u);
}
