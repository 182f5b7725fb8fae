// Part picking (Task 2): the ID pass agrees with the ray-cast oracle at every pixel of a grid, in
// both shader variants and on 8-bit and 5/6/5 framebuffers; clicks on parts, background, ground
// and outside the window; the pass leaves no trace; shared subtrees pick their own path; IDs
// round-trip through every framebuffer precision.
#include <gtest/gtest.h>

#include <tuple>

#include "app/oracle/pathproduct.h"
#include "glsupport.h"
#include "picker.h"
#include "app/oracle/raypick.h"
#include "app/scene.h"
#include "support/test_support.h"

namespace {

bool samePick(const PickResult& a, const PickResult& b) { return a.node == b.node && a.path == b.path; }

std::string describe(const PickResult& r) { return r ? r.node->getName() : "none"; }

using GridParam = std::tuple<ShaderVariant, ColorFormat>;
class PickGridTest : public ::testing::TestWithParam<GridParam> {};

}  // namespace

TEST_P(PickGridTest, IdPassAgreesWithRayCastEverywhereButAtSilhouettes) {
  TestApp t(std::get<0>(GetParam()), std::get<1>(GetParam()));
  const int n = 64, step = 512 / n;
  int agreedOnParts = 0, silhouettes = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int x = i * step + step / 2, y = j * step + step / 2;
      const PickResult id = t.app->pick(PickMethod::IdPass, x, y);
      const PickResult ray = t.app->pick(PickMethod::Ray, x, y);
      if (samePick(id, ray)) {
        if (id) ++agreedOnParts;
        continue;
      }
      // Disagreement is allowed only within one pixel of a silhouette: where the oracle itself
      // changes its answer among the pixel's neighbours.
      bool nearSilhouette = false;
      for (int dy = -1; dy <= 1 && !nearSilhouette; ++dy)
        for (int dx = -1; dx <= 1 && !nearSilhouette; ++dx)
          nearSilhouette = !samePick(t.app->pick(PickMethod::Ray, x + dx, y + dy), ray);
      EXPECT_TRUE(nearSilhouette) << "pixel (" << x << ", " << y << "): ID pass " << describe(id) << ", ray "
                                  << describe(ray);
      ++silhouettes;
    }
  }
  EXPECT_GT(agreedOnParts, 300);       // the grid really covers the robots
  EXPECT_LT(silhouettes, n * n / 50);  // and edges are a small minority
}

INSTANTIATE_TEST_SUITE_P(ShadersAndFramebuffers, PickGridTest,
                         ::testing::Combine(::testing::Values(ShaderVariant::Gl2, ShaderVariant::Gl3),
                                            ::testing::Values(ColorFormat::RGBA8, ColorFormat::RGB565)),
                         [](const auto& param) {
                           return std::string(shaderSuffix(std::get<0>(param.param))) +
                                  (std::get<1>(param.param) == ColorFormat::RGBA8 ? "_rgba8" : "_rgb565");
                         });

TEST(Picking, FramebufferBitsAreQueried) {
  {
    OffscreenContext context(8, 8, GlProfile::Core, ColorFormat::RGB565);
    const ColorBits bits = queryColorBits();
    EXPECT_EQ(bits.r, 5);
    EXPECT_EQ(bits.g, 6);
    EXPECT_EQ(bits.b, 5);
    EXPECT_EQ(bits.maxId(), 65535);
  }
  OffscreenContext context(8, 8, GlProfile::Compatibility, ColorFormat::RGBA8);
  EXPECT_EQ(queryColorBits().maxId(), (1L << 24) - 1);
}

