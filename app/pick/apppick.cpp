// The App's side of picking (given code, beyond the course): which picker a click goes through
// (the ID pass with the student's Picker, or `--pick ray`, the ray-cast oracle), and the handout's
// rule that a click not over a robot activates nothing (the eye).
#include <algorithm>
#include <stdexcept>

#include "app/app.h"
#include "app/oracle/raypick.h"

PickResult App::pick(PickMethod method, int x, int y) {
  const Cvec2 p = toFramebuffer(x, y);
  if (!insideFramebuffer(p)) return {};
  const int px = static_cast<int>(p[0]), py = static_cast<int>(p[1]);
  PickResult result;
  if (method == PickMethod::Ray) {
    result = pickWithRay(scene_.world, eyeRbt(), projection(), px, py, framebufferWidth_, framebufferHeight_);
  } else {
    if (!shaders_) throw std::runtime_error("picking: no GL context (initGL was not called)");
    usePickShader();
    PickOptions options;
    options.cullToRay = true;  // same answer (tests/test_pick_cull.cpp), a fraction of the vertex work
    result = pickWithIdPass(*scene_.world, invEyeRbt(), *shaders_->pick, px, py, framebufferWidth_, framebufferHeight_,
                            options);
  }
  // "If the mouse click was not over any robot, then the eye's transform node is activated": a
  // node counts only if a robot is on its path (the ground's node, say, does not).
  const bool onARobot = std::any_of(result.path.begin(), result.path.end(), [&](const auto& node) {
    return std::find(scene_.robots.begin(), scene_.robots.end(), node) != scene_.robots.end();
  });
  if (!onARobot) {
    result.node = nullptr;
    result.path.clear();
  }
  return result;
}

void App::usePickShader() {
  glViewport(0, 0, framebufferWidth_, framebufferHeight_);
  glUseProgram(shaders_->pick->program);
  sendProjectionMatrix(*shaders_->pick, projection());
}
