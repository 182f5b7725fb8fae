// Memory: the scene graph owns its nodes without shared_ptr cycles (parents own children, nothing
// owns a parent), so the whole graph dies with the App; and resizing the offscreen context keeps
// memory flat while every size still draws, reads back and picks correctly.
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <random>
#include <unistd.h>
#include <vector>

#include "app/crowd.h"
#include "app/graph/paths.h"
#include "support/test_support.h"
#include "support/memory_probe.h"

namespace {

// p and a click at the centre of the shape under parentName: the name the App reports.
std::string pickPart(TestApp& t, const std::string& parentName) {
  const auto pixel = windowPixelOf(*t.app, shapeCenter(*t.app, parentName));
  return t.clickPick(pixel.x, pixel.y);
}

}  // namespace

TEST(Ownership, TheWholeSceneGraphDiesWithTheApp) {
  std::vector<std::weak_ptr<SgNode>> nodes;
  std::vector<std::weak_ptr<Geometry>> geometries;
  {
    TestApp t;
    // Use it the way a user does first, so that any cache the frames or picks keep is in play.
    EXPECT_EQ(pickPart(t, "robot1/right-elbow"), "picked: robot1/right-elbow\n");
    t.app->mouse(MouseButton::Left, true, 100, 100);
    t.app->motion(120, 110);
    t.app->mouse(MouseButton::Left, false, 120, 110);
    t.app->cycleEye();
    t.frame();
    for (const auto& visit : listPaths(t.app->scene().world)) {
      nodes.push_back(visit.path.back());
      if (visit.shape) nodes.push_back(visit.shape);
    }
    const Scene& scene = t.app->scene();
    geometries = {scene.cube, scene.sphere, scene.groundGeometry};
    ASSERT_GT(nodes.size(), 40u);
    for (const auto& node : nodes) ASSERT_FALSE(node.expired());
  }
  size_t alive = 0;
  for (const auto& node : nodes) alive += !node.expired();
  EXPECT_EQ(alive, 0u) << "nodes outlived the App: a shared_ptr cycle (a child owning its parent?)";
  for (const auto& geometry : geometries) EXPECT_TRUE(geometry.expired());
}

TEST(Ownership, RemovingARobotFreesItsSubtree) {
  std::ostringstream out;
  Scene scene = makeCrowdScene(2);
  std::weak_ptr<SgNode> robot = scene.robots[1];
  std::weak_ptr<SgTransformNode> elbow = findNodeByName(scene.world, "robot2/left-elbow");
  ASSERT_FALSE(elbow.expired());
  scene.world->removeChild(scene.robots[1]);
  scene.robots.pop_back();
  EXPECT_TRUE(robot.expired());
  EXPECT_TRUE(elbow.expired());
}

TEST(OffscreenMemory, ManyResizesKeepMemoryFlat) {
  OffscreenContext context(64, 64, GlProfile::Core);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> size(100, 400);
  const auto drawAndRead = [&](int w, int h) {
    context.resize(w, h);
    glViewport(0, 0, w, h);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);  // the top-right pixel of the asked-for size, in red
    glScissor(w - 1, h - 1, 1, 1);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    return readFramebuffer(w, h);
  };
  for (int i = 0; i < 20; ++i) drawAndRead(size(rng), size(rng));  // warm-up
  const double before = residentMb();
  for (int i = 0; i < 300; ++i) {
    const int w = size(rng), h = size(rng);
    const Image img = drawAndRead(w, h);
    ASSERT_EQ(context.width(), w);
    ASSERT_EQ(context.height(), h);
    ASSERT_EQ(img.width, w);
    ASSERT_EQ(img.height, h);
    ASSERT_EQ(pixelAt(img, w - 1, 0), (std::array<int, 3>{255, 0, 0})) << w << "x" << h;  // top right
    ASSERT_EQ(pixelAt(img, 0, h - 1), (std::array<int, 3>{0, 0, 255})) << w << "x" << h;
  }
  // OSMesa keeps the buffers of every size it was bound at (offscreen.h): a context that bound a
  // new buffer at each of these 300 sizes would grow by far more than this limit.
  if (kResidentMemoryIsMeaningful) {
    EXPECT_LT(residentMb() - before, 30.0) << "resident memory grew with the resizes";
  }
}

TEST(OffscreenMemory, PicksAreRightAfterShrinkingAndGrowingAgain) {
  TestApp t(ShaderVariant::Gl3, ColorFormat::RGBA8, 400, 400);
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{120, 90}, {400, 400}, {90, 300}, {640, 480}}) {
    t.context->resize(w, h);
    t.app->reshape(w, h);
    EXPECT_EQ(pickPart(t, "robot2/right-knee"), "picked: robot2/right-knee\n") << w << "x" << h;
    EXPECT_EQ(pickPart(t, "robot1"), "picked: robot1\n") << w << "x" << h;
    const Image frame = t.frame();
    EXPECT_EQ(frame.width, w);
    EXPECT_EQ(frame.height, h);
  }
}
