// test_manipulation.cpp -- Task 3 (manipulating any part relative to the eye), driven through the
// App's own event handlers (keyboard, mouse, motion, display) on an OSMesa context, as the window
// drives them. Expected values are computed here, independently of asst4.cpp: world frames come from
// walking the scene graph in this file, screen points from App::projection() and the GL viewport
// mapping, and the arcball's rotation is rebuilt from the screen points as an axis-angle.
#include "app/graph/paths.h"
#include "app/app.h"
#include "arcball.h"
#include "app/files/image.h"
#include "front/headless/offscreen.h"
#include "support/window_pixel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr double kDegPerRad = 180.0 / kPi;
constexpr int kSize = 512;  // the course's window

// ---------------------------------------------------------------- harness

AppOptions appOptions(int width, int height) {
  AppOptions options;
  options.width = width;
  options.height = height;
  return options;
}

// One "window": an OSMesa context of the window's size and an App drawing into it.
struct Harness {
  OffscreenContext context;
  std::ostringstream out;
  App app;
  explicit Harness(int width = kSize, int height = kSize)
      : context(width, height, GlProfile::Core), app(appOptions(width, height), out) {
    app.initGL();
  }
  void resize(int width, int height) {
    context.resize(width, height);
    app.reshape(width, height);
  }
};

// ---------------------------------------------------------------- independent scene walk

struct Snapshot {
  std::map<std::string, RigTForm> local;       // each transform node's own RBT
  std::map<std::string, RigTForm> world;       // C(node), the root's RBT excluded
  std::map<std::string, Matrix4> worldMatrix;  // the same frames as plain matrix products (no renormalising)
};

void walk(const SgTransformNode& node, const RigTForm& parentFrame, const Matrix4& parentMatrix, bool isRoot,
          Snapshot& s) {
  const RigTForm rbt = node.getRbt();
  const RigTForm frame = isRoot ? RigTForm() : parentFrame * rbt;
  const Matrix4 matrix = isRoot ? Matrix4() : parentMatrix * rigTFormToMatrix(rbt);
  s.local[node.getName()] = rbt;
  s.world[node.getName()] = frame;
  s.worldMatrix[node.getName()] = matrix;
  for (int i = 0; i < node.getNumChildren(); ++i)
    if (auto child = std::dynamic_pointer_cast<SgTransformNode>(node.getChild(i)))
      walk(*child, frame, matrix, false, s);
}

Snapshot snapshot(const App& app) {
  Snapshot s;
  walk(*app.scene().world, RigTForm(), Matrix4(), true, s);
  return s;
}

std::shared_ptr<SgTransformNode> node(const App& app, const std::string& name) {
  auto found = findNodeByName(app.scene().world, name);
  if (!found) throw std::runtime_error("no node called '" + name + "' in the scene");
  return found;
}

std::shared_ptr<SgRbtNode> rbtNode(const App& app, const std::string& name) {
  auto found = std::dynamic_pointer_cast<SgRbtNode>(node(app, name));
  if (!found) throw std::runtime_error("'" + name + "' is not an SgRbtNode");
  return found;
}

// The first shape directly under transform node `joint` (the torso under a robot, the lower arm
// under an elbow), as a world matrix: C(joint) * affine.
Matrix4 shapeWorldMatrix(const App& app, const std::string& joint) {
  const auto parent = node(app, joint);
  for (int i = 0; i < parent->getNumChildren(); ++i)
    if (auto shape = std::dynamic_pointer_cast<SgShapeNode>(parent->getChild(i)))
      return rigTFormToMatrix(snapshot(app).world.at(joint)) * shape->getAffineMatrix();
  throw std::runtime_error("no shape under '" + joint + "'");
}

// A point of the unit shape under `joint` (its centre is (0,0,0); the arm's far end is (0,-0.5,0)).
Cvec3 shapePoint(const App& app, const std::string& joint, const Cvec3& unitShapePoint) {
  return Cvec3(shapeWorldMatrix(app, joint) * Cvec4(unitShapePoint, 1.0));
}

Cvec3 originOf(const App& app, const std::string& name) { return snapshot(app).world.at(name).getTranslation(); }

std::string parentName(const App& app, const std::string& name) {
  const SgPath path = findPath(app.scene().world, node(app, name));
  if (path.size() < 2) throw std::runtime_error("'" + name + "' has no parent");
  return path[path.size() - 2]->getName();
}

// ---------------------------------------------------------------- screen

Cvec3 toEye(const App& app, const Cvec3& world) {
  return Cvec3(inv(snapshot(app).world.at(app.eyeNode()->getName())) * Cvec4(world, 1.0));
}

// GL pixel coordinates of a world point, seen through the independent scene walk's eye frame.
Cvec2 toScreen(const App& app, const Cvec3& world) {
  return glPixelOfEyePoint(toEye(app, world), app.projection(), app.framebufferWidth(), app.framebufferHeight());
}

// Eye-space length of one pixel at eye-space depth z: the frustum's height there over the height.
double pixelSizeAt(const App& app, double z) {
  return -z * 2.0 * std::tan(app.fovY() * kPi / 360.0) / app.framebufferHeight();
}

// ---------------------------------------------------------------- input

void click(App& app, const Pixel& p) {
  app.mouse(MouseButton::Left, true, p.x, p.y);
  app.mouse(MouseButton::Left, false, p.x, p.y);
}

void clickToPick(App& app, const Pixel& p) {
  app.keyboard('p');
  click(app, p);
}

// p + a click on the projected centre of the shape under `joint`.
void pickPart(App& app, const std::string& joint) {
  const Pixel p = nearestWindowPixel(app, toScreen(app, shapePoint(app, joint, Cvec3(0, 0, 0))));
  if (p.x < 0 || p.y < 0 || p.x >= app.windowWidth() || p.y >= app.windowHeight())
    throw std::runtime_error("test set-up: " + joint + " is off screen from " + app.eyeNode()->getName());
  clickToPick(app, p);
}

// Press at `from`, `steps` motion events evenly to `to`, release there.
void drag(App& app, MouseButton button, const Pixel& from, const Pixel& to, int steps = 1) {
  app.mouse(button, true, from.x, from.y);
  for (int i = 1; i <= steps; ++i)
    app.motion(from.x + (to.x - from.x) * i / steps, from.y + (to.y - from.y) * i / steps);
  app.mouse(button, false, to.x, to.y);
}

// ---------------------------------------------------------------- rotations

// The arcball rotation for a drag from p0 to p1 (GL pixels) on a ball of screen radius r centred at
// c, built as an axis-angle: each point is lifted onto the sphere (z = sqrt(r^2 - d^2) inside the
// disc, on the silhouette outside), and the ball turns about v0 x v1 by twice the angle between them.
Quat expectedArcball(const Cvec2& p0, const Cvec2& p1, const Cvec2& c, double r) {
  auto lift = [&](const Cvec2& p) {
    const double dx = p[0] - c[0], dy = p[1] - c[1], d2 = dx * dx + dy * dy;
    const Cvec3 v(dx, dy, d2 < r * r ? std::sqrt(r * r - d2) : 0.0);
    return v * (1.0 / std::sqrt(dot(v, v)));
  };
  const Cvec3 v0 = lift(p0), v1 = lift(p1);
  const Cvec3 axis = cross(v0, v1);
  const double s = std::sqrt(dot(axis, axis));
  if (s < 1e-15) return Quat();
  const double angle = std::atan2(s, dot(v0, v1));  // between v0 and v1: half the turn
  return Quat(std::cos(angle), axis * (std::sin(angle) / s));
}

