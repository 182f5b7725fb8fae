// The benchmarks' scenes and timed operations (see bench_fixture.h).
#include "app/graph/paths.h"
#include "bench_fixture.h"

#include <cmath>
#include <limits>

std::string sceneName(int robots) { return robots == 2 ? "default" : std::to_string(robots); }

std::string benchKey(const std::string& what, int robots, int size) {
  return what + "/" + sceneName(robots) + "/" + std::to_string(size);
}

namespace {
PickOptions pickOptions(bool scissor, bool cullToRay) {
  PickOptions options;
  options.scissor = scissor;
  options.cullToRay = cullToRay;
  return options;
}
}  // namespace

const PickVariant kPickVariants[4] = {{"pick_full", pickOptions(false, false)},
                                      {"pick_scissor", pickOptions(true, false)},
                                      {"pick_cull", pickOptions(false, true)},
                                      {"pick_scissor_cull", pickOptions(true, true)}};

void BenchScene::traverseGraph() { computeMvmsWithVisitor(*app->scene().world, app->invEyeRbt(), mvms); }

void BenchScene::traverseFlat() { flat->computeMvms(app->invEyeRbt(), mvms); }

void BenchScene::traverseChains() { flat->computeMvmsByChains(app->invEyeRbt(), mvms); }

void BenchScene::frameGraph() {
  app->display();
  glFinish();  // include llvmpipe's rasterisation, which runs in its own threads
}

void BenchScene::frameFlat() {
  // App::display and App::drawStuff, with the flat arrays in place of the Drawer.
  glViewport(0, 0, app->framebufferWidth(), app->framebufferHeight());
  glClearColor(static_cast<float>(kClearColor[0]), static_cast<float>(kClearColor[1]),
               static_cast<float>(kClearColor[2]), 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const ShaderState& ss = *diffuseSS;
  glUseProgram(ss.program);
  sendProjectionMatrix(ss, app->projection());
  const RigTForm invEye = app->invEyeRbt();
  const Cvec3 light1 = Cvec3(invEye * Cvec4(kLight1, 1.0)), light2 = Cvec3(invEye * Cvec4(kLight2, 1.0));
  glUniform3f(ss.h_uLight, static_cast<float>(light1[0]), static_cast<float>(light1[1]), static_cast<float>(light1[2]));
  glUniform3f(ss.h_uLight2, static_cast<float>(light2[0]), static_cast<float>(light2[1]),
              static_cast<float>(light2[2]));
  flat->draw(invEye, ss);
  glFinish();
}

PickResult BenchScene::pick(int x, int y, const PickOptions& options) {
  // App::pickAt's ID-pass branch; the pass ends with the pixel read, which waits for the rasteriser.
  glViewport(0, 0, app->framebufferWidth(), app->framebufferHeight());
  glUseProgram(pickSS->program);
  sendProjectionMatrix(*pickSS, app->projection());
  return pickWithIdPass(*app->scene().world, app->invEyeRbt(), *pickSS, x, y, app->framebufferWidth(),
                        app->framebufferHeight(), options);
}

std::array<int, 2> BenchScene::pickPixel() const {
  const double w = app->framebufferWidth(), h = app->framebufferHeight();
  std::array<int, 2> best{static_cast<int>(w / 2), static_cast<int>(h / 2)};
  double bestDistance = std::numeric_limits<double>::infinity();
  for (const auto& robot : app->scene().robots) {
    const Cvec4 clip = app->projection() * (app->invEyeRbt() * Cvec4(robot->getRbt().getTranslation(), 1.0));
    if (clip[3] <= 0) continue;  // behind the eye
    const double x = (clip[0] / clip[3] + 1) * 0.5 * w, y = (clip[1] / clip[3] + 1) * 0.5 * h;
    const double distance = std::hypot(x - w / 2, y - h / 2);
    if (x >= 0 && y >= 0 && x < w && y < h && distance < bestDistance) {
      bestDistance = distance;
      best = {static_cast<int>(x), static_cast<int>(y)};
    }
  }
  return best;
}

BenchWorld::BenchWorld(int size)
    : size_(size), context_(std::make_unique<OffscreenContext>(size, size, GlProfile::Core)) {}

BenchWorld::~BenchWorld() { scenes_.clear(); }  // GL objects go before the context

BenchScene& BenchWorld::scene(int robots) {
  auto& slot = scenes_[robots];
  if (slot) return *slot;
  slot = std::make_unique<BenchScene>();
  AppOptions options;
  options.width = options.height = size_;
  options.robots = robots;
  slot->app = std::make_unique<App>(options, slot->out);
  slot->app->initGL();
  slot->app->keyboard('a');  // hide the arcball: the frame is the scene graph alone
  const std::string dir = defaultShaderDir();
  slot->diffuseSS = std::make_unique<ShaderState>(dir + "/basic-gl3.vshader", dir + "/diffuse-gl3.fshader");
  slot->pickSS = std::make_unique<ShaderState>(dir + "/basic-gl3.vshader", dir + "/pick-gl3.fshader");
  slot->flat = std::make_unique<FlatScene>(*slot->app->scene().world);
  slot->nodes = listPaths(slot->app->scene().world).size();
  slot->shapes = slot->flat->numShapes();
  return *slot;
}
