// asst4.cpp: the course's code that Tasks 1, 3 and 4 change, under the handout's names. Task 1
// draws the scene graph through the Drawer from the eye's inverse (invEyeRbt, drawStuff); Task 3
// takes the eye from the accumulator (eyeRbt), cycles it with `v` (cycleEye), builds C(l), C(s)
// and the auxiliary frame A (manipulationFrames) and moves the node with A_s and doMtoOwrtA (the
// end of applyMotion, the handout's motion); Task 4 completes constructRobot. Task 2 is in
// picker.cpp and the accumulator in scenegraph.cpp. The rest of App is given code, one job to a
// file (app/README.md); the window's GLUT callbacks are the front end's (front/glut.cpp).
#include "app/app.h"

#include <string>
#include <vector>

#include "arcball.h"
#include "app/oracle/standin.h"
#include "app/scene.h"

namespace {

const double kEgoTranslateScale = 0.01;  // eye-space units per pixel where no depth applies

// The course's robot proportions (its constructRobot).
const double ARM_LEN = 0.7, ARM_THICK = 0.25, TORSO_LEN = 1.5, TORSO_THICK = 0.25, TORSO_WIDTH = 1;

}  // namespace

// TASK 1 BEGIN: your own includes, constants and helpers for Task 1
// TASK 1 STARTER
//| // Your #include lines, constants and helper functions for Task 1 go here: the grade
//| // compiles only the code inside the task regions, and the starter's code outside them.
// TASK 1 END

// TASK 3 BEGIN: your own includes, constants and helpers for Task 3
// TASK 3 STARTER
//| // Your #include lines, constants and helper functions for Task 3 go here: the grade
//| // compiles only the code inside the task regions, and the starter's code outside them.
// TASK 3 END

// TASK 4 BEGIN: your own includes, constants and helpers for Task 4
const double LEG_LEN = 0.9, LEG_THICK = 0.3, HEAD_RADIUS = 0.3;
// TASK 4 STARTER
//| // Your #include lines, constants and helper functions for Task 4 go here: the grade
//| // compiles only the code inside the task regions, and the starter's code outside them.
// TASK 4 END

// ---------------------------------------------------------------- drawing (Task 1)

// In the grader's checks of other parts, the harness's own code stands in for a region's
// (app/oracle/standin.h), so that each check judges its own part alone; never in the window.
RigTForm App::invEyeRbt() const {
  if (standingIn(StandIn::View)) return inv(eyeRbt());
  // TASK 1 BEGIN: the eye's inverse, what the Drawer starts from
  return inv(eyeRbt());
  // TASK 1 STARTER
//|   // TODO(Task 1): "you still need to get invEyeRbt from the current eye". eyeRbt() is the eye's
//|   // frame, C(eye) (Task 3 makes it any node's); the Drawer needs the RBT that takes world
//|   // coordinates to the eye's coordinates.
//|   return RigTForm();
  // TASK 1 END
}

// The handout's drawStuff: the lights in eye coordinates, then the scene graph.
void App::drawStuff(const ShaderState& ss) {
  glUseProgram(ss.program);
  sendProjectionMatrix(ss, projection());
  const RigTForm invEye = invEyeRbt();
  const Cvec3 light1 = Cvec3(invEye * Cvec4(kLight1, 1.0)), light2 = Cvec3(invEye * Cvec4(kLight2, 1.0));
  glUniform3f(ss.h_uLight, static_cast<float>(light1[0]), static_cast<float>(light1[1]), static_cast<float>(light1[2]));
  glUniform3f(ss.h_uLight2, static_cast<float>(light2[0]), static_cast<float>(light2[1]),
              static_cast<float>(light2[2]));
  if (standingIn(StandIn::Drawing)) return standInDraw(*scene_.world, invEye, ss);
  // TASK 1 BEGIN: draw the scene graph with a Drawer
  Drawer drawer(invEye, ss);
  scene_.world->accept(drawer);
  // TASK 1 STARTER
//|   // TODO(Task 1): "Replace the code for drawing the ground and the two cubes with the following":
//|   //     Drawer drawer(invEyeRbt, curSS);
//|   //     g_world->accept(drawer);
//|   // Here the eye's inverse is invEye, the shader state is ss and g_world is scene_.world.
  // TASK 1 END
}

