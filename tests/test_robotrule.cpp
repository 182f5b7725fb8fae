// Task 4's rule (session/statefile/robotrule.h) on real scenes: the reference's, posed and ball-jointed robots
// pass (a part is all its shapes); a missing part, a lower limb on the wrong joint, a left part on
// the right side or a head inside the torso fails, naming what is wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "app/app.h"
#include "app/graph/paths.h"
#include "support/ball_robot.h"
#include "session/statefile/robotrule.h"
#include "session/statejson.h"

namespace {

SceneState stateOf(const App& app) { return parseStateFile(stateToJson(app), "state"); }

std::string joined(const std::vector<std::string>& problems) {
  std::string all;
  for (const auto& p : problems) all += p + "\n";
  return all;
}

std::shared_ptr<SgRbtNode> node(const App& app, const std::string& name) {
  return std::dynamic_pointer_cast<SgRbtNode>(findNodeByName(app.scene().world, name));
}

}  // namespace

TEST(RobotRule, TheReferencesRobotsAreComplete) {
  std::ostringstream out;
  const App app(AppOptions(), out);
  EXPECT_EQ(joined(robotRuleProblems(stateOf(app), "robot1")), "");
  EXPECT_EQ(joined(robotRuleProblems(stateOf(app), "robot2")), "");
}

TEST(RobotRule, PosedAndMovedRobotsStayCompleteInTheirOwnFrame) {
  std::ostringstream out;
  const App app(AppOptions(), out);
  app.scene().robots[0]->setRbt(RigTForm(Cvec3(3, -1, 2), Quat::makeYRotation(150) * Quat::makeZRotation(30)));
  EXPECT_EQ(joined(robotRuleProblems(stateOf(app), "robot1")), "");
}

TEST(RobotRule, TheCoursesPartialRobotLacksTask4sParts) {
  std::ostringstream out;
  AppOptions options;
  options.robotParts = RobotParts::CourseOnly;
  const App app(options, out);
  const std::string problems = joined(robotRuleProblems(stateOf(app), "robot1"));
  EXPECT_NE(problems.find("the head (robot1/neck) is missing"), std::string::npos) << problems;
  EXPECT_NE(problems.find("the left lower leg (robot1/left-knee) is missing"), std::string::npos) << problems;
  EXPECT_EQ(problems.find("right upper arm"), std::string::npos) << problems;  // the course gives it
  EXPECT_EQ(joined(robotRuleProblems(stateOf(app), "robot3")), "there is no node 'robot3'\n");
}

TEST(RobotRule, ALowerLegOnTheWrongJointFails) {
  std::ostringstream out;
  const App app(AppOptions(), out);
  const auto knee = node(app, "robot2/right-knee"), hip = node(app, "robot2/right-hip");
  hip->removeChild(knee);
  app.scene().robots[1]->addChild(knee);  // now under the torso
  const std::string problems = joined(robotRuleProblems(stateOf(app), "robot2"));
  EXPECT_NE(problems.find("robot2/right-knee) hangs from 'robot2', not from robot2/right-hip"), std::string::npos)
      << problems;
}

TEST(RobotRule, ALeftArmOnTheRightSideFails) {
  std::ostringstream out;
  const App app(AppOptions(), out);
  const auto shoulder = node(app, "robot1/left-shoulder");
  shoulder->setRbt(RigTForm(Cvec3(0.5, 0.75, 0), Quat::makeYRotation(180)));  // the arm now points +x
  const std::string problems = joined(robotRuleProblems(stateOf(app), "robot1"));
  EXPECT_NE(problems.find("left upper arm (robot1/left-shoulder), centred at"), std::string::npos) << problems;
  EXPECT_NE(problems.find("is not on the robot's left (-x) side"), std::string::npos) << problems;
}

TEST(RobotRule, AHeadInsideTheTorsoFails) {
  std::ostringstream out;
  const App app(AppOptions(), out);
  node(app, "robot1/neck")->setRbt(RigTForm(Cvec3(0, -0.2, 0)));
  const std::string problems = joined(robotRuleProblems(stateOf(app), "robot1"));
  EXPECT_NE(problems.find("head (robot1/neck), centred at"), std::string::npos) << problems;
  EXPECT_NE(problems.find("is not above the torso"), std::string::npos) << problems;
}

