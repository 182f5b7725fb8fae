// Helpers shared by the GL tests: an App on an OSMesa context, clicking it, and reading pixels of
// the frame. Where to click: support/window_pixel.h.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <sstream>
#include <string>

#include "app/app.h"
#include "app/files/image.h"
#include "front/headless/offscreen.h"
#include "support/window_pixel.h"

struct TestApp {
  std::ostringstream out;  // what the app prints ("picked: ...")
  std::unique_ptr<OffscreenContext> context;
  std::unique_ptr<App> app;

  explicit TestApp(ShaderVariant variant = ShaderVariant::Gl3, ColorFormat format = ColorFormat::RGBA8, int width = 512,
                   int height = 512, PickMethod pick = PickMethod::IdPass) {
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
