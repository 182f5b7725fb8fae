// Confinement for code the grader did not write: the sandbox implements run.h's runSandboxed at
// every level (grading/instructor/grading.md, "Confinement levels"). Namespaces come from
// bubblewrap (bwrap); limits, supervision and the reasons are this layer's own. What a run is
// (its limits, view, options and result) is the grader's interface, grading/grader/run.h, which
// a tree without this folder (the starter) implements with limits only (unconfined.cpp).
#pragma once

#include "grading/grader/run.h"