// ---------------------------------------------------------------- viewing from any node (Task 3)

RigTForm App::eyeRbt() const {
  if (standingIn(StandIn::Eye)) return standInEyeRbt(scene_.world, eyeNode());
  // TASK 3 BEGIN: viewing from any node: C(eye) from the accumulator
  return getPathAccumRbt(scene_.world, eyeNode());
  // TASK 3 STARTER
//|   // TODO(Task 3): "suppose you want to view from the sky camera, which is g_skyNode in the scene
//|   // graph. You can simply use RigTForm eyeRbt = getPathAccumRbt(g_world, g_skyNode); ... In fact,
//|   // you can use the frame associated with any transform node as the eye frame." The eye is
//|   // eyeNode() and g_world is scene_.world. Until then the eye's own RBT stands in.
//|   return eyeNode()->getRbt();
  // TASK 3 END
}

void App::cycleEye() {
  // TASK 3 BEGIN: viewing from any node: v cycles the eye
  eyeIndex_ = (eyeIndex_ + 1) % eyes_.size();
  // TASK 3 STARTER
//|   // TODO(Task 3): "when 'v' is pressed, you alternate between g_skyNode, g_robot1Node, and
//|   // g_robot2Node as the eye frame." eyes_ holds them in that order and eyeIndex_ says which one
//|   // is the eye (eyeNode()).
  // TASK 3 END
}

// ---------------------------------------------------------------- manipulating any node (Task 3)

// The course's conventions (docs/course.md): a picked part other than the eye moves about A; with
// nothing picked the sky camera orbits the world origin in world-sky mode; everything else (a robot
// eye with nothing picked, the picked node being the eye itself, sky-sky mode) is ego motion.
App::Frame App::manipulationFrame() const {
  if (const auto picked = pickedNode()) return picked == eyeNode() ? Frame::Ego : Frame::Object;
  if (eyeNode() == scene_.sky && worldSky_) return Frame::WorldSky;
  return Frame::Ego;
}

bool App::arcballInUse() const { return manipulationFrame() != Frame::Ego; }

App::ManipulationFrames App::manipulationFrames() const {
  const Frame frame = manipulationFrame();
  const std::shared_ptr<SgRbtNode> l = manipulatedNode();
  const RigTForm eye = eyeRbt();  // C(e)
  ManipulationFrames f;
  // TASK 3 BEGIN: C(l), C(s) and the auxiliary frame A
  f.l = getPathAccumRbt(scene_.world, l);
  f.s = getPathAccumRbt(scene_.world, l, 1);
  switch (frame) {
    case Frame::Object: f.a = transFact(f.l) * linFact(eye); break;
    case Frame::WorldSky: f.a = linFact(eye); break;
    case Frame::Ego: f.a = eye; break;
  }
  // TASK 3 STARTER
//|   // TODO(Task 3): f.l is C(l), the world frame of the node l that moves, and f.s is C(s), that of
//|   // its parent s. "getPathAccumRbt(w, l) = OSL = C(l)" and "Recall that you can get C(s) by
//|   // calling getPathAccumRbt(g_world, l, 1)" (g_world is scene_.world).
//|   // f.a is the auxiliary frame the motion is applied about. For a picked part (Frame::Object):
//|   // "You will need to compute A = (C(l))_T (C(e))_R, where l is the elbow frame and e is the eye
//|   // frame" (C(e) is eye; rigtform.h has transFact and linFact). With nothing picked, as in the
//|   // quaternion assignment: the world-sky orbit (Frame::WorldSky) turns about the world's origin
//|   // with the eye's axes, and ego motion (Frame::Ego) happens in the eye's own frame.
//|   (void)frame;
//|   (void)l;
//|   (void)eye;
  // TASK 3 END
  return f;
}

bool App::translatingZ() const { return middleDown_ || (leftDown_ && rightDown_) || (leftDown_ && spaceDown_); }