// How far apart two rotations are: the largest distance between the images of the unit axes
// (0 for the same rotation, whatever the sign of the quaternions).
double rotationDistance(const Quat& a, const Quat& b) {
  double worst = 0;
  for (int i = 0; i < 3; ++i) {
    const Cvec4 e(i == 0, i == 1, i == 2, 0);
    const Cvec4 d = a * e - b * e;
    worst = std::max(worst, std::sqrt(dot(d, d)));
  }
  return worst;
}

double rotationAngleDegrees(const Quat& q) {
  const double v = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return 2 * std::atan2(v, std::abs(q[0])) * kDegPerRad;
}

double distance(const Cvec3& a, const Cvec3& b) { return std::sqrt(dot(a - b, a - b)); }
double distance(const Cvec2& a, const Cvec2& b) { return std::sqrt(dot(a - b, a - b)); }

bool sameRbt(const RigTForm& a, const RigTForm& b) {
  return a.getTranslation() == b.getTranslation() && a.getRotation() == b.getRotation();
}

bool allFinite(const Snapshot& s) {
  for (const auto& [name, rbt] : s.local)
    if (!isFinite(rbt)) return false;
  for (const auto& [name, rbt] : s.world)
    if (!isFinite(rbt)) return false;
  return true;
}

// Every node other than `except` has exactly the RBT it had.
void expectOnlyChanged(const Snapshot& before, const Snapshot& after, const std::string& except) {
  ASSERT_EQ(before.local.size(), after.local.size());
  for (const auto& [name, rbt] : before.local) {
    if (name == except) continue;
    EXPECT_TRUE(sameRbt(rbt, after.local.at(name))) << name << " changed, but only " << except << " may";
  }
  if (!except.empty()) {
    EXPECT_FALSE(sameRbt(before.local.at(except), after.local.at(except))) << except << " did not move";
  }
}

// ---------------------------------------------------------------- Task 3: a picked joint

// Picks `joint` by clicking its lower arm, then drags the left button once from pressOffset to
// releaseOffset (GL pixels from the joint's projected origin) and checks the assignment's claims:
// only L changes, the joint turns about its own origin, and the world rotation of the lower arm
// becomes R' = R_eye Q R_eye^-1 R for the arcball rotation Q (in eye axes). Also checks that the
// pitfall A_s = A * C(s) would have predicted something else here.
void checkElbowDrag(App& app, const std::string& joint, const Cvec2& pressOffset, const Cvec2& releaseOffset) {
  pickPart(app, joint);
  ASSERT_TRUE(app.pickedNode()) << "the click on " << joint << "'s lower arm picked nothing";
  ASSERT_EQ(app.manipulatedNode()->getName(), joint);

  const Snapshot before = snapshot(app);
  const RigTForm cl = before.world.at(joint);                                        // C(l)
  const RigTForm cs = before.world.at(parentName(app, joint));                       // C(s)
  const Quat eyeRotation = before.world.at(app.eyeNode()->getName()).getRotation();  // R_eye
  const Cvec2 center = toScreen(app, cl.getTranslation());
  const Pixel press = nearestWindowPixel(app, center + pressOffset);
  const Pixel release = nearestWindowPixel(app, center + releaseOffset);

  drag(app, MouseButton::Left, press, release);
  const Snapshot after = snapshot(app);

  expectOnlyChanged(before, after, joint);
  EXPECT_LT(distance(after.world.at(joint).getTranslation(), cl.getTranslation()), 1e-9)
      << "the joint's world origin moved: it must turn about its own origin";

  const double radius = arcballScreenRadius(app.framebufferWidth(), app.framebufferHeight());
  const Quat q = expectedArcball(glPoint(app, press), glPoint(app, release), center, radius);
  ASSERT_GT(rotationAngleDegrees(q), 5.0) << "test set-up: the drag should turn the arcball noticeably";
  const Quat expected = eyeRotation * q * inv(eyeRotation) * cl.getRotation();
  EXPECT_LT(rotationDistance(after.world.at(joint).getRotation(), expected), 1e-9)
      << "the lower arm's world rotation is not R_eye Q R_eye^-1 R";

  // The pitfall: A_s = A * C(s) instead of inv(C(s)) * A. Its prediction must be far from what the
  // app did, so the checks above would have caught it.
  const RigTForm a = RigTForm(cl.getTranslation()) * RigTForm(eyeRotation);
  const RigTForm wrongAs = a * cs;
  const RigTForm wrongWorld = cs * doMtoOwrtA(RigTForm(q), before.local.at(joint), wrongAs);
  const double wrongGap = std::max(distance(wrongWorld.getTranslation(), after.world.at(joint).getTranslation()),
                                   rotationDistance(wrongWorld.getRotation(), after.world.at(joint).getRotation()));
  EXPECT_GT(wrongGap, 1e-3) << "A_s = A * C(s) would give the same result here: the test could not tell";
}

TEST(PickedJoint, LeftDragTurnsOnlyTheElbowAboutItsOriginByTheArcballInEyeAxes) {
  Harness h;
  checkElbowDrag(h.app, "robot1/right-elbow", Cvec2(30, 20), Cvec2(-25, 45));
}

TEST(PickedJoint, LeftDragOnAPosedRobotSeenFromRobot2TurnsTheElbowByTheArcballInEyeAxes) {
  Harness h;
  App& app = h.app;
  // A posed robot1 (every frame on the path rotated) ...
  rbtNode(app, "robot1")->setRbt(RigTForm(Cvec3(-2, 1, 0), Quat::makeYRotation(35) * Quat::makeXRotation(10)));
  rbtNode(app, "robot1/right-shoulder")->setRbt(RigTForm(Cvec3(0.5, 0.75, 0), Quat::makeZRotation(40)));
  rbtNode(app, "robot1/right-elbow")->setRbt(RigTForm(Cvec3(0, -0.7, 0), Quat::makeXRotation(25)));
  // ... seen from robot2, which turns its head left and a little down to look at it.
  app.keyboard('v');
  app.keyboard('v');
  ASSERT_EQ(app.eyeNode()->getName(), "robot2");
  drag(app, MouseButton::Left, {300, 250}, {210, 255});
  const Cvec3 forward = Cvec3(snapshot(app).world.at("robot2").getRotation() * Cvec4(0, 0, -1, 0));
  ASSERT_LT(forward[0], -0.9) << "set-up: robot2 should now look along -x, towards robot1";
  checkElbowDrag(app, "robot1/right-elbow", Cvec2(-35, 25), Cvec2(20, -30));
}

TEST(PickedJoint, PickingSetsTheManipulatedNodeAndTheBackgroundResetsItToTheEye) {
  Harness h;
  App& app = h.app;
  EXPECT_EQ(app.manipulatedNode(), app.eyeNode());
  pickPart(app, "robot2/right-knee");
  ASSERT_TRUE(app.pickedNode());
  EXPECT_EQ(app.manipulatedNode()->getName(), "robot2/right-knee");
  EXPECT_FALSE(app.pickingMode()) << "a pick ends picking mode";
  EXPECT_NE(app.title().find("manipulating: robot2/right-knee"), std::string::npos) << app.title();

  // The click that picks does not also drag: moving before releasing it changes nothing.
  const Snapshot before = snapshot(app);
  app.keyboard('p');
  const Pixel knee = nearestWindowPixel(app, toScreen(app, shapePoint(app, "robot2/right-knee", Cvec3(0, 0, 0))));
  app.mouse(MouseButton::Left, true, knee.x, knee.y);
  app.motion(knee.x + 40, knee.y + 30);
  app.mouse(MouseButton::Left, false, knee.x + 40, knee.y + 30);
  expectOnlyChanged(before, snapshot(app), "");

  clickToPick(app, {kSize / 2, 2});  // the sky above the scene
  EXPECT_FALSE(app.pickedNode());
  EXPECT_EQ(app.manipulatedNode(), app.eyeNode());
  EXPECT_NE(app.title().find("manipulating: sky"), std::string::npos) << app.title();
}

