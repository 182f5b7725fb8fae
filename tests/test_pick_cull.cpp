// PickOptions::cullToRay: skipping the shapes whose bounding sphere the clicked pixel's ray misses
// changes no pick. Culled and unculled ID passes are compared over grids of pixels and at the
// centre of every part, on the default scene, a crowd, a shared (DAG) subtree, odd eyes and window
// shapes, with and without the 1x1 scissor; a GL query shows that culling really skips the shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <utility>

#include "app/graph/paths.h"
#include "app/oracle/pathproduct.h"
#include "app/app.h"
#include "glsupport.h"
#include "front/headless/offscreen.h"
#include "picker.h"

namespace {

// An App with a crowd of robots on an OSMesa context, and its own pick program so that the tests can
// call pickWithIdPass with any PickOptions.
struct CullFixture {
  std::ostringstream out;
  std::unique_ptr<OffscreenContext> context;
  std::unique_ptr<App> app;
  std::unique_ptr<ShaderState> pickSS;

  explicit CullFixture(int robots, int width = 512, int height = 512) {
    context = std::make_unique<OffscreenContext>(width, height, GlProfile::Core);
    AppOptions options;
    options.width = width;
    options.height = height;
    options.robots = robots;
    app = std::make_unique<App>(options, out);
    app->initGL();  // depth test and face culling, as the app's own pass runs with them
    const std::string dir = defaultShaderDir();
    pickSS = std::make_unique<ShaderState>(dir + "/basic-gl3.vshader", dir + "/pick-gl3.fshader");
  }
  ~CullFixture() {  // GL objects go before the context
    pickSS.reset();
    app.reset();
  }

  // An ID pass at framebuffer pixel (x, y) (origin bottom-left), as App::pickAt sets it up.
  PickResult pick(int x, int y, bool cull, bool scissor = true) {
    glViewport(0, 0, app->framebufferWidth(), app->framebufferHeight());
    glUseProgram(pickSS->program);
    sendProjectionMatrix(*pickSS, app->projection());
    PickOptions options;
    options.scissor = scissor;
    options.cullToRay = cull;
    return pickWithIdPass(*app->scene().world, app->invEyeRbt(), *pickSS, x, y, app->framebufferWidth(),
                          app->framebufferHeight(), options);
  }

  // Triangles the pass sends to the rasteriser (GL_PRIMITIVES_GENERATED).
  GLuint trianglesDrawn(int x, int y, bool cull) {
    GLuint query = 0;
    glGenQueries(1, &query);
    glBeginQuery(GL_PRIMITIVES_GENERATED, query);
    pick(x, y, cull);
    glEndQuery(GL_PRIMITIVES_GENERATED);
    GLuint count = 0;
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &count);
    glDeleteQueries(1, &query);
    return count;
  }

  // Framebuffer pixel (origin bottom-left) where a world point appears; false if behind the eye.
  bool pixelOf(const Cvec3& world, int& x, int& y) const {
    const Cvec4 clip = app->projection() * (app->invEyeRbt() * Cvec4(world, 1.0));
    if (clip[3] <= 0) return false;
    x = static_cast<int>(std::floor((clip[0] / clip[3] + 1) * 0.5 * app->framebufferWidth()));
    y = static_cast<int>(std::floor((clip[1] / clip[3] + 1) * 0.5 * app->framebufferHeight()));
    return x >= 0 && y >= 0 && x < app->framebufferWidth() && y < app->framebufferHeight();
  }
};

bool samePick(const PickResult& a, const PickResult& b) { return a.node == b.node && a.path == b.path; }
std::string describe(const PickResult& r) { return r ? r.node->getName() : "none"; }

// Compares culled and unculled picks at every step-th pixel; returns how many hit a part.
int expectSameOverGrid(CullFixture& f, int step) {
  int hits = 0;
  for (int y = step / 2; y < f.app->framebufferHeight(); y += step) {
    for (int x = step / 2; x < f.app->framebufferWidth(); x += step) {
      const PickResult plain = f.pick(x, y, false), culled = f.pick(x, y, true);
      EXPECT_TRUE(samePick(plain, culled))
          << "pixel (" << x << ", " << y << "): unculled " << describe(plain) << ", culled " << describe(culled);
      if (plain) ++hits;
    }
  }
  return hits;
}

// Compares culled and unculled picks at the pixel where each of the first maxShapes shapes' centre
// appears, and at its eight neighbours (silhouettes of small parts); returns how many of the centres
// hit a part.
int expectSameAtPartCentres(CullFixture& f, int maxShapes = 1 << 30) {
  int hits = 0, shapes = 0;
  for (const auto& visit : listPaths(f.app->scene().world)) {
    if (!visit.shape || shapes++ >= maxShapes) continue;
    const Cvec3 center =
        Cvec3(rigTFormToMatrix(pathProductRbt(visit.path)) * visit.shape->getAffineMatrix() * Cvec4(0, 0, 0, 1));
    int cx = 0, cy = 0;
    if (!f.pixelOf(center, cx, cy)) continue;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const PickResult plain = f.pick(cx + dx, cy + dy, false), culled = f.pick(cx + dx, cy + dy, true);
        EXPECT_TRUE(samePick(plain, culled))
            << "near the centre of a shape under " << visit.path.back()->getName() << ", pixel (" << cx + dx << ", "
            << cy + dy << "): unculled " << describe(plain) << ", culled " << describe(culled);
        if (dx == 0 && dy == 0 && plain) ++hits;
      }
    }
  }
  return hits;
}

}  // namespace