double App::translateScale() const {
  const Cvec3 center = arcballCenterEye();
  if (manipulationFrame() == Frame::Ego || center[2] > -kEpsilon) return kEgoTranslateScale;
  return getScreenToEyeScale(center[2], fovY(), framebufferHeight_);
}

Cvec3 App::arcballCenterWorld() const {
  return manipulationFrame() == Frame::Object ? manipulationFrames().l.getTranslation() : Cvec3();  // C(l)'s origin
}

Cvec3 App::arcballCenterEye() const { return Cvec3(invEyeRbt() * Cvec4(arcballCenterWorld(), 1.0)); }

void App::applyMotion(const Cvec2& from, const Cvec2& to) {
  const double dx = to[0] - from[0], dy = to[1] - from[1];
  if (dx == 0 && dy == 0) return;
  const bool translateZ = translatingZ();
  const bool rotate = leftDown_ && !translateZ;
  const bool translateXY = rightDown_ && !translateZ;

  const Frame frame = manipulationFrame();
  const Cvec3 center = arcballCenterEye();
  const bool centerInFront = frame != Frame::Ego && center[2] < -kEpsilon;
  // Translation follows the mouse at the depth of what moves when the drag began.
  const double scale = dragScale_.value_or(translateScale());

  RigTForm m;  // M, the motion, expressed in the eye's axes
  if (rotate) {
    if (frame == Frame::Ego) {
      m = RigTForm(Quat::makeXRotation(-dy) * Quat::makeYRotation(dx));
    } else {
      if (!centerInFront) return;  // an arcball behind the eye turns nothing
      const Cvec2 c = getScreenSpaceCoord(center, projection(), framebufferWidth_, framebufferHeight_);
      const double radius = arcballScreenRadius(framebufferWidth_, framebufferHeight_);
      m = RigTForm(arcballRotation(arcballSpherePoint(from, c, radius), arcballSpherePoint(to, c, radius)));
    }
  } else if (translateXY) {
    m = RigTForm(Cvec3(dx, dy, 0) * scale);
  } else if (translateZ) {
    m = RigTForm(Cvec3(0, 0, -dy) * scale);
  } else {
    return;
  }

  history_.noteBeforeChange(manipulatedNode());  // so that Ctrl-Z can undo what the region does
  // TASK 3 BEGIN: manipulating any node: A_s and doMtoOwrtA
  if (frame == Frame::WorldSky || (frame == Frame::Ego && rotate)) m = inv(m);
  const ManipulationFrames f = manipulationFrames();
  const auto node = manipulatedNode();
  node->setRbt(doMtoOwrtA(m, node->getRbt(), inv(f.s) * f.a));
  // TASK 3 STARTER
//|   // TODO(Task 3): "We would like to do M to the elbow, with respect to a, but in our
//|   // representation, we store (and wish to update) the relationship between the elbow and the
//|   // shoulder ... So you will need to calculate a matrix A_s from A, such that a = s A_s. Then you
//|   // can call L = doMtoOwrtA(M, L, A_s)." The node that moves is manipulatedNode(), L its RBT
//|   // (getRbt / setRbt); manipulationFrames() gives C(s) and A. As in the quaternion assignment,
//|   // the world-sky orbit (Frame::WorldSky) and an ego rotation (Frame::Ego with rotate) use the
//|   // inverse motion, so that the scene follows the mouse and dragging right turns the head right.
//|   (void)m;
  // TASK 3 END
}

// ---------------------------------------------------------------- the complete robot (Task 4)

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
// its joint), all under the robot node; app/scene.h's JointDesc and ShapeDesc say what a row holds.
// Given code builds them (robotFromTables, app/sceneinit.cpp).
std::shared_ptr<SgRbtNode> constructRobot(const Scene& scene, const std::shared_ptr<SgTransformNode>& parent,
                                          const std::string& name, const RigTForm& rbt, const Cvec3& color,
                                          RobotParts parts) {
  const bool complete = parts == RobotParts::Complete;
  return robotFromTables(scene, parent, name, rbt, color, {&kCourseJoints, complete ? &kJoints : nullptr},
                         {&kCourseShapes, complete ? &kShapes : nullptr});
}
