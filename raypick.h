// The ray-cast picker: a CPU pick that needs no pixel read-back, with the ID pass's answer (the
// tests' oracle, and `--pick ray`). Not part of the assignment; it reads the scene graph only.
#pragma once

#include <memory>

#include "matrix4.h"
#include "picker.h"
#include "rigtform.h"
#include "scenegraph.h"

// The ray from the eye through the centre of framebuffer pixel (x, y), intersected with every
// shape's front-facing triangles in world space; the nearest hit wins. Same answer type; the ID is
// counted as the Picker numbers shapes (pickable shapes in traversal order, from 1).
PickResult pickWithRay(const std::shared_ptr<SgTransformNode>& root, const RigTForm& eyeRbt,
                       const Matrix4& projection, int x, int y, int framebufferWidth, int framebufferHeight);
