// constructRobot from the assignment (see scene.h): the course's given robot, the torso and the
// right arm, and Task 4's region, where the rest of the robot goes. initScene (makeScene) is given
// code, in sceneinit.cpp.
#include "scene.h"

#include <string>
#include <vector>

namespace {

// The course's robot proportions (its constructRobot).
const double ARM_LEN = 0.7, ARM_THICK = 0.25, TORSO_LEN = 1.5, TORSO_THICK = 0.25, TORSO_WIDTH = 1;

}  // namespace

// TASK 4 BEGIN: your own includes, constants and helpers for Task 4
const double LEG_LEN = 0.9, LEG_THICK = 0.3, HEAD_RADIUS = 0.3;
// TASK 4 STARTER
//| // Your #include lines, constants and helper functions for Task 4 go here: the grade
//| // compiles only the code inside the task regions, and the starter's code outside them.
// TASK 4 END

namespace {

// The robot's joints: x is the robot's right, y up. The course gives the right arm, held out along
// +x: the shoulder at the torso's top corner, the elbow ARM_LEN further out.
const std::vector<JointDesc> kCourseJoints = {
    {"right-shoulder", "", Cvec3(TORSO_WIDTH / 2, TORSO_LEN / 2, 0)},
    {"right-elbow", "right-shoulder", Cvec3(ARM_LEN, 0, 0)},
};

// The course gives the torso and the right upper and lower arm, each arm cube centred half an arm
// out from its joint, ARM_LEN long.
const std::vector<ShapeDesc> kCourseShapes = {
    {"", Cvec3(0, 0, 0), Cvec3(TORSO_WIDTH, TORSO_LEN, TORSO_THICK), false},
    {"right-shoulder", Cvec3(ARM_LEN / 2, 0, 0), Cvec3(ARM_LEN, ARM_THICK, ARM_THICK), false},
    {"right-elbow", Cvec3(ARM_LEN / 2, 0, 0), Cvec3(ARM_LEN, ARM_THICK, ARM_THICK), false},
};

// The rest of the robot: joints whose parent is "" (the torso), a course joint or one above.
const std::vector<JointDesc> kJoints = {
    // TASK 4 BEGIN: the complete robot's joints
    {"neck", "", Cvec3(0, TORSO_LEN / 2, 0)},
    {"left-shoulder", "", Cvec3(-TORSO_WIDTH / 2, TORSO_LEN / 2, 0)},
    {"left-elbow", "left-shoulder", Cvec3(-ARM_LEN, 0, 0)},
    {"left-hip", "", Cvec3(-TORSO_WIDTH / 4, -TORSO_LEN / 2, 0)},
    {"left-knee", "left-hip", Cvec3(0, -LEG_LEN, 0)},
    {"right-hip", "", Cvec3(TORSO_WIDTH / 4, -TORSO_LEN / 2, 0)},
    {"right-knee", "right-hip", Cvec3(0, -LEG_LEN, 0)},
    // TASK 4 STARTER
//|     // TODO(Task 4): "add more joints and shapes to model a complete robot with at least the
//|     // following parts: head, left/right upper arm, left/right lower arm, left/right upper leg,
//|     // left/right lower leg." One joint per movable part, each in its parent joint's frame, like
//|     // the right arm's in kCourseJoints.
    // TASK 4 END
};

// The shapes of the rest of the robot, each on one of the joints above.
const std::vector<ShapeDesc> kShapes = {
    // TASK 4 BEGIN: the complete robot's shapes
    {"neck", Cvec3(0, HEAD_RADIUS + 0.05, 0), Cvec3(HEAD_RADIUS, HEAD_RADIUS, HEAD_RADIUS), true},
    {"left-shoulder", Cvec3(-ARM_LEN / 2, 0, 0), Cvec3(ARM_LEN, ARM_THICK, ARM_THICK), false},
    {"left-elbow", Cvec3(-ARM_LEN / 2, 0, 0), Cvec3(ARM_LEN, ARM_THICK, ARM_THICK), false},
    {"left-hip", Cvec3(0, -LEG_LEN / 2, 0), Cvec3(LEG_THICK, LEG_LEN, LEG_THICK), false},
    {"left-knee", Cvec3(0, -LEG_LEN / 2, 0), Cvec3(LEG_THICK, LEG_LEN, LEG_THICK), false},
    {"right-hip", Cvec3(0, -LEG_LEN / 2, 0), Cvec3(LEG_THICK, LEG_LEN, LEG_THICK), false},
    {"right-knee", Cvec3(0, -LEG_LEN / 2, 0), Cvec3(LEG_THICK, LEG_LEN, LEG_THICK), false},
    // TASK 4 STARTER
//|     // TODO(Task 4): the shapes of the parts your joints move: each a unit cube or unit sphere
//|     // (sphere = true), centred and scaled in its joint's frame.
    // TASK 4 END
};

}  // namespace

// The course's constructRobot: the tables above, the course's first, become the robot's joints
// (an SgRbtNode each, in table order, under its parent) and its shapes (a MyShapeNode each, under
// its joint), all under the robot node; scene.h's JointDesc and ShapeDesc say what a row holds.
// Given code builds them (robotFromTables, sceneinit.cpp).
std::shared_ptr<SgRbtNode> constructRobot(const Scene& scene, const std::shared_ptr<SgTransformNode>& parent,
                                          const std::string& name, const RigTForm& rbt, const Cvec3& color,
                                          RobotParts parts) {
  const bool complete = parts == RobotParts::Complete;
  return robotFromTables(scene, parent, name, rbt, color, {&kCourseJoints, complete ? &kJoints : nullptr},
                         {&kCourseShapes, complete ? &kShapes : nullptr});
}