// ---------------------------------------------------------------- Task 3: translation

TEST(PickedRobot, RightDragMovesItInTheEyesXYPlaneByTheDraggedScreenDistance) {
  Harness h;
  App& app = h.app;
  const Pixel torso = nearestWindowPixel(app, toScreen(app, originOf(app, "robot1")));
  clickToPick(app, torso);
  ASSERT_TRUE(app.pickedNode());
  ASSERT_EQ(app.manipulatedNode()->getName(), "robot1");

  const Snapshot before = snapshot(app);
  const Cvec2 screenBefore = toScreen(app, originOf(app, "robot1"));
  const Cvec3 eyeBefore = toEye(app, originOf(app, "robot1"));
  const Pixel to{torso.x + 40, torso.y - 25};  // right and up: (+40, +25) in GL pixels
  drag(app, MouseButton::Right, torso, to, 5);
  const Snapshot after = snapshot(app);

  expectOnlyChanged(before, after, "robot1");
  const Cvec2 moved = toScreen(app, originOf(app, "robot1")) - screenBefore;
  EXPECT_NEAR(moved[0], 40.0, 1.0);
  EXPECT_NEAR(moved[1], 25.0, 1.0);
  EXPECT_NEAR(toEye(app, originOf(app, "robot1"))[2], eyeBefore[2], 1e-9) << "left the eye's x/y plane";
  EXPECT_LT(rotationDistance(after.local.at("robot1").getRotation(), before.local.at("robot1").getRotation()), 1e-12);
}

// Middle, left+right and space+left translate along the eye's z: dragging up by dy pixels moves the
// node dy pixel-sizes (at its depth) away from the eye, and not sideways.
TEST(PickedRobot, MiddleLeftRightAndSpaceLeftDragsMoveItAlongTheEyesZ) {
  Harness h;
  App& app = h.app;
  clickToPick(app, nearestWindowPixel(app, toScreen(app, originOf(app, "robot2"))));
  ASSERT_EQ(app.manipulatedNode()->getName(), "robot2");
  for (int variant = 0; variant < 3; ++variant) {
    SCOPED_TRACE(variant == 0 ? "middle" : variant == 1 ? "left+right" : "space+left");
    const Snapshot before = snapshot(app);
    const Cvec3 eyeBefore = toEye(app, originOf(app, "robot2"));
    const Pixel from{250, 300}, to{262, 270};  // 30 pixels up, 12 right
    if (variant == 0) {
      drag(app, MouseButton::Middle, from, to);
    } else if (variant == 1) {
      app.mouse(MouseButton::Left, true, from.x, from.y);
      app.mouse(MouseButton::Right, true, from.x, from.y);
      app.motion(to.x, to.y);
      app.mouse(MouseButton::Right, false, to.x, to.y);
      app.mouse(MouseButton::Left, false, to.x, to.y);
    } else {
      app.keyboard(' ');
      drag(app, MouseButton::Left, from, to);
      app.keyboardUp(' ');
    }
    expectOnlyChanged(before, snapshot(app), "robot2");
    const Cvec3 eyeAfter = toEye(app, originOf(app, "robot2"));
    EXPECT_NEAR(eyeAfter[0], eyeBefore[0], 1e-9);
    EXPECT_NEAR(eyeAfter[1], eyeBefore[1], 1e-9);
    EXPECT_NEAR(eyeAfter[2] - eyeBefore[2], -30 * pixelSizeAt(app, eyeBefore[2]), 1e-9);
    EXPECT_LT(rotationDistance(snapshot(app).local.at("robot2").getRotation(), before.local.at("robot2").getRotation()),
              1e-12);
  }
}

// ---------------------------------------------------------------- any eye

// With eye k (0 sky, 1 robot1, 2 robot2), a part visible from that eye is picked and dragged: a
// right drag moves its origin on screen exactly as the mouse moved; a left drag along the arcball
// at the arm's tip moves the tip on screen the way the mouse moved.
struct EyeCase {
  int vPresses;
  int turnPixels;  // an ego drag to the right by this many pixels (1 degree each) faces the eye
  const char* part;
};

void checkScreenSpaceMotion(const EyeCase& eyeCase, Cvec2& rightDragMotion) {
  Harness h;
  App& app = h.app;
  for (int i = 0; i < eyeCase.vPresses; ++i) app.keyboard('v');
  if (eyeCase.turnPixels != 0) drag(app, MouseButton::Left, {256, 256}, {256 + eyeCase.turnPixels, 256});
  pickPart(app, eyeCase.part);
  ASSERT_TRUE(app.pickedNode()) << "set-up: " << eyeCase.part << " is not visible from " << app.eyeNode()->getName();
  ASSERT_EQ(app.manipulatedNode()->getName(), eyeCase.part);

  // Right drag: (+30, +20) in GL pixels.
  {
    const Snapshot before = snapshot(app);
    const Cvec2 start = toScreen(app, originOf(app, eyeCase.part));
    const Pixel from = nearestWindowPixel(app, start + Cvec2(5, -8));
    drag(app, MouseButton::Right, from, {from.x + 30, from.y - 20}, 3);
    expectOnlyChanged(before, snapshot(app), eyeCase.part);
    rightDragMotion = toScreen(app, originOf(app, eyeCase.part)) - start;
    EXPECT_NEAR(rightDragMotion[0], 30.0, 1.0);
    EXPECT_NEAR(rightDragMotion[1], 20.0, 1.0);
  }
  // Left drag at the tip of the arm, along the arcball (counter-clockwise about its centre).
  {
    const Snapshot before = snapshot(app);
    const Cvec2 center = toScreen(app, originOf(app, eyeCase.part));
    const Cvec3 tipLocal(0, -0.5, 0);
    const Cvec2 tip = toScreen(app, shapePoint(app, eyeCase.part, tipLocal));
    const Cvec2 radial = (tip - center) * (1.0 / distance(tip, center));
    const Cvec2 along(-radial[1], radial[0]);
    const Pixel from = nearestWindowPixel(app, tip);
    const Pixel to = nearestWindowPixel(app, tip + along * 16.0);
    const Cvec2 dragged = glPoint(app, to) - glPoint(app, from);
    drag(app, MouseButton::Left, from, to, 4);
    expectOnlyChanged(before, snapshot(app), eyeCase.part);
    const Cvec2 tipMotion = toScreen(app, shapePoint(app, eyeCase.part, tipLocal)) - tip;
    const double length = std::sqrt(dot(tipMotion, tipMotion));
    EXPECT_GT(length, 2.0) << "the tip barely moved";
    EXPECT_GT(dot(tipMotion, dragged) / (length * std::sqrt(dot(dragged, dragged))), 0.9)
        << "the tip moved (" << tipMotion[0] << ", " << tipMotion[1] << ") for a drag of (" << dragged[0] << ", "
        << dragged[1] << ")";
  }
}

