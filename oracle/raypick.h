// The ray-cast picker: a CPU pick that needs no pixel read-back, with the ID pass's answer. The
// tests' oracle for Task 2, and `--pick ray` (checks of the other tasks that click parts need no
// Task 2 code). Not part of the assignment, and none of the student's code is in it.
#pragma once

#include <memory>

#include "matrix4.h"
#include "pick/idpass.h"
#include "rigtform.h"
#include "scenegraph.h"

// The ray from the eye through the centre of framebuffer pixel (x, y), intersected with every
// shape's front-facing triangles in world space; the nearest hit wins. Same answer type; the ID is
// counted as the Picker numbers shapes (every shape, in traversal order, from 1).
PickResult pickWithRay(const std::shared_ptr<SgTransformNode>& root, const RigTForm& eyeRbt,
                       const Matrix4& projection, int x, int y, int framebufferWidth, int framebufferHeight);
