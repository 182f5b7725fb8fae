// The ray-cast picker (see raypick.h).
#include "app/oracle/raypick.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "app/oracle/pathproduct.h"

namespace {

struct Ray {
  Cvec3 origin, direction;
};

// Möller–Trumbore; returns the distance along the ray, or a negative number for a miss or a
// back-facing triangle (GL culls those, so they cannot be clicked).
double intersectFrontFace(const Ray& ray, const Cvec3& a, const Cvec3& b, const Cvec3& c) {
  const Cvec3 e1 = b - a, e2 = c - a;
  if (dot(cross(e1, e2), ray.direction) >= 0) return -1;  // back-facing or edge-on
  const Cvec3 p = cross(ray.direction, e2);
  const double det = dot(e1, p);
  const Cvec3 s = ray.origin - a;
  const double u = dot(s, p) / det;
  if (u < 0 || u > 1) return -1;
  const Cvec3 q = cross(s, e1);
  const double v = dot(ray.direction, q) / det;
  if (v < 0 || u + v > 1) return -1;
  return dot(e2, q) / det;
}

}  // namespace

RayCaster::RayCaster(const std::shared_ptr<SgTransformNode>& root, const RigTForm& eyeRbt, const Matrix4& projection,
                     int framebufferWidth, int framebufferHeight)
    : visits_(listPaths(root)), invProjection_(inv(projection)), width_(framebufferWidth), height_(framebufferHeight) {
  const RigTForm invEye = inv(eyeRbt);
  long id = 0;  // numbered as the Picker numbers them: every shape in traversal order
  for (size_t i = 0; i < visits_.size(); ++i) {
    const SgPathVisit& visit = visits_[i];
    if (!visit.shape) continue;
    ++id;
    const auto* shape = dynamic_cast<const MyShapeNode*>(visit.shape.get());
    if (!shape) continue;
    EyeShape eyeShape{i, id, &shape->getGeometry()->mesh(), {}, Cvec3(), 0};
    const Matrix4 toEye = rigTFormToMatrix(invEye * pathProductRbt(visit.path)) * shape->getAffineMatrix();
    Cvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    eyeShape.positions.reserve(eyeShape.mesh->vertices.size());
    for (const auto& v : eyeShape.mesh->vertices) {
      eyeShape.positions.push_back(Cvec3(toEye * Cvec4(v.p[0], v.p[1], v.p[2], 1.0)));
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], eyeShape.positions.back()[a]);
        hi[a] = std::max(hi[a], eyeShape.positions.back()[a]);
      }
    }
    if (eyeShape.positions.empty()) continue;
    eyeShape.center = (lo + hi) * 0.5;
    for (const Cvec3& p : eyeShape.positions) eyeShape.radius = std::max(eyeShape.radius, norm(p - eyeShape.center));
    shapes_.push_back(std::move(eyeShape));
  }
}

const SgPathVisit* RayCaster::nearest(int x, int y, long* id) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return nullptr;
  // Eye space: the ray starts at the eye and passes through the pixel's centre on the near plane.
  const Cvec4 ndc(2.0 * (x + 0.5) / width_ - 1.0, 2.0 * (y + 0.5) / height_ - 1.0, -1.0, 1.0);
  // (Which of NDC z = -1 / +1 is the near plane depends on the projection; only the depth range matters.)
  const Cvec4 nearPoint = invProjection_ * ndc;
  const Cvec3 throughNear = Cvec3(nearPoint) / nearPoint[3];
  const Ray ray{Cvec3(), throughNear / -throughNear[2]};  // direction scaled so that t = -z (depth)
  // What the projection keeps: depths between the near and far planes.
  const Cvec4 farPoint = invProjection_ * Cvec4(ndc[0], ndc[1], 1.0, 1.0);
  const double depthA = -throughNear[2], depthB = -farPoint[2] / farPoint[3];
  const double nearDepth = std::min(depthA, depthB), farDepth = std::max(depthA, depthB);
  const double directionLength = norm(ray.direction);

  double best = std::numeric_limits<double>::infinity();
  const EyeShape* bestShape = nullptr;
  for (const EyeShape& shape : shapes_) {
    // Every hit lies in the shape's sphere, so a ray farther from its centre than its radius (with
    // a margin for rounding) hits none of its triangles.
    if (norm(cross(shape.center, ray.direction)) / directionLength > shape.radius * (1 + 1e-9) + 1e-12) continue;
    const auto& indices = shape.mesh->indices;
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
      const double t = intersectFrontFace(ray, shape.positions[indices[i]], shape.positions[indices[i + 1]],
                                          shape.positions[indices[i + 2]]);
      if (t >= nearDepth && t <= farDepth && t < best) {
        best = t;
        bestShape = &shape;
      }
    }
  }
  if (!bestShape) return nullptr;
  if (id) *id = bestShape->id;
  return &visits_[bestShape->visit];
}

const SgPathVisit* RayCaster::nearestShape(int x, int y) const { return nearest(x, y, nullptr); }

PickResult RayCaster::pick(int x, int y) const {
  long id = 0;
  const SgPathVisit* hit = nearest(x, y, &id);
  if (!hit) return {};
  // The shape's joint: the SgRbtNode nearest the shape on its path, as the Picker maps it.
  PickResult result;
  result.id = id;
  for (size_t n = hit->path.size(); n > 0 && !result.node; --n) {
    result.node = std::dynamic_pointer_cast<SgRbtNode>(hit->path[n - 1]);
    if (result.node) result.path.assign(hit->path.begin(), hit->path.begin() + static_cast<long>(n));
  }
  return result;
}

PickResult pickWithRay(const std::shared_ptr<SgTransformNode>& root, const RigTForm& eyeRbt, const Matrix4& projection,
                       int x, int y, int framebufferWidth, int framebufferHeight) {
  if (x < 0 || y < 0 || x >= framebufferWidth || y >= framebufferHeight) return {};
  return RayCaster(root, eyeRbt, projection, framebufferWidth, framebufferHeight).pick(x, y);
}
