// Headless OpenGL: an OSMesa context (software rendering into main memory) for the
// headless program and the tests. Relies on libOSMesa and GLEW; never link this into
// the GLUT window program (see docs/platform.md: one GL path per executable).
#pragma once

#include <string>
#include <vector>

#include "session/replay/surface.h"

// Which kind of context to ask for.
//   Compatibility: legacy + modern GL (2.1 or later), runs the GLSL 1.20 shaders.
//   Core: a 3.2+ core profile context, runs GLSL 1.50 shaders.
// On OpenGL 3.0 and later (a core profile always) a vertex array object is created and bound
// for the lifetime of the context (setUpGlewAndVertexArray, glsupport.h).
enum class GlProfile { Compatibility, Core };

// Owns one OSMesa context and the memory it renders into.
//
// Contract:
//  - The constructor leaves the context current on the calling thread, with GLEW
//    initialised (GL entry points beyond 1.1 are usable), a 24-bit depth buffer, and
//    a y-up colour buffer (row 0 is the bottom row, as glReadPixels expects).
//  - Any failure throws std::runtime_error naming the step that failed; a version
//    problem names the GL version needed and the one obtained.
//  - Intended use is one context at a time per process: GLEW's function pointers are
//    process-wide. The destructor makes this context current (if it is not) to delete
//    its GL objects, and leaves no context current afterwards.
class OffscreenContext final : public ReplaySurface {
public:
  OffscreenContext(int width, int height, GlProfile profile, ColorFormat format = ColorFormat::RGBA8);
  ~OffscreenContext();

  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Makes the colour buffer width x height and the context current on it. Width and
  // height are clamped to >= 1 (OSMesa cannot bind an empty buffer). GL objects
  // (textures, buffers, shaders, the VAO) survive; pixel contents do not. The viewport
  // is not changed: callers set it, as they would on a window reshape.
  // The buffer OSMesa renders into only grows (by at least half when it must): a smaller
  // size is the lower-left corner of it, which is where the viewport, glReadPixels and
  // readFramebuffer work (y is up). Reason: Mesa 22's OSMesa keeps the colour and depth
  // textures of every buffer size it was bound at until the context is destroyed, so
  // binding a new buffer on every resize would grow memory without bound.
  void resize(int width, int height) override;

  int width() const { return width_; }
  int height() const { return height_; }
  GlProfile profile() const { return profile_; }
  ColorFormat format() const { return format_; }

  // GL_VERSION and GL_RENDERER strings, queried from the current context (this one,
  // under the one-context-at-a-time contract above).
  std::string glVersion() const;
  std::string renderer() const override;

private:
  // Allocates a width x height buffer and makes the context current on it; on success
  // it replaces buffer_/bufferWidth_/bufferHeight_, on failure (throws) nothing changes.
  void bind(int width, int height, const char* step);

  void* ctx_ = nullptr;                // OSMesaContext, kept opaque so this header needs no GL headers
  std::vector<unsigned char> buffer_;  // the colour buffer OSMesa renders into
  int bufferWidth_ = 1;                // its size, at least width_ x height_
  int bufferHeight_ = 1;
  int width_ = 1;  // the size asked for
  int height_ = 1;
  GlProfile profile_;
  ColorFormat format_;
  unsigned int vao_ = 0;  // the one bound VAO; 0 below OpenGL 3.0
};
