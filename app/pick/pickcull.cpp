// Culling the ID pass to the clicked pixel (see pickcull.h).
#include "app/pick/pickcull.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <typeinfo>

namespace {

// The eye-space point that framebuffer position (px, py) and NDC depth ndcZ unproject to.
Cvec3 unproject(const Matrix4& invProjection, const GLint viewport[4], double px, double py, double ndcZ) {
  const Cvec4 ndc(2.0 * (px - viewport[0]) / viewport[2] - 1.0, 2.0 * (py - viewport[1]) / viewport[3] - 1.0, ndcZ,
                  1.0);
  const Cvec4 eye = invProjection * ndc;
  return Cvec3(eye) / eye[3];
}

}  // namespace

// The rays through the pixel's centre and corners, written as origin (z = 0) + depth * direction.
PixelRay pixelRay(const ShaderState& pickSS, int x, int y) {
  GLfloat m[16];
  glGetUniformfv(pickSS.program, pickSS.h_uProjMatrix, m);  // exactly what the pass projects with
  const Matrix4 invProjection = inv(Matrix4().readFromColumnMajorMatrix(m));
  GLint viewport[4] = {0, 0, 1, 1};
  glGetIntegerv(GL_VIEWPORT, viewport);
  auto rayThrough = [&](double px, double py) {
    const Cvec3 a = unproject(invProjection, viewport, px, py, -1.0);
    const Cvec3 b = unproject(invProjection, viewport, px, py, 1.0);
    PixelRay ray;
    ray.direction = (b - a) / (a[2] - b[2]);  // z component -1: one unit of depth per unit of s
    ray.origin = a + ray.direction * a[2];    // back (or forward) along the ray to z = 0
    return ray;
  };
  PixelRay ray = rayThrough(x + 0.5, y + 0.5);
  // A pixel's rays at one depth form a parallelogram; its farthest points from the centre are corners,
  // and opposite corners are equally far, so two corners suffice.
  for (const PixelRay& corner : {rayThrough(x, y), rayThrough(x + 1.0, y)}) {
    ray.footprintAtEye = std::max(ray.footprintAtEye, norm(corner.origin - ray.origin));
    ray.footprintPerDepth = std::max(ray.footprintPerDepth, norm(corner.direction - ray.direction));
  }
  return ray;
}

// A point p of the shape drawn at the pixel has depth s in the sphere's depth range [d - r, d + r]
// and lies within footprint(s) of the centre ray, so the sphere's centre is within r +
// footprint(|d| + r) of the ray's line. Farther than that (with a factor 2 of slack for the
// rasteriser's float and sub-pixel snapping), the shape cannot reach the pixel.
bool PickCuller::culls(const SgShapeNode& shape, const RigTForm& toEye) {
  // typeid, not dynamic_cast: asked for every shape of every pick, a dynamic_cast cost 3-4% of
  // the pick at 1,000 robots. A class derived from MyShapeNode is then drawn, never culled.
  return typeid(shape) == typeid(MyShapeNode) && missesRay(static_cast<const MyShapeNode&>(shape), toEye);
}

bool PickCuller::missesRay(const MyShapeNode& shape, const RigTForm& toEye) {
  const Geometry* geometry = shape.getGeometry().get();
  if (geometry->mesh().vertices.empty()) return true;  // nothing to draw
  auto found = meshBounds_.find(geometry);
  if (found == meshBounds_.end()) {
    // Object-space sphere: centred on the vertices' bounding box, through the farthest vertex.
    const auto& vertices = geometry->mesh().vertices;
    Cvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const auto& v : vertices)
      for (int i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], static_cast<double>(v.p[i]));
        hi[i] = std::max(hi[i], static_cast<double>(v.p[i]));
      }
    Sphere sphere;
    sphere.center = (lo + hi) * 0.5;
    for (const auto& v : vertices)
      sphere.radius = std::max(sphere.radius, norm(Cvec3(v.p[0], v.p[1], v.p[2]) - sphere.center));
    found = meshBounds_.emplace(geometry, sphere).first;
  }
  const Sphere& objectSphere = found->second;
  // To eye space: the affine matrix A may scale, the accumulated RBT does not. |A v| <= |A|_F |v|
  // (Frobenius norm of A's linear part) bounds how far A stretches any radius.
  const Matrix4 affine = shape.getAffineMatrix();
  double frobenius2 = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) frobenius2 += affine(i, j) * affine(i, j);
  const double radius = objectSphere.radius * std::sqrt(frobenius2);
  const Cvec3 center = Cvec3(toEye * (affine * Cvec4(objectSphere.center, 1.0)));

  const Cvec3 w = center - ray_.origin;
  const double along = dot(w, ray_.direction) / norm2(ray_.direction);
  const double distance = norm(w - ray_.direction * along);
  const double depth = std::fabs(center[2]) + radius;  // |s| <= |d| + r for every point of the sphere
  const double footprint = ray_.footprintAtEye + depth * ray_.footprintPerDepth;
  return distance > radius + 2.0 * footprint;
}
