// The benchmarks' world: one OSMesa context, and per crowd size an App with its scene, the flat
// baseline and the programs the timed code needs. Also the timed operations themselves, so that
// the checks before the run and the benchmarks call the very same code.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "app/app.h"
#include "flat_scene.h"
#include "front/headless/offscreen.h"

constexpr int kBenchSize = 512;  // the window of every measurement but the window-size sweep

// Benchmark names: "<what>/<scene>/<window size>"; the scene is "default" (2 robots) or the crowd size.
std::string sceneName(int robots);
std::string benchKey(const std::string& what, int robots, int size);

// The four ID passes: with or without the 1x1 scissor, with or without culling to the ray.
struct PickVariant {
  const char* name;
  PickOptions options;
};
extern const PickVariant kPickVariants[4];

struct BenchScene {
  std::ostringstream out;  // what the app prints
  std::unique_ptr<App> app;
  std::unique_ptr<ShaderState> diffuseSS, pickSS;  // the same files as the app's own (private) ones
  std::unique_ptr<FlatScene> flat;
  std::vector<Matrix4> mvms;  // the traversals' output
  size_t nodes = 0, shapes = 0;

  // ---- the timed operations ----
  void traverseGraph();   // every shape's MVM through a visitor
  void traverseFlat();    // the same products from the flat arrays
  void traverseChains();  // the same products, each shape multiplying its own chain of RBTs
  void frameGraph();      // App::display (arcball hidden) + glFinish
  void frameFlat();       // the same GL calls from the flat arrays + glFinish
  PickResult pick(int x, int y, const PickOptions& options);  // as App::pickAt, with options

  // Framebuffer pixel (origin bottom-left) of the on-screen robot origin nearest the window's
  // centre: a click on a torso, the benchmarks' pick.
  std::array<int, 2> pickPixel() const;
};

// One context and window size: each window size gets a world of its own (made after the previous
// one is gone), so that no measurement renders into a buffer left larger by another size.
class BenchWorld {
public:
  explicit BenchWorld(int size);  // creates the context (size x size, core profile)
  ~BenchWorld();
  BenchScene& scene(int robots);  // the scene with that many robots, built on first use
  const OffscreenContext& context() const { return *context_; }
  int size() const { return size_; }

private:
  int size_;
  std::unique_ptr<OffscreenContext> context_;
  std::map<int, std::unique_ptr<BenchScene>> scenes_;
};
