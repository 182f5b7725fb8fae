// Where the tests click: the window pixel in which a world point is drawn, computed from the
// App's eye and projection with the viewport mapping written out here (not getScreenSpaceCoord).
// Needs no GL context. Used by the GL tests, the headless tests and the soak.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "app/graph/paths.h"
#include "app/oracle/pathproduct.h"
#include "app/app.h"

struct Pixel {  // window coordinates as GLUT reports them: origin top-left
  int x = 0, y = 0;
};

// GL pixel coordinates (origin bottom-left, pixel i's centre at i) of eye-space point `eyePoint`
// under `projection` in a width x height viewport: clip = P * point, NDC = clip / w, and the
// viewport maps NDC -1..1 onto the pixel edges 0..size, so a coordinate is (NDC + 1) * size / 2 -
// 1/2. Throws std::runtime_error if the point is not in front of the eye, the viewport is empty,
// or the point lands more than a million pixels away (too close to the eye plane to click).
inline Cvec2 glPixelOfEyePoint(const Cvec3& eyePoint, const Matrix4& projection, int width, int height) {
  if (!(eyePoint[2] < 0)) throw std::runtime_error("glPixelOf: the point is not in front of the eye");
  if (width < 1 || height < 1) throw std::runtime_error("glPixelOf: the window is minimised");
  const Cvec4 clip = projection * Cvec4(eyePoint, 1.0);
  const Cvec2 gl((clip[0] / clip[3] + 1) * width / 2 - 0.5, (clip[1] / clip[3] + 1) * height / 2 - 0.5);
  if (!(std::abs(gl[0]) < 1e6 && std::abs(gl[1]) < 1e6))
    throw std::runtime_error("glPixelOf: the point is drawn far outside the window");
  return gl;
}

// The same for world point `world` seen from the app's eye, in its framebuffer.
inline Cvec2 glPixelOf(const App& app, const Cvec3& world) {
  return glPixelOfEyePoint(Cvec3(app.invEyeRbt() * Cvec4(world, 1.0)), app.projection(), app.framebufferWidth(),
                           app.framebufferHeight());
}

// The index of the pixel whose centre is nearest pixel coordinate c (centres at whole numbers).
// Halves round up, the same way for negative coordinates as for positive ones.
inline int nearestPixelIndex(double c) { return static_cast<int>(std::floor(c + 0.5)); }

// The window pixel whose centre is nearest GL pixel point `gl` (y_window = height - 1 - y_gl).
inline Pixel nearestWindowPixel(const App& app, const Cvec2& gl) {
  return {nearestPixelIndex(gl[0]), app.windowHeight() - 1 - nearestPixelIndex(gl[1])};
}

// The window pixel in which world point `world` is drawn (see glPixelOf for when it throws).
inline Pixel windowPixelOf(const App& app, const Cvec3& world) {
  return nearestWindowPixel(app, glPixelOf(app, world));
}

// GL pixel coordinates of the centre of window pixel p: the inverse of nearestWindowPixel.
inline Cvec2 glPoint(const App& app, const Pixel& p) { return Cvec2(p.x, app.windowHeight() - 1 - p.y); }

// The world-space centre of the first shape directly under the named transform node.
inline Cvec3 shapeCenter(const App& app, const std::string& parentName) {
  for (const auto& visit : listPaths(app.scene().world))
    if (visit.shape && visit.path.back()->getName() == parentName)
      return Cvec3(rigTFormToMatrix(pathProductRbt(visit.path)) * visit.shape->getAffineMatrix() * Cvec4(0, 0, 0, 1));
  throw std::runtime_error("no shape under " + parentName);
}

// The window pixel of a part (the centre of the shape under joint `part`) in the default scene,
// seen from the sky camera in a width x height window.
inline Pixel partPixel(const std::string& part, int width = 512, int height = 512) {
  AppOptions options;
  options.width = width;
  options.height = height;
  std::ostringstream ignored;
  const App app(options, ignored);
  return windowPixelOf(app, shapeCenter(app, part));
}

// "x y", as an event script writes a pixel.
inline std::string at(const Pixel& p) { return std::to_string(p.x) + " " + std::to_string(p.y); }
