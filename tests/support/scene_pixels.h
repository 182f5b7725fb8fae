// Where the scene's parts are on screen, from the App's own scene, eye and projection (no GL): the
// window pixels a test clicks, so that no test hard-codes coordinates.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "app.h"

struct WindowPixel {
  int x = 0, y = 0;  // window pixels, origin top-left
};

// The centre of the first shape directly under the transform node called parentName, in world space.
inline Cvec3 shapeCentreOf(const App& app, const std::string& parentName) {
  for (const SgPathVisit& visit : listPaths(app.scene().world)) {
    if (!visit.shape || visit.path.back()->getName() != parentName) continue;
    const Matrix4 world = rigTFormToMatrix(accumRbt(visit.path)) * visit.shape->getAffineMatrix();
    return Cvec3(world * Cvec4(0, 0, 0, 1));
  }
  throw std::runtime_error("no shape under " + parentName);
}

// The window pixel in which world point p is drawn: p through inv(C(eye)) and the projection to
// NDC, then to framebuffer pixels (pixel i covers [i, i+1)), then y flipped to the top-left origin.
inline WindowPixel windowPixelOfPoint(const App& app, const Cvec3& p) {
  const Cvec4 clip = app.projection() * (app.viewRbt() * Cvec4(p, 1.0));
  const double ndcX = clip[0] / clip[3], ndcY = clip[1] / clip[3];
  const int w = app.framebufferWidth(), h = app.framebufferHeight();
  const int x = static_cast<int>(std::floor((ndcX + 1) / 2 * w));
  const int yGl = static_cast<int>(std::floor((ndcY + 1) / 2 * h));
  return {x, h - 1 - yGl};
}

// The pixel of a part (the centre of the shape under joint `part`) in the default scene, seen
// from the sky camera in a width x height window.
inline WindowPixel partPixelOf(const std::string& part, int width = 512, int height = 512) {
  AppOptions options;
  options.width = width;
  options.height = height;
  std::ostringstream ignored;
  const App app(options, ignored);
  return windowPixelOfPoint(app, shapeCentreOf(app, part));
}
