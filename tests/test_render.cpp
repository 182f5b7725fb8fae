// Rendering the default scene offscreen, in both shader variants: the robots' colours where their
// torsos project, the ground below, the clear colour in the top corners; a rotated joint draws
// differently; robots built in chunks draw and pick as make_shared ones; eye cycling; shader errors
// name the file.
#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/graph/paths.h"
#include "app/scene.h"
#include "scenegraph.h"
#include "support/test_files.h"
#include "support/test_support.h"

namespace {

class RenderTest : public ::testing::TestWithParam<ShaderVariant> {};

bool isRed(const std::array<int, 3>& p) { return p[0] > 120 && p[1] < 40 && p[2] < 40; }
bool isBlue(const std::array<int, 3>& p) { return p[2] > 120 && p[0] < 40 && p[1] < 40; }
bool isGreen(const std::array<int, 3>& p) { return p[1] > 20 && p[1] > 2 * p[0] && p[1] > 2 * p[2]; }

// A copy of a subtree made of plain make_shared nodes (robotFromTables puts the robots' nodes in
// shared chunks of memory, app/sceneinit.cpp).
std::shared_ptr<SgNode> copyWithMakeShared(const std::shared_ptr<SgNode>& node) {
  if (const auto shape = std::dynamic_pointer_cast<MyShapeNode>(node))
    return std::make_shared<MyShapeNode>(shape->getGeometry(), shape->getColor(), shape->getAffineMatrix());
  const auto rbtNode = std::dynamic_pointer_cast<SgRbtNode>(node);
  if (!rbtNode) throw std::logic_error("copyWithMakeShared: a node that is neither a MyShapeNode nor an SgRbtNode");
  auto copy = std::make_shared<SgRbtNode>(rbtNode->getName(), rbtNode->getRbt());
  for (int i = 0; i < rbtNode->getNumChildren(); ++i) copy->addChild(copyWithMakeShared(rbtNode->getChild(i)));
  return copy;
}

}  // namespace

TEST_P(RenderTest, DefaultSceneShowsRobotColoursGroundAndSky) {
  TestApp t(GetParam());
  const Image img = t.frame();
  ASSERT_EQ(img.width, 512);
  ASSERT_EQ(img.height, 512);
  const auto torso1 = windowPixelOf(*t.app, shapeCenter(*t.app, "robot1"));
  const auto torso2 = windowPixelOf(*t.app, shapeCenter(*t.app, "robot2"));
  EXPECT_TRUE(isRed(pixelAt(img, torso1.x, torso1.y)));
  EXPECT_TRUE(isBlue(pixelAt(img, torso2.x, torso2.y)));
  // The ground: straight below the middle of the scene, near the bottom edge.
  const auto ground = windowPixelOf(*t.app, Cvec3(0, kGroundY, -2.0));
  EXPECT_TRUE(isGreen(pixelAt(img, ground.x, ground.y)));
  const std::array<int, 3> clear{128, 200, 255};
  EXPECT_EQ(pixelAt(img, 0, 0), clear);
  EXPECT_EQ(pixelAt(img, 511, 0), clear);
}

// The robots' nodes lie in chunks, in the order a traversal visits them (app/sceneinit.cpp): the same
// robots made of make_shared nodes draw the same pixels, and the ID pass finds the same drawings
// everywhere (the app names only its own robots' parts, so the copies' picks are compared by ID).
TEST_P(RenderTest, RobotsBuiltInChunksDrawAndPickAsRobotsOfMakeSharedNodes) {
  TestApp t(GetParam());
  const auto picks = [&t] {
    std::vector<long> ids;
    for (int y = 4; y < 512; y += 24)
      for (int x = 4; x < 512; x += 24) ids.push_back(t.app->pick(PickMethod::IdPass, x, y).id);
    return ids;
  };
  const Image chunked = t.frame();
  const std::vector<long> chunkedPicks = picks();
  const std::shared_ptr<SgRootNode> world = t.app->scene().world;
  for (const auto& robot : t.app->scene().robots) {
    world->removeChild(robot);
    world->addChild(copyWithMakeShared(robot));  // in the same order: the robots are the last children
  }
  EXPECT_EQ(t.frame().rgb, chunked.rgb);
  EXPECT_EQ(picks(), chunkedPicks);
  std::set<long> drawings(chunkedPicks.begin(), chunkedPicks.end());
  EXPECT_GT(drawings.size(), 10u);  // the grid hits the background, the ground and many parts
}

TEST_P(RenderTest, RotatingAJointChangesTheFrame) {
  TestApp t(GetParam());
  const Image before = t.frame();
  auto knee = std::dynamic_pointer_cast<SgRbtNode>(findNodeByName(t.app->scene().world, "robot1/right-knee"));
  ASSERT_NE(knee, nullptr);
  const auto shin = windowPixelOf(*t.app, shapeCenter(*t.app, "robot1/right-knee"));
  knee->setRbt(knee->getRbt() * RigTForm(Quat::makeXRotation(80)));
  const Image after = t.frame();
  EXPECT_NE(before.rgb, after.rgb);
  EXPECT_TRUE(isRed(pixelAt(before, shin.x, shin.y)));
  EXPECT_FALSE(isRed(pixelAt(after, shin.x, shin.y)));  // the shin swung away from where it hung
}

TEST_P(RenderTest, SolidShaderDrawsUnlitColours) {
  TestApp t(GetParam());
  t.app->keyboard('f');
  EXPECT_TRUE(t.app->solidShading());
  const Image img = t.frame();
  const auto torso = windowPixelOf(*t.app, shapeCenter(*t.app, "robot1"));
  const std::array<int, 3> red{255, 0, 0};
  EXPECT_EQ(pixelAt(img, torso.x, torso.y), red);
}