TEST(AnyEye, TheSameDragMovesThePickedPartTheSameWayOnScreenFromSkyRobot1AndRobot2) {
  const EyeCase cases[] = {
      {0, 0, "robot1/right-elbow"},    // the sky camera looks at both robots
      {1, 90, "robot2/left-elbow"},    // robot1 turns right (to +x) to face robot2
      {2, -90, "robot1/right-elbow"},  // robot2 turns left (to -x) to face robot1
  };
  std::vector<Cvec2> motions;
  for (const EyeCase& c : cases) {
    SCOPED_TRACE(std::string("eye after ") + std::to_string(c.vPresses) + " v presses, part " + c.part);
    Cvec2 motion;
    checkScreenSpaceMotion(c, motion);
    motions.push_back(motion);
  }
  for (size_t i = 1; i < motions.size(); ++i) EXPECT_LT(distance(motions[i], motions[0]), 1.0);
}

TEST(AnyEye, VCyclesSkyRobot1Robot2) {
  Harness h;
  const char* expected[] = {"sky", "robot1", "robot2", "sky"};
  for (const char* name : expected) {
    EXPECT_EQ(h.app.eyeNode()->getName(), name);
    // The view is inv(C(eye)): the eye's origin is at the eye-space origin.
    EXPECT_LT(distance(Cvec3(h.app.invEyeRbt() * Cvec4(originOf(h.app, name), 1)), Cvec3()), 1e-12);
    h.app.keyboard('v');
  }
}

// ---------------------------------------------------------------- the sky camera

void pickBackground(App& app) {
  clickToPick(app, {app.windowWidth() / 2, 2});  // the sky above the scene
  ASSERT_FALSE(app.pickedNode());
  ASSERT_EQ(app.manipulatedNode()->getName(), "sky");
}

TEST(SkyCamera, WorldSkyOrbitKeepsItsDistanceToTheOriginAndTheSceneFollowsTheMouse) {
  Harness h;
  App& app = h.app;
  pickBackground(app);
  ASSERT_TRUE(app.worldSkyMode());
  EXPECT_NE(app.title().find("(world-sky)"), std::string::npos) << app.title();

  const double distanceBefore = std::sqrt(dot(originOf(app, "sky"), originOf(app, "sky")));
  // Outside the ball the scene turns about the view axis with the mouse: robot1 (outside the
  // ball) follows a drag that goes round the centre.
  {
    const Cvec2 center = toScreen(app, Cvec3());
    const Cvec2 robot = toScreen(app, originOf(app, "robot1"));
    ASSERT_GT(distance(robot, center), arcballScreenRadius(app.framebufferWidth(), app.framebufferHeight()));
    const Cvec2 radial = (robot - center) * (1.0 / distance(robot, center));
    const Pixel from = nearestWindowPixel(app, robot);
    const Pixel to = nearestWindowPixel(app, robot + Cvec2(-radial[1], radial[0]) * 20.0);
    const Cvec2 dragged = glPoint(app, to) - glPoint(app, from);
    drag(app, MouseButton::Left, from, to, 4);
    const Cvec2 moved = toScreen(app, originOf(app, "robot1")) - robot;
    EXPECT_GT(dot(moved, dragged) / std::sqrt(dot(moved, moved) * dot(dragged, dragged)), 0.9);
    EXPECT_NEAR(std::sqrt(dot(originOf(app, "sky"), originOf(app, "sky"))), distanceBefore, 1e-9);
  }

  const Snapshot before = snapshot(app);
  const Cvec2 originOnScreen = toScreen(app, Cvec3());
  drag(app, MouseButton::Left, nearestWindowPixel(app, originOnScreen + Cvec2(20, 10)),
       nearestWindowPixel(app, originOnScreen + Cvec2(-40, 60)), 6);
  const Snapshot after = snapshot(app);
  expectOnlyChanged(before, after, "sky");
  EXPECT_NEAR(std::sqrt(dot(originOf(app, "sky"), originOf(app, "sky"))), distanceBefore, 1e-9);
  EXPECT_GT(rotationDistance(after.local.at("sky").getRotation(), before.local.at("sky").getRotation()), 0.1);
  EXPECT_LT(distance(toScreen(app, Cvec3()), originOnScreen), 1e-6) << "an orbit about the origin keeps it in place";

  // A right drag moves the scene (at the origin's depth) with the mouse.
  {
    const Cvec2 start = toScreen(app, Cvec3());
    drag(app, MouseButton::Right, {200, 200}, {235, 180}, 3);  // (+35, +20) in GL pixels
    const Cvec2 moved = toScreen(app, Cvec3()) - start;
    EXPECT_NEAR(moved[0], 35.0, 1.0);
    EXPECT_NEAR(moved[1], 20.0, 1.0);
  }
}

TEST(SkyCamera, SkySkyModeTurnsTheCameraInPlace) {
  Harness h;
  App& app = h.app;
  pickBackground(app);
  app.keyboard('m');
  ASSERT_FALSE(app.worldSkyMode());
  EXPECT_NE(h.out.str().find("sky-sky"), std::string::npos) << "m must say which mode it chose";
  EXPECT_NE(app.title().find("(sky-sky)"), std::string::npos) << app.title();

  const Snapshot before = snapshot(app);
  drag(app, MouseButton::Left, {200, 300}, {215, 300}, 3);  // 15 pixels right: turn the head right
  EXPECT_GT((snapshot(app).world.at("sky").getRotation() * Cvec4(0, 0, -1, 0))[0], 0.1)
      << "dragging right should turn the view to the right (the forward axis gains +x)";
  drag(app, MouseButton::Left, {200, 300}, {190, 280}, 2);
  const Snapshot after = snapshot(app);
  expectOnlyChanged(before, after, "sky");
  EXPECT_LT(distance(after.local.at("sky").getTranslation(), before.local.at("sky").getTranslation()), 1e-12);
  EXPECT_GT(rotationDistance(after.local.at("sky").getRotation(), before.local.at("sky").getRotation()), 0.1);

  app.keyboard('m');
  EXPECT_TRUE(app.worldSkyMode());
}

TEST(SkyCamera, MOnlyTogglesWhileTheSkyCameraIsTheEyeAndIsManipulated) {
  Harness h;
  App& app = h.app;
  pickPart(app, "robot1/left-knee");
  ASSERT_TRUE(app.pickedNode());
  app.keyboard('m');
  EXPECT_TRUE(app.worldSkyMode()) << "m with a part picked must not change the sky camera's frame";
}

// ---------------------------------------------------------------- a million drags

// The rotation of every node is unit length, and every world frame (as a plain matrix product of the
// nodes' RBTs, with no renormalising) has an orthonormal, right-handed rotation part.
void expectRigid(const App& app, long event) {
  const Snapshot s = snapshot(app);
  for (const auto& [name, rbt] : s.local) {
    ASSERT_TRUE(isFinite(rbt)) << name << " after event " << event;
    ASSERT_NEAR(norm(rbt.getRotation()), 1.0, 1e-9) << name << " after event " << event;
  }
  for (const auto& [name, m] : s.worldMatrix) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double d = 0;
        for (int k = 0; k < 3; ++k) d += m(k, i) * m(k, j);
        ASSERT_NEAR(d, i == j ? 1.0 : 0.0, 1e-9) << name << " columns " << i << "," << j << " after event " << event;
      }
    const double det = m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) -
                       m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
                       m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
    ASSERT_NEAR(det, 1.0, 1e-9) << name << " after event " << event;
    ASSERT_TRUE(std::isfinite(m(0, 3)) && std::isfinite(m(1, 3)) && std::isfinite(m(2, 3))) << name;
  }
}