TEST(PickCull, DefaultSceneCulledPicksEqualUnculledOverAGrid) {
  CullFixture f(2);
  EXPECT_GT(expectSameOverGrid(f, 8), 300);  // 64 x 64 pixels; the robots cover a good share of them
}

TEST(PickCull, DefaultSceneCulledPicksEqualUnculledAtEveryPart) {
  CullFixture f(2);
  EXPECT_GE(expectSameAtPartCentres(f), 14);  // most of the 20 parts are on screen and unhidden
}

TEST(PickCull, CrowdCulledPicksEqualUnculledOverAGrid) {
  CullFixture f(100);
  EXPECT_GT(expectSameOverGrid(f, 24), 80);  // 21 x 21 pixels over rows of robots
}

TEST(PickCull, CrowdCulledPicksEqualUnculledAtThePartsOfTheFrontRows) {
  CullFixture f(100);
  EXPECT_GT(expectSameAtPartCentres(f, 1 + 10 * 20), 40);  // ground + two rows; some parts are off screen
}

TEST(PickCull, DefaultSceneEveryPixelOfARowAndAColumn) {
  // Crossing the robots pixel by pixel passes every silhouette on the way, where the bound is tight.
  CullFixture f(2);
  int x = 0, y = 0;
  ASSERT_TRUE(f.pixelOf(f.app->scene().robots[0]->getRbt().getTranslation(), x, y));
  int hits = 0;
  for (int i = 0; i < 512; ++i) {
    for (const auto& [px, py] : {std::make_pair(i, y), std::make_pair(x, i)}) {
      const PickResult plain = f.pick(px, py, false), culled = f.pick(px, py, true);
      EXPECT_TRUE(samePick(plain, culled))
          << "pixel (" << px << ", " << py << "): unculled " << describe(plain) << ", culled " << describe(culled);
      if (plain) ++hits;
    }
  }
  EXPECT_GT(hits, 200);
}

TEST(PickCull, SameAnswerWithAndWithoutTheScissor) {
  CullFixture f(10);
  int hits = 0;
  for (int y = 20; y < 512; y += 40) {
    for (int x = 20; x < 512; x += 40) {
      const PickResult reference = f.pick(x, y, false, true);
      for (bool scissor : {false, true}) {
        const PickResult culled = f.pick(x, y, true, scissor);
        EXPECT_TRUE(samePick(reference, culled)) << "pixel (" << x << ", " << y << "), scissor " << scissor << ": "
                                                 << describe(reference) << " vs " << describe(culled);
      }
      if (reference) ++hits;
    }
  }
  EXPECT_GT(hits, 10);
}

TEST(PickCull, EyeInsideTheCrowdAndAWideWindow) {
  // Robots behind the eye and beside it, at a steep angle, on a window that is not square.
  CullFixture f(36, 400, 160);
  f.app->scene().sky->setRbt(RigTForm(Cvec3(1.0, 1.5, -6.0), Quat::makeYRotation(35) * Quat::makeXRotation(-20)));
  EXPECT_GT(expectSameOverGrid(f, 10), 100);
}

TEST(PickCull, SharedSubtreeIsPickedThroughItsOwnPath) {
  // robot1 drawn a second time through another transform node: each drawing has its own path.
  CullFixture f(2);
  const Scene& scene = f.app->scene();
  auto copy = std::make_shared<SgRbtNode>("copy", RigTForm(Cvec3(0, 0, -3)));
  copy->addChild(scene.robots[0]);
  scene.world->addChild(copy);
  EXPECT_GT(expectSameOverGrid(f, 8), 300);
  EXPECT_GE(expectSameAtPartCentres(f), 20);
}

TEST(PickCull, CullingSkipsTheShapesTheRayMisses) {
  CullFixture f(100);
  // The centre of robot1's torso (the front row's left end is off screen; find one on screen).
  int x = 0, y = 0;
  bool onScreen = false;
  for (const auto& robot : f.app->scene().robots)
    if ((onScreen = f.pixelOf(robot->getRbt().getTranslation(), x, y))) break;
  ASSERT_TRUE(onScreen);
  ASSERT_TRUE(f.pick(x, y, false));
  const GLuint plain = f.trianglesDrawn(x, y, false), culled = f.trianglesDrawn(x, y, true);
  EXPECT_GT(culled, 0u);          // the hit part itself is drawn
  EXPECT_LT(culled * 20, plain);  // but almost nothing else of the 1,000 shapes
  EXPECT_TRUE(samePick(f.pick(x, y, false), f.pick(x, y, true)));
}