// A ball at every joint listed before its limb (the hip balls 0.1 inside the torso, the neck and
// shoulder balls on its edge), hands, feet and eyes: every part is where the rule says, judged by
// all its shapes. Judged by its first shape alone, the hip ball would be "not below the torso".
TEST(RobotRule, ARobotWithBallsAtTheJointsIsComplete) {
  std::ostringstream out;
  const App app(AppOptions(), out);
  giveRobotsBallJoints(app);
  const SceneState state = stateOf(app);
  EXPECT_EQ(joined(robotRuleProblems(state, "robot1")), "");
  EXPECT_EQ(joined(robotRuleProblems(state, "robot2")), "");
  // The test means something: the first shape of each hip is a ball whose centre is not below the
  // torso's bottom (y = -0.75 in the robot's frame), and the neck's is not above its top.
  SceneState firstShapesOnly = state;
  firstShapesOnly.shapes.clear();
  std::vector<std::string> seen;
  for (const ShapeState& shape : state.shapes) {
    if (std::find(seen.begin(), seen.end(), shape.parent) != seen.end()) continue;
    seen.push_back(shape.parent);
    firstShapesOnly.shapes.push_back(shape);
  }
  const std::string problems = joined(robotRuleProblems(firstShapesOnly, "robot1"));
  EXPECT_NE(problems.find("left upper leg (robot1/left-hip), centred at"), std::string::npos) << problems;
  EXPECT_NE(problems.find("is not below the torso"), std::string::npos) << problems;
  EXPECT_NE(problems.find("head (robot1/neck), centred at"), std::string::npos) << problems;
}

// A part is placed by all its shapes, so a ball does not excuse a limb: an upper leg whose joint is
// moved up to the torso's middle (its cube now mostly inside the torso, its ball at the centre)
// is not below the torso, and a ball-jointed left arm turned to the robot's right is on the right.
TEST(RobotRule, BallsAtTheJointsDoNotExcuseAMisplacedLimb) {
  std::ostringstream out;
  const App app(AppOptions(), out);
  giveRobotsBallJoints(app);
  node(app, "robot1/left-hip")->setRbt(RigTForm(Cvec3(-0.25, 0, 0)));
  node(app, "robot1/left-shoulder")->setRbt(RigTForm(Cvec3(0.5, 0.75, 0), Quat::makeYRotation(180)));
  const std::string problems = joined(robotRuleProblems(stateOf(app), "robot1"));
  EXPECT_NE(problems.find("left upper leg (robot1/left-hip), centred at (-0.250, -0.450"), std::string::npos)
      << problems;
  EXPECT_NE(problems.find("(the middle of the bounds of its 2 shapes), is not below the torso"), std::string::npos)
      << problems;
  EXPECT_NE(problems.find("left upper arm (robot1/left-shoulder), centred at (0.8"), std::string::npos) << problems;
  EXPECT_NE(problems.find("is not on the robot's left (-x) side"), std::string::npos) << problems;
}

// The sphere's bounds are its radius (the geometry's vertices), not a unit cube's half: a large
// head sphere centred just above the torso's top is above it, a small one centred inside is not.
TEST(RobotRule, AShapesBoundsAreItsGeometrys) {
  std::ostringstream out;
  const App app(AppOptions(), out);
  const SceneState state = stateOf(app);
  bool sawSphere = false;
  for (const ShapeState& shape : state.shapes) {
    if (shape.parent != "robot1/neck") continue;  // the head: a sphere of radius 1, scaled
    EXPECT_EQ(shape.lo[1], -1.0);
    EXPECT_EQ(shape.hi[1], 1.0);
    sawSphere = true;
  }
  EXPECT_TRUE(sawSphere);
  for (const ShapeState& shape : state.shapes) {
    if (shape.parent != "robot1") continue;  // the torso: the unit cube
    EXPECT_EQ(shape.lo[0], -0.5);
    EXPECT_EQ(shape.hi[0], 0.5);
  }
}
