// The ray-cast picker: a CPU pick with the ID pass's answer and no read-back. The tests' oracle for
// Task 2, `--pick ray` (checks of other tasks need no Task 2 code) and click-part's aim
// (session/replay/partpixel.h). Not part of the assignment; none of the student's code is in it.
#pragma once

#include <memory>
#include <vector>

#include "geometry.h"
#include "app/graph/paths.h"
#include "matrix4.h"
#include "app/pick/idpass.h"
#include "rigtform.h"
#include "scenegraph.h"

// The ray from the eye through the centre of framebuffer pixel (x, y), intersected with every
// shape's front-facing triangles in world space; the nearest hit wins. Same answer type; the ID is
// counted as the Picker numbers shapes (every shape, in traversal order, from 1).
PickResult pickWithRay(const std::shared_ptr<SgTransformNode>& root, const RigTForm& eyeRbt, const Matrix4& projection,
                       int x, int y, int framebufferWidth, int framebufferHeight);

// The same caster for many pixels seen from one eye: the scene's shapes are put in eye space once,
// each with a bounding sphere that rays which miss it skip (same answers, a fraction of the work).
// It holds the scene as it was when built: rebuild it after anything moves.
class RayCaster {
public:
  RayCaster(const std::shared_ptr<SgTransformNode>& root, const RigTForm& eyeRbt, const Matrix4& projection,
            int framebufferWidth, int framebufferHeight);
  // The shape the ray through framebuffer pixel (x, y) (origin bottom-left) hits first, as the
  // visit of listPaths (app/graph/paths.h) that draws it: its path ends at the shape's transform node.
  // Null for the background or a pixel outside the framebuffer. Valid while the caster lives.
  const SgPathVisit* nearestShape(int x, int y) const;
  PickResult pick(int x, int y) const;  // pickWithRay's answer

private:
  struct EyeShape {
    size_t visit;  // index into visits_
    long id;       // the Picker's ID: every shape in traversal order, from 1
    const Mesh* mesh;
    std::vector<Cvec3> positions;  // the mesh's vertices in eye space
    Cvec3 center;                  // a sphere around every position
    double radius;
  };
  const SgPathVisit* nearest(int x, int y, long* id) const;
  std::vector<SgPathVisit> visits_;
  std::vector<EyeShape> shapes_;
  Matrix4 invProjection_;
  int width_, height_;
};
