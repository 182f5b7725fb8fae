// What a script replays on (replay.h): a GL surface whose size a `resize` line sets. The headless
// runner's is an OSMesa buffer (offscreen.h), the window program's its own window (front/glut.cpp).
#pragma once

#include <string>

// Colour buffer layout. RGB565 exists to test code (e.g. colour picking) against a
// framebuffer with fewer than 8 bits per channel (asst4-headless --color rgb565).
enum class ColorFormat { RGBA8, RGB565 };

class ReplaySurface {
public:
  // Makes the surface width x height (at least 1x1) and its context current. Throws
  // std::runtime_error if this surface cannot take that size.
  virtual void resize(int width, int height) = 0;
  virtual std::string renderer() const = 0;  // GL_RENDERER, for reports

protected:
  ~ReplaySurface() = default;
};