TEST(Picking, ClickingAPartActivatesItsJointAndTheTorsoTheRobot) {
  TestApp t;
  // Parts visible from the sky camera (each robot's outer arm is off screen in the default view).
  for (const std::string joint :
       {"robot1", "robot1/neck", "robot1/right-shoulder", "robot1/right-elbow", "robot1/left-hip", "robot1/left-knee",
        "robot1/right-hip", "robot1/right-knee", "robot2", "robot2/neck", "robot2/left-shoulder", "robot2/left-elbow",
        "robot2/left-hip", "robot2/left-knee", "robot2/right-hip", "robot2/right-knee"}) {
    const auto pixel = windowPixelOf(*t.app, shapeCenter(*t.app, joint));
    EXPECT_EQ(t.clickPick(pixel.x, pixel.y), "picked: " + joint + "\n");
    ASSERT_NE(t.app->pickedNode(), nullptr) << joint;
    EXPECT_EQ(t.app->pickedNode()->getName(), joint);
    EXPECT_EQ(t.app->manipulatedNode()->getName(), joint);
    EXPECT_NE(t.app->title().find("manipulating: " + joint), std::string::npos) << t.app->title();
    EXPECT_FALSE(t.app->pickingMode());
  }
}

TEST(Picking, BackgroundAndGroundActivateNothingSoTheEyeIsManipulated) {
  TestApp t;
  const auto torso = windowPixelOf(*t.app, shapeCenter(*t.app, "robot1"));
  t.clickPick(torso.x, torso.y);
  ASSERT_NE(t.app->pickedNode(), nullptr);
  EXPECT_EQ(t.clickPick(256, 5), "picked: none (eye: sky)\n");  // sky above the robots
  EXPECT_EQ(t.app->pickedNode(), nullptr);
  EXPECT_EQ(t.app->manipulatedNode(), t.app->scene().sky);
  const auto ground = windowPixelOf(*t.app, Cvec3(0, kGroundY, -2));
  t.clickPick(torso.x, torso.y);
  EXPECT_EQ(t.clickPick(ground.x, ground.y), "picked: none (eye: sky)\n");
  EXPECT_EQ(t.app->pickedNode(), nullptr);
  t.app->keyboard('v');
  EXPECT_EQ(t.clickPick(256, 5), "picked: none (eye: robot1)\n");
}

TEST(Picking, AClickOutsideTheWindowIsIgnored) {
  TestApp t;
  const auto torso = windowPixelOf(*t.app, shapeCenter(*t.app, "robot2"));
  t.clickPick(torso.x, torso.y);
  t.app->keyboard('p');
  t.out.str("");
  for (const auto& p : {std::array<int, 2>{-1, 100}, {100, -1}, {512, 100}, {100, 512}, {-100000, 100000}}) {
    t.app->mouse(MouseButton::Left, true, p[0], p[1]);
    t.app->mouse(MouseButton::Left, false, p[0], p[1]);
  }
  EXPECT_EQ(t.out.str(), "");
  EXPECT_TRUE(t.app->pickingMode());  // still waiting for a click in the window
  ASSERT_NE(t.app->pickedNode(), nullptr);
  EXPECT_EQ(t.app->pickedNode()->getName(), "robot2");
  EXPECT_FALSE(t.app->pickAt(-3, 7));
}

TEST(Picking, TheClickThatPicksDoesNotManipulate) {
  TestApp t;
  const auto torso = windowPixelOf(*t.app, shapeCenter(*t.app, "robot1"));
  const RigTForm before = t.app->scene().robots[0]->getRbt();
  t.app->keyboard('p');
  t.app->mouse(MouseButton::Left, true, torso.x, torso.y);
  t.app->motion(torso.x + 40, torso.y + 30);  // still the picking press
  t.app->mouse(MouseButton::Left, false, torso.x + 40, torso.y + 30);
  EXPECT_EQ(rigTFormToMatrix(t.app->scene().robots[0]->getRbt())(0, 3), rigTFormToMatrix(before)(0, 3));
  EXPECT_EQ(t.app->scene().robots[0]->getRbt().getRotation(), before.getRotation());
  // The next drag does.
  t.app->mouse(MouseButton::Right, true, torso.x, torso.y);
  t.app->motion(torso.x + 40, torso.y);
  t.app->mouse(MouseButton::Right, false, torso.x + 40, torso.y);
  EXPECT_GT(t.app->scene().robots[0]->getRbt().getTranslation()[0], before.getTranslation()[0]);
}

