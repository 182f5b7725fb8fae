// The ray-cast picker (see raypick.h).
#include "oracle/raypick.h"

#include <algorithm>
#include <limits>
#include <vector>

#include "geometry.h"
#include "graph/paths.h"
#include "oracle/pathproduct.h"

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

PickResult pickWithRay(const std::shared_ptr<SgTransformNode>& root, const RigTForm& eyeRbt,
                       const Matrix4& projection, int x, int y, int framebufferWidth, int framebufferHeight) {
  if (x < 0 || y < 0 || x >= framebufferWidth || y >= framebufferHeight) return {};
  // Eye space: the ray starts at the eye and passes through the pixel's centre on the near plane.
  const Cvec4 ndc(2.0 * (x + 0.5) / framebufferWidth - 1.0, 2.0 * (y + 0.5) / framebufferHeight - 1.0, -1.0, 1.0);
  // (Which of NDC z = -1 / +1 is the near plane depends on the projection; only the depth range matters.)
  const Cvec4 nearPoint = inv(projection) * ndc;
  const Cvec3 throughNear = Cvec3(nearPoint) / nearPoint[3];
  const Ray ray{Cvec3(), throughNear / -throughNear[2]};  // direction scaled so that t = -z (depth)
  // What the projection keeps: depths between the near and far planes.
  const Cvec4 farPoint = inv(projection) * Cvec4(ndc[0], ndc[1], 1.0, 1.0);
  const double depthA = -throughNear[2], depthB = -farPoint[2] / farPoint[3];
  const double nearDepth = std::min(depthA, depthB), farDepth = std::max(depthA, depthB);

  const RigTForm invEye = inv(eyeRbt);
  double best = std::numeric_limits<double>::infinity();
  const SgPath* bestPath = nullptr;
  long id = 0, bestId = 0;  // numbered as the Picker numbers them: every shape in traversal order
  const auto visits = listPaths(root);
  for (const auto& visit : visits) {
    if (!visit.shape) continue;
    ++id;
    const auto* shape = dynamic_cast<const MyShapeNode*>(visit.shape.get());
    if (!shape) continue;
    const Matrix4 toEye = rigTFormToMatrix(invEye * pathProductRbt(visit.path)) * shape->getAffineMatrix();
    const Mesh& mesh = shape->getGeometry()->mesh();
    std::vector<Cvec3> eyePositions;
    eyePositions.reserve(mesh.vertices.size());
    for (const auto& v : mesh.vertices) eyePositions.push_back(Cvec3(toEye * Cvec4(v.p[0], v.p[1], v.p[2], 1.0)));
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
      const double t = intersectFrontFace(ray, eyePositions[mesh.indices[i]], eyePositions[mesh.indices[i + 1]],
                                          eyePositions[mesh.indices[i + 2]]);
      if (t >= nearDepth && t <= farDepth && t < best) {
        best = t;
        bestPath = &visit.path;
        bestId = id;
      }
    }
  }
  if (!bestPath) return {};
  // The shape's joint: the SgRbtNode nearest the shape on its path, as the Picker maps it.
  PickResult result;
  result.id = bestId;
  for (size_t n = bestPath->size(); n > 0 && !result.node; --n) {
    result.node = std::dynamic_pointer_cast<SgRbtNode>((*bestPath)[n - 1]);
    if (result.node) result.path.assign(bestPath->begin(), bestPath->begin() + static_cast<long>(n));
  }
  return result;
}
