// Helpers shared by the GL tests: an App on an OSMesa context, projecting world points to the
// window pixels a user would click, and reading pixels of the frame.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <sstream>
#include <string>

#include "app.h"
#include "arcball.h"
#include "files/image.h"
#include "headless/offscreen.h"

struct TestApp {
  std::ostringstream out;  // what the app prints ("picked: ...")
  std::unique_ptr<OffscreenContext> context;
  std::unique_ptr<App> app;

  explicit TestApp(ShaderVariant variant = ShaderVariant::Gl3, ColorFormat format = ColorFormat::RGBA8,
                   int width = 512, int height = 512, PickMethod pick = PickMethod::IdPass) {
    context = std::make_unique<OffscreenContext>(
        width, height, variant == ShaderVariant::Gl3 ? GlProfile::Core : GlProfile::Compatibility, format);
    AppOptions options;
    options.width = width;
    options.height = height;
    options.shaders = variant;
    options.pickMethod = pick;
    app = std::make_unique<App>(options, out);
    app->initGL();
  }
  ~TestApp() { app.reset(); }  // GL objects go before the context

  // The frame as a user would see it (top row first).
  Image frame() {
    app->display();
    return readFramebuffer(app->framebufferWidth(), app->framebufferHeight());
  }

  // Window pixel (origin top-left, as GLUT reports) where a world point appears.
  std::array<int, 2> windowPixelOf(const Cvec3& world) const {
    const Cvec3 eyePoint = Cvec3(app->viewRbt() * Cvec4(world, 1.0));
    const Cvec2 s = getScreenSpaceCoord(eyePoint, app->projection(), app->framebufferWidth(), app->framebufferHeight());
    return {static_cast<int>(std::lround(s[0])), app->windowHeight() - 1 - static_cast<int>(std::lround(s[1]))};
  }

  // The world-space centre of the first shape directly under the named transform node.
  Cvec3 shapeCenter(const std::string& parentName) const {
    for (const auto& visit : listPaths(app->scene().world))
      if (visit.shape && visit.path.back()->getName() == parentName)
        return Cvec3(rigTFormToMatrix(accumRbt(visit.path)) * visit.shape->getAffineMatrix() * Cvec4(0, 0, 0, 1));
    ADD_FAILURE() << "no shape under " << parentName;
    return Cvec3();
  }

  // p, then a left click at window (x, y); returns the line the app printed.
  std::string clickPick(int x, int y) {
    out.str("");
    app->keyboard('p');
    out.str("");
    app->mouse(MouseButton::Left, true, x, y);
    app->mouse(MouseButton::Left, false, x, y);
    return out.str();
  }
};

inline std::array<int, 3> pixelAt(const Image& img, int x, int yTop) {
  const size_t i = (static_cast<size_t>(yTop) * static_cast<size_t>(img.width) + static_cast<size_t>(x)) * 3;
  return {img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]};
}
