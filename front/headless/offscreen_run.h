// asst4-headless's RunGl (run.h): one OSMesa context, and the app's shader programs in the shell's
// cache (session/shell.h), made on first use and kept for the next run, so that a batch pays for
// them, and for llvmpipe's compiling of its draw code, once.
#pragma once

#include <memory>

#include "session/shell.h"
#include "front/headless/offscreen.h"
#include "session/replay/run.h"

class OffscreenRunGl final : public RunGl {
public:
  OffscreenRunGl() = default;
  ~OffscreenRunGl() { shaders_.release(); }  // while the context is still there
  OffscreenRunGl(const OffscreenRunGl&) = delete;
  OffscreenRunGl& operator=(const OffscreenRunGl&) = delete;

  // Throws if OSMesa or GLEW fail. A colour format other than the last run's makes a new context.
  ReplaySurface& surface(const AppOptions& options, ColorFormat color) override {
    if (context_ && context_->format() != color) {
      shaders_.release();  // the programs belong to the context
      context_.reset();
    }
    if (!context_)
      context_ = std::make_unique<OffscreenContext>(
          options.width, options.height,
          options.shaders == ShaderVariant::Gl3 ? GlProfile::Core : GlProfile::Compatibility, color);
    else
      context_->resize(options.width, options.height);  // the previous run may have resized it
    return *context_;
  }

  std::shared_ptr<const AppShaders> shaders(const AppOptions& options) override { return shaders_.get(options); }

private:
  std::unique_ptr<OffscreenContext> context_;
  ShaderCache shaders_;
};