TEST(RandomDrags, AMillionKeepEveryRotationUnitAndEveryFrameOrthonormal) {
  const int size = 256;
  Harness h(size, size);
  App& app = h.app;
  const Snapshot initial = snapshot(app);
  std::vector<std::string> parts;  // nodes with a shape: robots (torso) and joints
  for (const auto& [name, rbt] : initial.local)
    if (name.rfind("robot", 0) == 0) parts.push_back(name);
  std::mt19937 rng(20240604u);
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const MouseButton buttons[] = {MouseButton::Left, MouseButton::Middle, MouseButton::Right};
  bool down[3] = {false, false, false};
  int x = size / 2, y = size / 2, picks = 0;
  std::set<std::string> pickedNames;
  const long kEvents = 1000000, kDragLength = 250, kCheckEvery = 25000;

  for (long event = 0; event < kEvents; ++event) {
    if (event % kDragLength == 0) {  // end the drag; sometimes pick, change the eye or the sky mode
      for (int b = 0; b < 3; ++b)
        if (down[b]) {
          app.mouse(buttons[b], false, x, y);
          down[b] = false;
        }
      switch (uniform(0, 11)) {
        case 0:
        case 1: {  // click a random part's centre when it is in view, else a random pixel
          Pixel target{uniform(0, size - 1), uniform(0, size - 1)};
          const std::string& part = parts[static_cast<size_t>(uniform(0, static_cast<int>(parts.size()) - 1))];
          const Cvec3 centre = shapePoint(app, part, Cvec3(0, 0, 0));
          if (toEye(app, centre)[2] < -0.2) {
            const Pixel p = nearestWindowPixel(app, toScreen(app, centre));
            if (p.x >= 0 && p.y >= 0 && p.x < size && p.y < size) target = p;
          }
          clickToPick(app, target);
          ++picks;
          if (app.pickedNode()) pickedNames.insert(app.pickedNode()->getName());
          break;
        }
        case 2: app.keyboard('v'); break;
        case 3: app.keyboard('m'); break;
        case 4: app.keyboard(' '); break;
        case 5: app.keyboardUp(' '); break;
        default: break;
      }
      // Now and then the cameras come back into view: the sky camera to its start, the robots to
      // their start positions (keeping their rotations), so that picks keep reaching many parts.
      // Joints are never reset, nor the robots' rotations: their round-off accumulates all along.
      if (event % (20 * kDragLength) == 0) {
        app.scene().sky->setRbt(initial.local.at("sky"));
        for (const auto& robot : app.scene().robots)
          robot->setRbt(RigTForm(initial.local.at(robot->getName()).getTranslation(), robot->getRbt().getRotation()));
      }
      x = uniform(0, size - 1);
      y = uniform(0, size - 1);
      const int combination = uniform(1, 7);  // a non-empty set of buttons
      for (int b = 0; b < 3; ++b)
        if (combination & (1 << b)) {
          app.mouse(buttons[b], true, x, y);
          down[b] = true;
        }
    }
    if (uniform(0, 199) == 0) {  // now and then the mouse leaves the window by far
      x = uniform(-1000000, 1000000);
      y = uniform(-1000000, 1000000);
    } else {
      if (x < -size || x > 2 * size || y < -size || y > 2 * size) {
        x = uniform(0, size - 1);
        y = uniform(0, size - 1);
      }
      x += uniform(-15, 15);
      y += uniform(-15, 15);
    }
    app.motion(x, y);
    if ((event + 1) % kCheckEvery == 0) {
      expectRigid(app, event);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
  expectRigid(app, kEvents);
  EXPECT_GT(picks, 100);
  EXPECT_GE(pickedNames.size(), 10u) << "the picks should have reached many parts";
  int moved = 0;
  const Snapshot last = snapshot(app);
  for (const auto& [name, rbt] : initial.local) moved += !sameRbt(rbt, last.local.at(name));
  EXPECT_GT(moved, 10) << "the random drags should have moved many nodes; picked " << pickedNames.size();
}

// ---------------------------------------------------------------- degenerate input

// A 513 x 513 window with the sky camera at (0, 0, 4), unrotated: the world origin, the arcball's
// centre in world-sky mode, lands exactly on pixel (256, 256); the ball's radius is 128.25.
struct CenteredHarness : Harness {
  CenteredHarness() : Harness(513, 513) {
    app.scene().sky->setRbt(RigTForm(Cvec3(0, 0, 4)));
    pickBackground(app);
  }
  static constexpr int kCenter = 256;
};

TEST(Degenerate, PressAndReleaseWithoutMotionChangesNothing) {
  Harness h;
  App& app = h.app;
  for (int picked = 0; picked < 2; ++picked) {
    if (picked) pickPart(app, "robot1/right-elbow");
    const Snapshot before = snapshot(app);
    for (MouseButton b : {MouseButton::Left, MouseButton::Middle, MouseButton::Right}) {
      app.mouse(b, true, 300, 200);
      app.motion(300, 200);  // a motion event to the same pixel
      app.mouse(b, false, 300, 200);
    }
    expectOnlyChanged(before, snapshot(app), "");
  }
}

TEST(Degenerate, ADragFromExactlyTheArcballCentreTurnsByTheExpectedRotation) {
  CenteredHarness h;
  App& app = h.app;
  const int c = CenteredHarness::kCenter;
  const double r = 128.25;
  ASSERT_EQ(toScreen(app, Cvec3())[0], static_cast<double>(c));
  ASSERT_EQ(toScreen(app, Cvec3())[1], static_cast<double>(c));
  // The lift of the centre itself is the ball's pole.
  const Cvec3 pole = arcballSpherePoint(Cvec2(c, c), Cvec2(c, c), r);
  EXPECT_EQ(pole[0], 0.0);
  EXPECT_EQ(pole[1], 0.0);
  EXPECT_EQ(pole[2], 1.0);

  // A picked robot standing on the origin: its arcball centre is the pressed pixel's centre.
  rbtNode(app, "robot1")->setRbt(RigTForm(Cvec3(0, 0, 0)));
  clickToPick(app, {c, c});
  ASSERT_EQ(app.manipulatedNode()->getName(), "robot1");
  drag(app, MouseButton::Left, {c, c}, {c, c - 7});  // 7 pixels up
  const RigTForm robot = snapshot(app).local.at("robot1");
  ASSERT_TRUE(isFinite(robot));
  EXPECT_LT(distance(robot.getTranslation(), Cvec3()), 1e-12);
  // Up from the pole: a turn about -x (the ball's front goes up) by twice the angle between the
  // pole and the lifted point.
  EXPECT_LT(rotationDistance(robot.getRotation(), Quat::makeXRotation(-2 * std::asin(7 / r) * kDegPerRad)), 1e-9);

  // The sky camera in world-sky mode, pressed on the centre: it orbits by the inverse of the
  // arcball's rotation (about the world origin, with the eye's axes, here the world's).
  pickBackground(app);
  const RigTForm eyeBefore = snapshot(app).world.at("sky");
  drag(app, MouseButton::Left, {c, c}, {c + 10, c});
  const Snapshot after = snapshot(app);
  ASSERT_TRUE(allFinite(after));
  const Quat q = expectedArcball(Cvec2(c, c), Cvec2(c + 10, c), Cvec2(c, c), r);
  EXPECT_NEAR(rotationAngleDegrees(q), 2 * std::asin(10 / r) * kDegPerRad, 1e-9);
  EXPECT_LT(rotationDistance(after.world.at("sky").getRotation(), inv(q) * eyeBefore.getRotation()), 1e-9);
  EXPECT_LT(distance(after.world.at("sky").getTranslation(), Cvec3(inv(q) * Cvec4(eyeBefore.getTranslation(), 1))),
            1e-9);
}

TEST(Degenerate, OnTheRimTheBallIsContinuous) {
  // Exactly on the rim the lift is the silhouette point, from either side of the test.
  const double r = 100;
  for (double angle = 0; angle < 360; angle += 15) {
    const Cvec2 c(50.5, -20.25);
    const Cvec2 p = c + Cvec2(std::cos(angle / kDegPerRad), std::sin(angle / kDegPerRad)) * r;
    const Cvec3 v = arcballSpherePoint(p, c, r);
    EXPECT_NEAR(std::sqrt(dot(v, v)), 1.0, 1e-12);
    EXPECT_NEAR(v[2], 0.0, 1e-6);
  }
  const Cvec3 rim = arcballSpherePoint(Cvec2(100, 0), Cvec2(0, 0), 100);
  EXPECT_EQ(rim[0], 1.0);
  EXPECT_EQ(rim[2], 0.0);

  // Through the app: a press one pixel inside the rim, steps across it and along it.
  CenteredHarness h;
  App& app = h.app;
  const int c = CenteredHarness::kCenter;  // radius 128.25
  const Pixel path[] = {{c + 128, c}, {c + 129, c}, {c + 129, c - 1}, {c + 128, c - 2}, {c + 127, c - 3}};
  app.mouse(MouseButton::Left, true, path[0].x, path[0].y);
  for (size_t i = 1; i < std::size(path); ++i) {
    const Quat before = snapshot(app).local.at("sky").getRotation();
    app.motion(path[i].x, path[i].y);
    const Snapshot s = snapshot(app);
    ASSERT_TRUE(allFinite(s));
    const double step = rotationAngleDegrees(inv(before) * s.local.at("sky").getRotation());
    const double expected =
        rotationAngleDegrees(expectedArcball(glPoint(app, path[i - 1]), glPoint(app, path[i]), Cvec2(c, c), 128.25));
    EXPECT_NEAR(step, expected, 1e-6) << "step " << i;
    EXPECT_LT(step, 20.0) << "a one-pixel step near the rim jumped";
    EXPECT_GT(step, 0.0) << "step " << i;
  }
  app.mouse(MouseButton::Left, false, path[4].x, path[4].y);
}

TEST(Degenerate, OutsideTheBallTheDragTurnsAboutTheViewAxisByTwiceTheSweptAngle) {
  CenteredHarness h;
  App& app = h.app;
  const int c = CenteredHarness::kCenter;
  // From 200 pixels right of the centre to 45 degrees up-right, both outside the ball.
  drag(app, MouseButton::Left, {c + 200, c}, {c + 141, c - 141});
  const RigTForm sky = snapshot(app).local.at("sky");
  ASSERT_TRUE(isFinite(sky));
  // The scene turns 90 degrees counter-clockwise about the view axis; the camera the opposite way.
  EXPECT_LT(rotationDistance(sky.getRotation(), Quat::makeZRotation(-90)), 1e-9);
  EXPECT_LT(distance(sky.getTranslation(), Cvec3(0, 0, 4)), 1e-9);
}

TEST(Degenerate, FarOutsideTheWindowMovesABoundedAmount) {
  Harness h;
  App& app = h.app;
  clickToPick(app, nearestWindowPixel(app, toScreen(app, originOf(app, "robot1"))));
  ASSERT_EQ(app.manipulatedNode()->getName(), "robot1");
  const Cvec3 start = originOf(app, "robot1");
  const double pixel = pixelSizeAt(app, toEye(app, start)[2]);

  app.mouse(MouseButton::Right, true, 100, 200);
  app.motion(1000000, 200);
  ASSERT_TRUE(allFinite(snapshot(app)));
  const double moved = distance(originOf(app, "robot1"), start);
  EXPECT_GT(moved, 0.0);
  EXPECT_LE(moved, 6 * kSize * pixel) << "x = 1e6 flung the robot " << moved << " units";
  app.motion(INT_MIN, INT_MAX);
  app.motion(100, 200);
  app.mouse(MouseButton::Right, false, 100, 200);
  ASSERT_TRUE(allFinite(snapshot(app)));
  EXPECT_LE(distance(originOf(app, "robot1"), start), 1e-9) << "back where the drag started: back in place";

  // Rotations, from a press far outside and through far-off points, stay finite and unit.
  pickPart(app, "robot1/right-elbow");
  ASSERT_EQ(app.manipulatedNode()->getName(), "robot1/right-elbow");
  const Cvec3 elbow = originOf(app, "robot1/right-elbow");
  app.mouse(MouseButton::Left, true, 1000000, -1000000);
  app.motion(1000000, 1000000);
  app.motion(256, 256);
  app.motion(-1000000, 300);
  app.mouse(MouseButton::Left, false, -1000000, 300);
  const Snapshot s = snapshot(app);
  ASSERT_TRUE(allFinite(s));
  EXPECT_NEAR(norm(s.local.at("robot1/right-elbow").getRotation()), 1.0, 1e-12);
  EXPECT_LT(distance(s.world.at("robot1/right-elbow").getTranslation(), elbow), 1e-9) << "the elbow left its place";
}

TEST(Degenerate, AZeroSizeWindowIgnoresEventsAndRecovers) {
  Harness h;
  App& app = h.app;
  pickPart(app, "robot2/left-elbow");
  ASSERT_TRUE(app.pickedNode());
  const Snapshot before = snapshot(app);
  app.reshape(0, 0);
  for (MouseButton b : {MouseButton::Left, MouseButton::Middle, MouseButton::Right}) {
    app.mouse(b, true, 0, 0);
    app.motion(10, 20);
    app.motion(-5, 1000000);
    app.mouse(b, false, 10, 20);
  }
  app.keyboard('p');
  click(app, {0, 0});
  EXPECT_FALSE(app.pickAt(0, 0));
  app.display();  // nothing to draw into; must not throw or leave a GL error
  app.keyboard('v');
  app.keyboard('v');
  app.keyboard('v');
  EXPECT_TRUE(allFinite(snapshot(app)));
  EXPECT_TRUE(std::isfinite(app.fovY()));
  expectOnlyChanged(before, snapshot(app), "");

  // A press while the window is empty does not start a drag that jumps when the window returns.
  app.mouse(MouseButton::Right, true, 0, 0);
  app.reshape(kSize, kSize);
  app.motion(300, 300);
  app.mouse(MouseButton::Right, false, 300, 300);
  expectOnlyChanged(before, snapshot(app), "");

  // Back to a normal window, a drag works again.
  EXPECT_EQ(app.manipulatedNode()->getName(), "robot2/left-elbow");
  drag(app, MouseButton::Right, {100, 100}, {120, 100});
  expectOnlyChanged(before, snapshot(app), "robot2/left-elbow");
  EXPECT_TRUE(allFinite(snapshot(app)));
}

// ---------------------------------------------------------------- drawing the arcball

Image frame(Harness& h) {
  h.app.display();
  glFinish();
  return readFramebuffer(h.app.framebufferWidth(), h.app.framebufferHeight());
}

struct Difference {
  std::vector<Cvec2> pixels;  // GL pixel coordinates where the frames differ
};

Difference differ(const Image& a, const Image& b) {
  Difference d;
  for (int row = 0; row < a.height; ++row)
    for (int col = 0; col < a.width; ++col) {
      const size_t i = (static_cast<size_t>(row) * static_cast<size_t>(a.width) + static_cast<size_t>(col)) * 3;
      if (a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2])
        d.pixels.push_back(Cvec2(col, a.height - 1 - row));
    }
  return d;
}

// The arcball's frame minus the frame with `a` pressed: the change is a wireframe ball of screen
// radius ~r about `center` -- nothing outside the ball, edges near r all round, the disc not filled.
void expectWireframeBall(const Difference& d, const Cvec2& center, double r, bool allRound) {
  ASSERT_FALSE(d.pixels.empty()) << "a shows nothing different: the arcball is not drawn";
  double farthest = 0;
  const int kSectors = 16;
  std::vector<int> rimHits(kSectors, 0);
  for (const Cvec2& p : d.pixels) {
    const double dist = distance(p, center);
    farthest = std::max(farthest, dist);
    EXPECT_LE(dist, 1.15 * r + 2) << "changed pixel (" << p[0] << ", " << p[1] << ") is outside the ball";
    if (dist >= 0.9 * r && dist <= 1.12 * r) {
      const double angle = std::atan2(p[1] - center[1], p[0] - center[0]) + kPi;
      ++rimHits[std::min(kSectors - 1, static_cast<int>(angle / (2 * kPi) * kSectors))];
    }
  }
  EXPECT_GE(farthest, 0.95 * r) << "the ball's screen radius should be about " << r;
  if (allRound) {
    const auto covered = std::count_if(rimHits.begin(), rimHits.end(), [](int n) { return n > 0; });
    EXPECT_EQ(covered, kSectors) << "the ball's outline is not there all round";
  }
  const double disc = kPi * r * r;
  EXPECT_LT(static_cast<double>(d.pixels.size()), 0.6 * disc) << "the ball is filled, not a wireframe";
}

// Every changed pixel lies on the projection of the world-space ball the arcball stands for: the
// ray from the eye through the pixel's centre passes within the ball's radius (plus a line width)
// of its centre. The radius is r pixels at the centre's depth.
void expectInsideProjectedBall(const App& app, const Difference& d, const Cvec3& centerWorld, double r) {
  const Cvec3 c = toEye(app, centerWorld);
  const double pixel = pixelSizeAt(app, c[2]);
  const double radius = r * pixel, t = std::tan(app.fovY() * kPi / 360.0);
  const double w = app.framebufferWidth(), h = app.framebufferHeight();
  int outside = 0;
  for (const Cvec2& p : d.pixels) {
    const Cvec3 ray((2 * (p[0] + 0.5) / w - 1) * t * w / h, (2 * (p[1] + 0.5) / h - 1) * t, -1);
    const Cvec3 u = ray * (1.0 / std::sqrt(dot(ray, ray)));
    const Cvec3 off = c - u * dot(c, u);
    if (std::sqrt(dot(off, off)) > radius + 1.5 * pixel) ++outside;
  }
  EXPECT_EQ(outside, 0) << "of " << d.pixels.size() << " changed pixels, these are off the ball";
}

TEST(ArcballDrawing, WorldSkyBallHasAQuarterOfTheWindowAsRadiusAndAHidesIt) {
  Harness h;
  App& app = h.app;
  ASSERT_TRUE(app.arcballVisible());
  const Image shown = frame(h);
  app.keyboard('a');
  ASSERT_FALSE(app.arcballVisible());
  const Image hidden = frame(h);
  expectWireframeBall(differ(shown, hidden), toScreen(app, Cvec3()), 128, true);
  expectInsideProjectedBall(app, differ(shown, hidden), Cvec3(), 128);

  // Resized to 400 x 300: radius 75 about the origin's new screen point.
  h.resize(400, 300);
  const Image hidden2 = frame(h);
  app.keyboard('a');
  const Image shown2 = frame(h);
  expectWireframeBall(differ(shown2, hidden2), toScreen(app, Cvec3()), 75, true);
  expectInsideProjectedBall(app, differ(shown2, hidden2), Cvec3(), 75);
}

TEST(ArcballDrawing, APickedPartsBallIsCentredOnItsJoint) {
  Harness h;
  App& app = h.app;
  pickPart(app, "robot2/left-elbow");
  ASSERT_TRUE(app.pickedNode());
  const Image shown = frame(h);
  app.keyboard('a');
  const Image hidden = frame(h);
  // Off the view axis the ball's projection is an ellipse larger than r (perspective), and parts of
  // the robot hide some of it: check that what changed is on the ball, and reaches out to about r.
  const Difference d = differ(shown, hidden);
  expectInsideProjectedBall(app, d, originOf(app, "robot2/left-elbow"), 128);
  const Cvec2 center = toScreen(app, originOf(app, "robot2/left-elbow"));
  double farthest = 0;
  for (const Cvec2& p : d.pixels) farthest = std::max(farthest, distance(p, center));
  EXPECT_GE(farthest, 0.95 * 128);
  EXPECT_LT(static_cast<double>(d.pixels.size()), 0.6 * kPi * 128 * 128) << "the ball is filled, not a wireframe";
}

TEST(ArcballDrawing, NoBallInEgoMotionOrWhenItsCentreIsBehindTheEye) {
  Harness h;
  App& app = h.app;
  app.keyboard('v');  // robot1 is the eye, nothing picked: ego motion, no arcball
  Image shown = frame(h);
  app.keyboard('a');
  EXPECT_TRUE(differ(shown, frame(h)).pixels.empty());
  app.keyboard('a');

  app.keyboard('v');
  app.keyboard('v');
  ASSERT_EQ(app.eyeNode()->getName(), "sky");
  app.keyboard('m');  // sky-sky: ego motion, though the world origin is in full view
  ASSERT_FALSE(app.worldSkyMode());
  shown = frame(h);
  app.keyboard('a');
  EXPECT_TRUE(differ(shown, frame(h)).pixels.empty());
  app.keyboard('a');
  app.keyboard('m');

  // World-sky again, but the sky camera turned to look away from the origin.
  app.scene().sky->setRbt(RigTForm(Cvec3(0, 0.25, 4), Quat::makeYRotation(180)));
  shown = frame(h);
  app.keyboard('a');
  EXPECT_TRUE(differ(shown, frame(h)).pixels.empty());

  // And a rotation through that arcball does nothing.
  app.keyboard('a');
  const Snapshot before = snapshot(app);
  drag(app, MouseButton::Left, {200, 200}, {260, 230});
  expectOnlyChanged(before, snapshot(app), "");
}

// ---------------------------------------------------------------- the same gesture, any number of events

// The frames Task 3 manipulates in, each set up in a fresh window.
enum class Manipulating { PickedPart, WorldSky, SkySky, RobotEye };
const char* setupName(Manipulating s) {
  switch (s) {
    case Manipulating::PickedPart: return "picked robot2/left-elbow";
    case Manipulating::WorldSky: return "sky camera, world-sky";
    case Manipulating::SkySky: return "sky camera, sky-sky";
    case Manipulating::RobotEye: return "robot1 as the eye";
  }
  return "";
}
void prepare(App& app, Manipulating setup) {
  if (setup == Manipulating::PickedPart) pickPart(app, "robot2/left-elbow");
  if (setup == Manipulating::SkySky) app.keyboard('m');
  if (setup == Manipulating::RobotEye) app.keyboard('v');
}

enum class Gesture { Right, Middle, LeftRight, SpaceLeft };
const char* gestureName(Gesture g) {
  switch (g) {
    case Gesture::Right: return "right (x/y)";
    case Gesture::Middle: return "middle (z)";
    case Gesture::LeftRight: return "left+right (z)";
    case Gesture::SpaceLeft: return "space+left (z)";
  }
  return "";
}

// Presses the gesture's buttons at `from`, moves in `steps` motion events to `to`, releases.
void translateDrag(App& app, Gesture g, const Pixel& from, const Pixel& to, int steps) {
  if (g == Gesture::SpaceLeft) app.keyboard(' ');
  const MouseButton first = g == Gesture::Right    ? MouseButton::Right
                            : g == Gesture::Middle ? MouseButton::Middle
                                                   : MouseButton::Left;
  app.mouse(first, true, from.x, from.y);
  if (g == Gesture::LeftRight) app.mouse(MouseButton::Right, true, from.x, from.y);
  for (int i = 1; i <= steps; ++i)
    app.motion(from.x + (to.x - from.x) * i / steps, from.y + (to.y - from.y) * i / steps);
  if (g == Gesture::LeftRight) app.mouse(MouseButton::Right, false, to.x, to.y);
  app.mouse(first, false, to.x, to.y);
  if (g == Gesture::SpaceLeft) app.keyboardUp(' ');
}

// The course keeps the screen-to-eye scale it took at the press for the whole drag: a gesture moves
// the part (or the eye) by the same amount whether it arrives as 1 or 50 motion events, i.e. on a
// fast or a slow machine. Checked for every translation in every frame, against 1 event and, for z,
// against the distance the scale at the press gives: dy pixels of that size along the eye's z.
TEST(OneGesture, EveryTranslationIsTheSameForAnyNumberOfMotionEvents) {
  const Pixel from{250, 300}, to{262, 230};  // 70 pixels up, 12 right
  for (const Manipulating setup :
       {Manipulating::PickedPart, Manipulating::WorldSky, Manipulating::SkySky, Manipulating::RobotEye}) {
    Harness h;
    App& app = h.app;
    prepare(app, setup);
    const auto moved = app.manipulatedNode();
    const RigTForm start = moved->getRbt();
    for (const Gesture g : {Gesture::Right, Gesture::Middle, Gesture::LeftRight, Gesture::SpaceLeft}) {
      SCOPED_TRACE(std::string(setupName(setup)) + ", " + gestureName(g));
      RigTForm oneEvent;
      for (const int steps : {1, 2, 3, 8, 50}) {
        moved->setRbt(start);
        translateDrag(app, g, from, to, steps);
        const RigTForm end = moved->getRbt();
        if (steps == 1) {
          oneEvent = end;
          EXPECT_GT(distance(end.getTranslation(), start.getTranslation()), 0.05) << "nothing moved";
          continue;
        }
        for (int i = 0; i < 3; ++i)
          EXPECT_NEAR(end.getTranslation()[i], oneEvent.getTranslation()[i], 1e-9) << steps << " events, axis " << i;
        EXPECT_LT(rotationDistance(end.getRotation(), oneEvent.getRotation()), 1e-12) << steps << " events";
      }
      if (setup == Manipulating::PickedPart && g != Gesture::Right) {
        // In eye space the joint moved 70 pixel-sizes (at its depth when pressed) along z, nothing else.
        moved->setRbt(start);
        const Cvec3 before = toEye(app, originOf(app, "robot2/left-elbow"));
        translateDrag(app, g, from, to, 8);
        const Cvec3 after = toEye(app, originOf(app, "robot2/left-elbow"));
        EXPECT_NEAR(after[0], before[0], 1e-9);
        EXPECT_NEAR(after[1], before[1], 1e-9);
        EXPECT_NEAR(after[2] - before[2], -70 * pixelSizeAt(app, before[2]), 1e-9);
      }
    }
  }
}

// A z translation as a user makes it: p, a click on robot1's right upper arm, a middle drag 60 pixels up.
TEST(OneGesture, TheShoulderMovesTheSameInOneTwoAndEightEvents) {
  std::vector<double> z;
  for (const int steps : {1, 2, 8}) {
    Harness h;
    clickToPick(h.app, {113, 94});
    ASSERT_EQ(h.app.manipulatedNode()->getName(), "robot1/right-shoulder");
    drag(h.app, MouseButton::Middle, {113, 94}, {113, 154}, steps);
    z.push_back(rbtNode(h.app, "robot1/right-shoulder")->getRbt().getTranslation()[2]);
  }
  EXPECT_GT(std::abs(z[0]), 0.1) << "the drag did not move the shoulder along z";
  EXPECT_NEAR(z[1], z[0], 1e-9);
  EXPECT_NEAR(z[2], z[0], 1e-9);
}

// A new press takes the scale again at the new depth: after a z drag the next one moves by pixels
// of the size where the part now is.
TEST(OneGesture, TheNextPressTakesTheScaleAtTheNewDepth) {
  Harness h;
  App& app = h.app;
  pickPart(app, "robot2/left-elbow");
  translateDrag(app, Gesture::Middle, {250, 300}, {250, 200}, 4);  // away from the eye
  const Cvec3 before = toEye(app, originOf(app, "robot2/left-elbow"));
  translateDrag(app, Gesture::Middle, {250, 300}, {250, 260}, 4);
  const Cvec3 after = toEye(app, originOf(app, "robot2/left-elbow"));
  EXPECT_NEAR(after[2] - before[2], -40 * pixelSizeAt(app, before[2]), 1e-9);
}

// During a z drag the arcball keeps the world size it had at the press (the course's arcball
// scale is not updated while translating in z), so on screen it shrinks as its centre moves away;
// at the release it takes its screen radius again.
TEST(ArcballDrawing, DuringAZDragTheBallKeepsItsSizeFromThePress) {
  for (const Gesture g : {Gesture::Middle, Gesture::LeftRight, Gesture::SpaceLeft}) {
    SCOPED_TRACE(gestureName(g));
    Harness h;
    App& app = h.app;
    const double zPress = toEye(app, Cvec3())[2];
    if (g == Gesture::SpaceLeft) app.keyboard(' ');
    const MouseButton first = g == Gesture::Middle ? MouseButton::Middle : MouseButton::Left;
    app.mouse(first, true, 256, 400);
    if (g == Gesture::LeftRight) app.mouse(MouseButton::Right, true, 256, 400);
    for (int i = 1; i <= 5; ++i) app.motion(256, 400 - 40 * i);  // 200 pixels up: the sky camera backs away
    const double zNow = toEye(app, Cvec3())[2];
    ASSERT_LT(zNow, zPress - 0.5) << "the world origin did not move away";
    const double radius = 128 * zPress / zNow;  // 128 pixels at the press, seen from further away
    const Image shown = frame(h);
    app.keyboard('a');
    const Image hidden = frame(h);
    app.keyboard('a');
    expectWireframeBall(differ(shown, hidden), toScreen(app, Cvec3()), radius, true);
    expectInsideProjectedBall(app, differ(shown, hidden), Cvec3(), radius);

    if (g == Gesture::LeftRight) app.mouse(MouseButton::Right, false, 256, 200);
    app.mouse(first, false, 256, 200);
    if (g == Gesture::SpaceLeft) app.keyboardUp(' ');
    const Image released = frame(h);
    app.keyboard('a');
    expectWireframeBall(differ(released, frame(h)), toScreen(app, Cvec3()), 128, true);
  }
}

}  // namespace
