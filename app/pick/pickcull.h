// Culling the ID pass to the clicked pixel (PickOptions::cullToRay): a shape whose bounding sphere
// stays farther from the pixel's rays than they spread cannot reach the pixel, so the pass need
// not draw it. Not part of the assignment: the Picker's Drawer asks it (drawer.h's ShapeCuller),
// after the Picker has numbered the shape, so the IDs are the same with culling and without.
#pragma once

#include <unordered_map>

#include "drawer.h"
#include "geometry.h"
#include "glsupport.h"
#include "rigtform.h"
#include "scenegraph.h"

// The pixel being picked, as a bundle of eye-space rays. The point at depth s (= -z) on the ray
// through the pixel's centre is origin + s * direction; every point that the pixel's rays reach at
// depth s lies within footprint(s) = footprintAtEye + s * footprintPerDepth of it (its distance to
// the pixel's corners; footprintAtEye is 0 in perspective).
struct PixelRay {
  Cvec3 origin, direction;  // origin.z = 0, direction.z = -1
  double footprintAtEye = 0, footprintPerDepth = 0;
};

// The rays through framebuffer pixel (x, y) (origin bottom-left), from the projection pickSS (in
// use) projects with and the GL viewport. Needs a current GL context.
PixelRay pixelRay(const ShaderState& pickSS, int x, int y);

class PickCuller : public ShapeCuller {
public:
  explicit PickCuller(const PixelRay& ray) : ray_(ray) {}
  // True only if no point of the shape can reach the pixel; toEye is inv(eye) · C(the shape's
  // parent), the Drawer's accumulated RBT at the shape. Shapes other than MyShapeNode are drawn.
  bool culls(const SgShapeNode& shape, const RigTForm& toEye) override;
  bool missesRay(const MyShapeNode& shape, const RigTForm& toEye);

private:
  struct Sphere {
    Cvec3 center;
    double radius = 0;
  };
  PixelRay ray_;
  std::unordered_map<const Geometry*, Sphere> meshBounds_;  // object space, one per geometry
};
