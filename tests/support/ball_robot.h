// A Task 4 robot as students often build it: a ball at every joint listed before its limb, hidden in
// the torso or the limb above (hips 0.1 inside the torso); hands, feet, eyes after. The same rows as
// tests/grading/right-answers/06-task4-balls-at-the-joints-first.patch writes in asst4.cpp.
#pragma once

#include <memory>
#include <stdexcept>
#include <vector>

#include "app/app.h"
#include "app/scene.h"

namespace ballrobot {

const double ARM_LEN = 0.7, ARM_THICK = 0.25, TORSO_LEN = 1.5, TORSO_THICK = 0.25, TORSO_WIDTH = 1;
const double LEG_LEN = 0.9, LEG_THICK = 0.3, HEAD_RADIUS = 0.3, BALL = 0.1, HAND = 0.15;

// The course's joints and shapes first (asst4.cpp's kCourseJoints, kCourseShapes), then Task 4's.
inline const std::vector<JointDesc>& joints() {
  static const std::vector<JointDesc> rows = {
      {"right-shoulder", "", Cvec3(TORSO_WIDTH / 2, TORSO_LEN / 2, 0)},
      {"right-elbow", "right-shoulder", Cvec3(ARM_LEN, 0, 0)},
      {"neck", "", Cvec3(0, TORSO_LEN / 2, 0)},
      {"left-shoulder", "", Cvec3(-TORSO_WIDTH / 2, TORSO_LEN / 2, 0)},
      {"left-elbow", "left-shoulder", Cvec3(-ARM_LEN, 0, 0)},
      {"left-hip", "", Cvec3(-TORSO_WIDTH / 4, -TORSO_LEN / 2 + 0.1, 0)},
      {"left-knee", "left-hip", Cvec3(0, -BALL - LEG_LEN, 0)},
      {"right-hip", "", Cvec3(TORSO_WIDTH / 4, -TORSO_LEN / 2 + 0.1, 0)},
      {"right-knee", "right-hip", Cvec3(0, -BALL - LEG_LEN, 0)},
  };
  return rows;
}

inline const std::vector<ShapeDesc>& shapes() {
  const Cvec3 ball(BALL, BALL, BALL), hand(HAND, HAND, HAND), eye(0.05, 0.05, 0.05);
  const Cvec3 arm(ARM_LEN, ARM_THICK, ARM_THICK), leg(LEG_THICK, LEG_LEN, LEG_THICK);
  static const std::vector<ShapeDesc> rows = {
      {"", Cvec3(0, 0, 0), Cvec3(TORSO_WIDTH, TORSO_LEN, TORSO_THICK), false},
      {"right-shoulder", Cvec3(ARM_LEN / 2, 0, 0), arm, false},
      {"right-elbow", Cvec3(ARM_LEN / 2, 0, 0), arm, false},
      {"neck", Cvec3(0, 0, 0), ball, true},
      {"neck", Cvec3(0, HEAD_RADIUS + 0.05, 0), Cvec3(HEAD_RADIUS, HEAD_RADIUS, HEAD_RADIUS), true},
      {"neck", Cvec3(-0.1, HEAD_RADIUS + 0.1, HEAD_RADIUS - 0.03), eye, true},
      {"neck", Cvec3(0.1, HEAD_RADIUS + 0.1, HEAD_RADIUS - 0.03), eye, true},
      {"left-shoulder", Cvec3(0, 0, 0), ball, true},
      {"left-shoulder", Cvec3(-ARM_LEN / 2, 0, 0), arm, false},
      {"left-elbow", Cvec3(0, 0, 0), ball, true},
      {"left-elbow", Cvec3(-ARM_LEN / 2, 0, 0), arm, false},
      {"left-elbow", Cvec3(-ARM_LEN - HAND / 2, 0, 0), hand, true},
      {"right-shoulder", Cvec3(0, 0, 0), ball, true},
      {"right-elbow", Cvec3(0, 0, 0), ball, true},
      {"right-elbow", Cvec3(ARM_LEN + HAND / 2, 0, 0), hand, true},
      {"left-hip", Cvec3(0, 0, 0), ball, true},
      {"left-hip", Cvec3(0, -BALL - LEG_LEN / 2, 0), leg, false},
      {"left-knee", Cvec3(0, 0, 0), ball, true},
      {"left-knee", Cvec3(0, -LEG_LEN / 2, 0), leg, false},
      {"left-knee", Cvec3(0, -LEG_LEN - HAND / 2, 0.05), hand, true},
      {"right-hip", Cvec3(0, 0, 0), ball, true},
      {"right-hip", Cvec3(0, -BALL - LEG_LEN / 2, 0), leg, false},
      {"right-knee", Cvec3(0, 0, 0), ball, true},
      {"right-knee", Cvec3(0, -LEG_LEN / 2, 0), leg, false},
      {"right-knee", Cvec3(0, -LEG_LEN - HAND / 2, 0.05), hand, true},
  };
  return rows;
}

}  // namespace ballrobot

// Rebuilds every robot of app's scene as the ball-jointed robot, in place: the robot nodes stay
// (the app's eyes and robots list still name them), their children are the new robot's, in the
// colour of each robot's torso.
inline void giveRobotsBallJoints(const App& app) {
  for (const auto& robot : app.scene().robots) {
    std::shared_ptr<MyShapeNode> torso;
    for (int i = 0; i < robot->getNumChildren() && !torso; ++i)
      torso = std::dynamic_pointer_cast<MyShapeNode>(robot->getChild(i));
    if (!torso) throw std::logic_error("giveRobotsBallJoints: " + robot->getName() + " has no torso shape");
    const auto scratch = std::make_shared<SgRootNode>("scratch");
    const auto built = robotFromTables(app.scene(), scratch, robot->getName(), robot->getRbt(), torso->getColor(),
                                       {&ballrobot::joints()}, {&ballrobot::shapes()});
    while (robot->getNumChildren() > 0) robot->removeChild(robot->getChild(0));
    while (built->getNumChildren() > 0) {
      const auto child = built->getChild(0);
      built->removeChild(child);
      robot->addChild(child);
    }
  }
}
