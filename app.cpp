// The app's course code of Tasks 1 and 3 (see app.h), from the handout's asst4.cpp: drawing
// through the Drawer (Task 1), the eye and the manipulation of any node relative to it (Task 3).
// The rest of App is given code in other files, so that this one holds the assignment: the
// construction, the keys, the mouse and the click that picks (events.cpp), the frame and its
// shaders (views.cpp, with the ID view, triads and screenshots), undo and reset (history.cpp), the
// pick pass's GL state (pick/).
#include "app.h"

#include "arcball.h"
#include "oracle/standin.h"

namespace {
const double kEgoTranslateScale = 0.01;   // eye-space units per pixel where no depth applies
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

// ---------------------------------------------------------------- drawing (Task 1)

// In the grader's checks of other parts, the harness's own code stands in for a region's
// (oracle/standin.h), so that each check judges its own part alone; never in the window.
RigTForm App::viewRbt() const {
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
void App::drawScene(const ShaderState& ss) {
  glUseProgram(ss.program);
  sendProjectionMatrix(ss, projection());
  const RigTForm invEye = viewRbt();
  const Cvec3 light1 = Cvec3(invEye * Cvec4(kLight1, 1.0)), light2 = Cvec3(invEye * Cvec4(kLight2, 1.0));
  glUniform3f(ss.h_uLight, static_cast<float>(light1[0]), static_cast<float>(light1[1]), static_cast<float>(light1[2]));
  glUniform3f(ss.h_uLight2, static_cast<float>(light2[0]), static_cast<float>(light2[1]), static_cast<float>(light2[2]));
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
  const Cvec3 center = Cvec3(viewRbt() * Cvec4(arcballCenterWorld(), 1.0));
  if (manipulationFrame() == Frame::Ego || center[2] > -kEpsilon) return kEgoTranslateScale;
  return getScreenToEyeScale(center[2], fovY(), framebufferHeight_);
}

Cvec3 App::arcballCenterWorld() const {
  return manipulationFrame() == Frame::Object ? manipulationFrames().l.getTranslation() : Cvec3();  // C(l)'s origin
}

void App::applyMotion(const Cvec2& from, const Cvec2& to) {
  const double dx = to[0] - from[0], dy = to[1] - from[1];
  if (dx == 0 && dy == 0) return;
  const bool translateZ = translatingZ();
  const bool rotate = leftDown_ && !translateZ;
  const bool translateXY = rightDown_ && !translateZ;

  const Frame frame = manipulationFrame();
  const RigTForm eye = eyeRbt();
  const Cvec3 center = Cvec3(inv(eye) * Cvec4(arcballCenterWorld(), 1.0));  // eye space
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
