// Task 4's rule (statefile/robotrule.h) on real scenes: the reference's robots pass, robots of other
// proportions pass, and a robot missing a part, with a lower limb on the wrong joint, or with a
// left part on its right side fails, naming what is wrong.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "app.h"
#include "graph/paths.h"
#include "statefile/robotrule.h"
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
  EXPECT_NE(problems.find("left upper arm (robot1/left-shoulder)'s shape"), std::string::npos) << problems;
  EXPECT_NE(problems.find("is not on the robot's left (-x) side"), std::string::npos) << problems;
}

TEST(RobotRule, AHeadInsideTheTorsoFails) {
  std::ostringstream out;
  const App app(AppOptions(), out);
  node(app, "robot1/neck")->setRbt(RigTForm(Cvec3(0, -0.2, 0)));
  const std::string problems = joined(robotRuleProblems(stateOf(app), "robot1"));
  EXPECT_NE(problems.find("head (robot1/neck)'s shape"), std::string::npos) << problems;
  EXPECT_NE(problems.find("is not above the torso"), std::string::npos) << problems;
}