namespace {
struct GlStateSnapshot {
  bool caps[5];
  GLint scissor[4];
  GLfloat clear[4];
  GLint viewport[4];
  GLint program;
  explicit GlStateSnapshot() {
    const GLenum names[5] = {GL_DITHER, GL_BLEND, GL_MULTISAMPLE, GL_FRAMEBUFFER_SRGB, GL_SCISSOR_TEST};
    for (int i = 0; i < 5; ++i) caps[i] = glIsEnabled(names[i]);
    glGetIntegerv(GL_SCISSOR_BOX, scissor);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  }
  bool operator==(const GlStateSnapshot& o) const {
    return std::equal(caps, caps + 5, o.caps) && std::equal(scissor, scissor + 4, o.scissor) &&
           std::equal(clear, clear + 4, o.clear);
  }
};
}  // namespace

TEST(Picking, TheIdPassLeavesNoTrace) {
  for (ShaderVariant variant : {ShaderVariant::Gl2, ShaderVariant::Gl3}) {
    TestApp t(variant);
    const Image before = t.frame();
    // Unusual state a program might be in: the pass must put it back, not reset it to defaults.
    glEnable(GL_BLEND);
    glEnable(GL_DITHER);
    glScissor(3, 4, 50, 60);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    const GlStateSnapshot state;
    const auto elbow = windowPixelOf(*t.app, shapeCenter(*t.app, "robot2/left-elbow"));
    EXPECT_EQ(describe(t.app->pick(PickMethod::IdPass, elbow.x, elbow.y)), "robot2/left-elbow");
    EXPECT_TRUE(GlStateSnapshot() == state);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glDisable(GL_BLEND);
    const Image after = t.frame();
    EXPECT_EQ(before.rgb, after.rgb) << shaderSuffix(variant);
  }
}

TEST(Picking, TheFrameAfterAPickEqualsTheFrameWithoutOne) {
  TestApp t;
  const auto head = windowPixelOf(*t.app, shapeCenter(*t.app, "robot1/neck"));
  t.clickPick(head.x, head.y);
  const Image drawn = t.frame();  // picked head, highlighted
  t.clickPick(head.x, head.y);    // same state again, through a second ID pass
  EXPECT_EQ(t.frame().rgb, drawn.rgb);
}

TEST(Picking, ThePickedPartIsHighlightedUntilTheNextPick) {
  TestApp t;
  const auto torso = windowPixelOf(*t.app, shapeCenter(*t.app, "robot1"));
  const auto head2 = windowPixelOf(*t.app, shapeCenter(*t.app, "robot2/neck"));
  const Image plainFrame = t.frame();
  const auto plain = pixelAt(plainFrame, torso.x, torso.y);
  t.clickPick(torso.x, torso.y);
  const Image lit = t.frame();
  const auto tinted = pixelAt(lit, torso.x, torso.y);
  EXPECT_GT(tinted[1] + tinted[2], plain[1] + plain[2] + 60);  // pulled towards white
  EXPECT_GE(tinted[0], plain[0] - 2);
  const auto otherArm = windowPixelOf(*t.app, shapeCenter(*t.app, "robot1/right-elbow"));
  EXPECT_EQ(pixelAt(lit, otherArm.x, otherArm.y), pixelAt(plainFrame, otherArm.x, otherArm.y));
  t.clickPick(head2.x, head2.y);
  EXPECT_EQ(pixelAt(t.frame(), torso.x, torso.y), plain);
}

