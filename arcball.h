// Arcball and screen-space helpers (the course's asst3 math). Screen coordinates are framebuffer
// pixel indices with the origin at the bottom-left (GL's), pixel i's centre at i.
#pragma once

#include <algorithm>
#include <cmath>

#include "cvec.h"
#include "matrix4.h"
#include "quat.h"

constexpr double kEpsilon = 1e-8;

// Vertical field of view for a window: 60 degrees, widened when the window is taller than wide so
// that the horizontal field of view stays 60 degrees.
inline double frustumFovY(int width, int height, double minFovDegrees = 60.0) {
  if (width >= height) return minFovDegrees;
  const double half = minFovDegrees * kPi / 360.0;
  return std::atan2(std::sin(half) * height / width, std::cos(half)) * 360.0 / kPi;
}

// Where eye-space point p lands on screen. Precondition: p is in front of the eye (p[2] < 0).
inline Cvec2 getScreenSpaceCoord(const Cvec3& p, const Matrix4& projection, int width, int height) {
  const Cvec4 q = projection * Cvec4(p, 1.0);
  return Cvec2(q[0] / q[3] * width / 2.0 + (width - 1) / 2.0, q[1] / q[3] * height / 2.0 + (height - 1) / 2.0);
}

// Eye-space length of one screen pixel at eye-space depth z (z < 0): the frustum's height at that
// depth, -2 z tan(fovy / 2), over the window's height in pixels.
inline double getScreenToEyeScale(double z, double fovyDegrees, int height) {
  return -(z * std::tan(fovyDegrees * kPi / 360.0)) * 2.0 / height;
}

// The arcball's screen radius in pixels: a quarter of the framebuffer's smaller side, at least 1.
inline double arcballScreenRadius(int framebufferWidth, int framebufferHeight) {
  return std::max(1.0, 0.25 * std::min(framebufferWidth, framebufferHeight));
}

// The point of the unit arcball sphere under screen point p, for a ball of screen radius r centred
// at c: inside the disc, z = sqrt(r² - |p - c|²); outside, the nearest point of the silhouette
// (z = 0). Normalised. Precondition r >= 1, so a point outside is never at the centre.
inline Cvec3 arcballSpherePoint(const Cvec2& p, const Cvec2& c, double r) {
  const Cvec2 d = p - c;
  const double d2 = dot(d, d);
  const Cvec3 v(d[0], d[1], d2 < r * r ? std::sqrt(r * r - d2) : 0.0);
  return normalize(v);
}

// The rotation that drags sphere point v0 to v1: (0, v1) * (0, -v0), which turns by twice the angle
// between them about v0 x v1, so a drag across the whole ball turns the object half a turn.
inline Quat arcballRotation(const Cvec3& v0, const Cvec3& v1) { return normalize(Quat(0.0, v1) * Quat(0.0, -v0)); }
