// Where click-part clicks (session/replay/partpixel.h): on a robot whose parts start with a hidden ball, its
// pixel hits each part's own joint, from the sky and from a robot, where its first shape's centre hits
// another part; the same scene gives the same pixel; a part that cannot be clicked is a clear error.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "app/app.h"
#include "app/graph/paths.h"
#include "app/oracle/pathproduct.h"
#include "app/oracle/raypick.h"
#include "session/replay/partpixel.h"
#include "support/ball_robot.h"
#include "support/test_support.h"
#include "support/window_pixel.h"

namespace {

const std::vector<std::string> kParts = {
    "",          "/neck",      "/left-shoulder", "/left-elbow", "/right-shoulder", "/right-elbow",
    "/left-hip", "/left-knee", "/right-hip",     "/right-knee"};

AppOptions sized(int width, int height) {
  AppOptions options;
  options.width = width;
  options.height = height;
  return options;
}

// The joint whose shape the oracle's ray through window pixel p hits first ("" for none), seen
// from the app's eye with the oracle's frames.
std::string jointHitAt(const App& app, int x, int y) {
  const auto& world = app.scene().world;
  const Cvec2 fb = app.toFramebuffer(x, y);
  const RayCaster caster(world, pathProductRbt(findPath(world, app.eyeNode())), app.projection(),
                         app.framebufferWidth(), app.framebufferHeight());
  const SgPathVisit* hit = caster.nearestShape(static_cast<int>(fb[0]), static_cast<int>(fb[1]));
  return hit ? hit->path.back()->getName() : "";
}

std::string errorOf(const App& app, const std::string& node) {
  try {
    partWindowPixel(app, node);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(ClickPart, HitsEveryPartOfABallJointedRobotWhereItsFirstShapesCentreMisses) {
  std::ostringstream out;
  App app(sized(1024, 512), out);  // the checks' window
  giveRobotsBallJoints(app);
  std::vector<std::string> missedByTheCentre;
  for (const std::string robot : {"robot1", "robot2"}) {
    for (const std::string& suffix : kParts) {
      const std::string part = robot + suffix;
      const PartPixel p = partWindowPixel(app, part);
      EXPECT_EQ(jointHitAt(app, p.x, p.y), part) << "click-part's pixel (" << p.x << ", " << p.y << ")";
      // The app's own click (App::pick, --pick ray) lands on the same part.
      const PickResult picked = app.pick(PickMethod::Ray, p.x, p.y);
      ASSERT_TRUE(picked) << part;
      EXPECT_EQ(picked.node->getName(), part);
      const Pixel centre = windowPixelOf(app, shapeCenter(app, part));
      if (jointHitAt(app, centre.x, centre.y) != part) missedByTheCentre.push_back(part);
    }
  }
  // The old rule (the centre of the joint's first shape) lands on another part for these: the
  // hip, knee and neck balls are hidden inside the torso or the upper leg from the sky camera.
  for (const std::string part :
       {"robot1/neck", "robot1/left-hip", "robot1/left-knee", "robot1/right-hip", "robot1/right-knee", "robot2/neck",
        "robot2/left-hip", "robot2/left-knee", "robot2/right-hip", "robot2/right-knee", "robot1/left-shoulder"})
    EXPECT_NE(std::find(missedByTheCentre.begin(), missedByTheCentre.end(), part), missedByTheCentre.end())
        << part << "'s first shape's centre is visible: this robot does not tell the rules apart";
}

TEST(ClickPart, HitsThePartFromARobotsEyeAndOnAHiDpiFramebuffer) {
  std::ostringstream out;
  App app(sized(512, 256), out);
  giveRobotsBallJoints(app);
  app.reshape(512, 256, 1024, 512);  // two framebuffer pixels a window pixel
  for (const std::string& suffix : kParts) {
    const PartPixel p = partWindowPixel(app, "robot2" + suffix);
    EXPECT_EQ(jointHitAt(app, p.x, p.y), "robot2" + suffix);
  }
  app.setEye("robot2");  // robot1 seen from robot2: from behind its own torso, robot1 ahead
  app.scene().robots[1]->setRbt(RigTForm(Cvec3(-2, 1, 5)));
  for (const std::string& suffix : kParts) {
    const PartPixel p = partWindowPixel(app, "robot1" + suffix);
    EXPECT_EQ(jointHitAt(app, p.x, p.y), "robot1" + suffix);
  }
}

TEST(ClickPart, TheSameSceneGivesTheSamePixel) {
  std::ostringstream out;
  const App a(sized(1024, 512), out), b(sized(1024, 512), out);
  giveRobotsBallJoints(a);
  giveRobotsBallJoints(b);
  for (const std::string& suffix : kParts) {
    const PartPixel first = partWindowPixel(a, "robot1" + suffix), again = partWindowPixel(a, "robot1" + suffix);
    const PartPixel other = partWindowPixel(b, "robot1" + suffix);
    EXPECT_EQ(first.x, again.x);
    EXPECT_EQ(first.y, again.y);
    EXPECT_EQ(first.x, other.x);
    EXPECT_EQ(first.y, other.y);
  }
}

TEST(ClickPart, ThePixelIsInsideThePartNotOnItsEdge) {
  // The reference's lower arm, 0.25 thick: the pixel's neighbours two pixels away each way are on
  // the arm too, so rounding between window and framebuffer does not move the click off it.
  std::ostringstream out;
  const App app(sized(512, 512), out);
  const PartPixel p = partWindowPixel(app, "robot1/right-elbow");
  for (const auto& [dx, dy] : {std::pair{0, 0}, {-2, 0}, {2, 0}, {0, -2}, {0, 2}})
    EXPECT_EQ(jointHitAt(app, p.x + dx, p.y + dy), "robot1/right-elbow") << dx << ", " << dy;
}

TEST(ClickPart, APartThatCannotBeClickedIsAClearError) {
  std::ostringstream out;
  App app(sized(512, 512), out);
  EXPECT_NE(errorOf(app, "robot1/tail").find("no node called 'robot1/tail'"), std::string::npos);
  EXPECT_NE(errorOf(app, "world").find("'world' has no shape directly under it"), std::string::npos);
  // A wall between the sky camera and robot1: every pixel where the knee is drawn shows the wall.
  const auto wall = std::make_shared<SgRbtNode>("wall", RigTForm(Cvec3(-2, 0, 2)));
  wall->addChild(std::make_shared<MyShapeNode>(app.scene().cube, Cvec3(1, 1, 1), Matrix4::makeScale(Cvec3(3, 4, 0.1))));
  app.scene().world->addChild(wall);
  const std::string hidden = errorOf(app, "robot1/left-knee");
  EXPECT_NE(hidden.find("click-part: no pixel of 'robot1/left-knee' is visible from the eye (sky)"), std::string::npos)
      << hidden;
  EXPECT_EQ(errorOf(app, "wall"), "no error");              // the wall itself is clickable...
  EXPECT_EQ(errorOf(app, "robot2/left-knee"), "no error");  // ...and robot2 is not behind it
  app.scene().world->removeChild(wall);
  app.scene().sky->setRbt(RigTForm(Cvec3(0, 0.25, -6)));  // the robots behind the camera
  EXPECT_NE(errorOf(app, "robot1").find("'robot1' is not in front of the eye"), std::string::npos);
  app.scene().sky->setRbt(RigTForm(Cvec3(40, 0.25, 4)));  // far to the side
  EXPECT_NE(errorOf(app, "robot1").find("'robot1' is drawn outside the window"), std::string::npos);
  app.scene().sky->setRbt(RigTForm(kSkyStart));
  app.reshape(0, 0);
  EXPECT_NE(errorOf(app, "robot1").find("the window is minimised"), std::string::npos);
}

// The student's picker (the ID pass) agrees: a click at click-part's pixel picks each part.
TEST(ClickPart, TheIdPassPicksEachPartAtItsPixel) {
  TestApp t(ShaderVariant::Gl3, ColorFormat::RGBA8, 1024, 512);
  giveRobotsBallJoints(*t.app);
  for (const std::string robot : {"robot1", "robot2"}) {
    for (const std::string& suffix : kParts) {
      const PartPixel p = partWindowPixel(*t.app, robot + suffix);
      const PickResult picked = t.app->pick(PickMethod::IdPass, p.x, p.y);
      ASSERT_TRUE(picked) << robot + suffix;
      EXPECT_EQ(picked.node->getName(), robot + suffix);
    }
  }
}