TEST(Picking, SharedSubtreeInADagPicksThePathThatWasClicked) {
  TestApp t;  // for the context, the GL state and the shaders
  const std::string dir = defaultShaderDir();
  ShaderState pickSS(dir + "/basic-gl3.vshader", dir + "/pick-gl3.fshader");
  auto cube = std::make_shared<Geometry>(makeCubeMesh());
  auto world = std::make_shared<SgRootNode>("world");
  auto robotA = std::make_shared<SgRbtNode>("robotA", RigTForm(Cvec3(-1.5, 0, -6)));
  auto robotB = std::make_shared<SgRbtNode>("robotB", RigTForm(Cvec3(1.5, 0, -6), Quat::makeZRotation(30)));
  auto arm = std::make_shared<SgRbtNode>("shared-arm", RigTForm(Cvec3(0, 0.5, 0)));
  arm->addChild(std::make_shared<MyShapeNode>(cube, Cvec3(1, 0, 0), Matrix4::makeScale(Cvec3(0.4, 1.2, 0.4))));
  world->addChild(robotA);
  world->addChild(robotB);
  robotA->addChild(arm);
  robotB->addChild(arm);
  const Matrix4 projection = Matrix4::makeProjection(60, 1, -0.1, -50);
  const RigTForm eye;  // at the origin, looking down -z
  glViewport(0, 0, 512, 512);
  glUseProgram(pickSS.program);
  sendProjectionMatrix(pickSS, projection);
  for (const auto& robot : {robotA, robotB}) {
    const Cvec3 center = (robot->getRbt() * arm->getRbt()).getTranslation();
    const Cvec2 s = glPixelOfEyePoint(center, projection, 512, 512);
    const int x = nearestPixelIndex(s[0]), y = nearestPixelIndex(s[1]);
    const PickResult id = pickWithIdPass(*world, inv(eye), pickSS, x, y, 512, 512);
    const PickResult ray = pickWithRay(world, eye, projection, x, y, 512, 512);
    ASSERT_TRUE(id) << robot->getName();
    EXPECT_EQ(id.node, arm);
    EXPECT_EQ(id.id, robot == robotA ? 1 : 2) << "each drawing of the shared arm has an ID of its own";
    const SgPath expected{world, robot, arm};
    EXPECT_EQ(id.path, expected) << robot->getName();
    EXPECT_EQ(ray.path, expected) << robot->getName();
    EXPECT_NEAR(norm(pathProductRbt(id.path).getTranslation() - center), 0, 1e-12);
  }
}

TEST(Picking, MoreShapesThanIdsIsAClearError) {
  TestApp t;
  const std::string dir = defaultShaderDir();
  ShaderState pickSS(dir + "/basic-gl3.vshader", dir + "/pick-gl3.fshader");
  glUseProgram(pickSS.program);
  Picker picker(t.app->invEyeRbt(), pickSS, ColorBits{1, 1, 1});  // 7 IDs; the scene has 21 shapes
  try {
    t.app->scene().world->accept(picker);
    FAIL() << "no error with 20 shapes and 7 IDs";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("more than 7 shapes"), std::string::npos) << e.what();
  }
}

namespace {
// A framebuffer channel of `bits` bits stores round(c * (2^bits - 1)); reading it back as 8 bits
// expands the value, either by bit replication (Mesa) or by rounding — the decoder takes both.
unsigned char storeAndReadBack(double c, int bits, bool replicate) {
  const int levels = (1 << bits) - 1;
  const int k = static_cast<int>(std::lround(c * levels));
  if (bits == 8) return static_cast<unsigned char>(k);
  if (replicate) {
    int v = 0;
    for (int shift = 8 - bits; shift > -bits; shift -= bits) v |= shift >= 0 ? k << shift : k >> -shift;
    return static_cast<unsigned char>(v & 255);
  }
  return static_cast<unsigned char>(std::lround(k * 255.0 / levels));
}
}  // namespace

TEST(IdColors, EveryIdRoundTripsAtFourFiveSixFiveAndEightBits) {
  for (const ColorBits bits : {ColorBits{4, 4, 4}, ColorBits{5, 6, 5}, ColorBits{8, 8, 8}}) {
    for (bool replicate : {true, false}) {
      long failures = 0;
      for (long id = 1; id <= bits.maxId(); ++id) {
        const Cvec3 c = encodeIdColor(id, bits);
        const PackedPixel rgb{storeAndReadBack(c[0], bits.r, replicate), storeAndReadBack(c[1], bits.g, replicate),
                              storeAndReadBack(c[2], bits.b, replicate)};
        if (decodeIdColor(rgb, bits) != id && ++failures < 5)
          ADD_FAILURE() << "id " << id << " at " << bits.r << "/" << bits.g << "/" << bits.b;
      }
      EXPECT_EQ(failures, 0);
    }
  }
  EXPECT_EQ(decodeIdColor(PackedPixel{0, 0, 0}, ColorBits{}), 0);  // the cleared background is ID 0
}