TEST_P(RenderTest, EyeCyclesSkyRobot1Robot2AndTheViewIsTheInverseOfTheEyesFrame) {
  TestApp t(GetParam());
  const Scene& scene = t.app->scene();
  EXPECT_EQ(t.app->eyeNode(), scene.sky);
  const Image fromSky = t.frame();
  for (const auto& expected : {scene.robots[0], scene.robots[1], scene.sky}) {
    t.app->keyboard('v');
    EXPECT_EQ(t.app->eyeNode(), expected);
    const Matrix4 view = rigTFormToMatrix(t.app->invEyeRbt());
    const Matrix4 expectedView = inv(rigTFormToMatrix(getPathAccumRbt(scene.world, expected)));
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) EXPECT_NEAR(view(i, j), expectedView(i, j), 1e-12);
  }
  t.app->keyboard('v');
  EXPECT_NE(t.frame().rgb, fromSky.rgb);  // robot1's view is not the sky's
  EXPECT_NE(t.out.str().find("eye: robot1"), std::string::npos);
}

TEST_P(RenderTest, ReshapeKeepsSixtyDegreesOnTheNarrowSide) {
  TestApp t(GetParam());
  t.context->resize(300, 600);
  t.app->reshape(300, 600);
  // Taller than wide: the horizontal field of view stays 60°, so the projection's x scale is
  // 1 / tan(30°) and the vertical one is aspect-corrected.
  const Matrix4 p = t.app->projection();
  EXPECT_NEAR(p(0, 0), 1 / std::tan(kPi / 6), 1e-9);
  EXPECT_GT(t.app->fovY(), 60.0);
  const Image img = t.frame();
  EXPECT_EQ(img.width, 300);
  EXPECT_EQ(img.height, 600);
  t.app->reshape(0, 0);  // minimised: nothing drawn, nothing breaks
  t.app->display();
  const TempDir dir;
  EXPECT_THROW(t.app->saveScreenshot(dir.file("none.png")), std::runtime_error);
}

TEST_P(RenderTest, ScreenshotWritesThePngOfTheFrame) {
  TestApp t(GetParam());
  const TempDir dir;
  const std::string path = dir.file("shot.png");
  EXPECT_EQ(t.app->saveScreenshot(path), path);
  const Image png = readPng(path);
  EXPECT_EQ(png.rgb, t.frame().rgb);
}

INSTANTIATE_TEST_SUITE_P(BothShaderVariants, RenderTest, ::testing::Values(ShaderVariant::Gl2, ShaderVariant::Gl3),
                         [](const auto& param) { return std::string(shaderSuffix(param.param)); });

// The browser's GLSL ES 3.00 shaders (make web, docs/web.md) on a desktop context that compiles
// them (ARB_ES3_compatibility, as llvmpipe's has): the GLSL 1.50 shaders' frames to the bit,
// lit and solid, with the arcball and a picked part, and the same picks.
TEST(Es3Shaders, DrawTheFramesAndPicksOfTheGl3Ones) {
  auto run = [](ShaderVariant variant) {
    TestApp t(variant);
    std::vector<std::vector<unsigned char>> frames{t.frame().rgb};
    const auto torso = windowPixelOf(*t.app, shapeCenter(*t.app, "robot1"));
    std::string picks = t.clickPick(torso.x, torso.y);
    frames.push_back(t.frame().rgb);
    t.app->keyboard('f');
    frames.push_back(t.frame().rgb);
    picks += t.clickPick(5, 5);
    return std::make_pair(frames, picks);
  };
  const auto gl3 = run(ShaderVariant::Gl3);
  const auto es3 = run(ShaderVariant::Es3);
  EXPECT_EQ(es3.second, gl3.second);
  EXPECT_EQ(es3.second, "picked: robot1\npicked: none (eye: sky)\n");
  ASSERT_EQ(es3.first.size(), gl3.first.size());
  for (size_t i = 0; i < gl3.first.size(); ++i) EXPECT_TRUE(es3.first[i] == gl3.first[i]) << "frame " << i;
}

TEST(ShaderErrors, MissingShaderFileNamesThePath) {
  OffscreenContext context(64, 64, GlProfile::Core);
  AppOptions options;
  const TempDir empty;
  options.shaderDir = empty.path();
  std::ostringstream out;
  App app(options, out);
  try {
    app.initGL();
    FAIL() << "initGL succeeded without shaders";
  } catch (const ShaderError& e) {
    EXPECT_NE(std::string(e.what()).find(options.shaderDir + "/basic-gl3.vshader"), std::string::npos) << e.what();
  }
}

TEST(ShaderErrors, CompileErrorNamesTheFileAndShowsTheInfoLog) {
  OffscreenContext context(64, 64, GlProfile::Core);
  const TempDir temp;
  const std::string dir = temp.path();
  for (const char* name : {"basic-gl3.vshader", "diffuse-gl3.fshader", "solid-gl3.fshader", "pick-gl3.fshader"}) {
    writeWholeFile(dir + "/" + name, readWholeFile(defaultShaderDir() + "/" + name, "shader"));
  }
  writeWholeFile(dir + "/diffuse-gl3.fshader", "#version 150\nvoid main() { this is not glsl; }\n");
  AppOptions options;
  options.shaderDir = dir;
  std::ostringstream out;
  App app(options, out);
  try {
    app.initGL();
    FAIL() << "initGL accepted a broken shader";
  } catch (const ShaderError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(dir + "/diffuse-gl3.fshader"), std::string::npos) << message;
    EXPECT_NE(message.find("failed to compile"), std::string::npos) << message;
    EXPECT_NE(message.find("error"), std::string::npos) << "no info log in: " << message;  // Mesa's log says "error"
  }
}
