// The test oracle for frames: the plain product of the RBTs along a path, with none of the
// student's code in it. For the state dump (what the grader compares) and the ray-cast oracle, so
// they stay right whatever Task 3 does. Not for the app: the app's frames come from the student's
// getPathAccumRbt.
#pragma once

#include "scenegraph.h"

// Product of the RBTs along path[1..size-1-offset] (the root's own RBT is excluded): for the path
// (w, o, s, l), pathProductRbt(path) = O·S·L = C(l) and pathProductRbt(path, 1) = O·S = C(s).
// Throws std::invalid_argument if the offset is outside the path.
RigTForm pathProductRbt(const SgPath& path, int offsetFromEnd = 0);
