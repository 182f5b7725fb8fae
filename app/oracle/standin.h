// The harness's stand-ins: in a check of one part of the assignment, the other parts' work is done
// by the harness's own code (the oracles), so that the check judges its own part alone, with the
// same verdict in a student's `make check` as in the grade. The grader turns them on for each check
// from the rubric (grading/checks/rubric.txt); the window and a student's own runs never have them.
#pragma once

#include <memory>
#include <string>

#include "rigtform.h"
#include "scenegraph.h"

struct ShaderState;

enum class StandIn : unsigned {
  Eye = 1,          // C(eye) (Task 3, viewing from any node): the path product from the world
  View = 2,         // invEyeRbt (Task 1): inv(C(eye)), the eye as App::eyeRbt gives it
  Drawing = 4,      // drawStuff's scene graph (Task 1): a Drawer from invEyeRbt
  Accumulator = 8,  // getPathAccumRbt (Task 3, RBT accumulator): the path product
};

// Whether the part's work is the harness's in this process (asst4-headless --stand-in). Given
// code asks this before it runs a part's region.
bool standingIn(StandIn part);

// The stand-ins themselves. Each throws std::logic_error when its part is not stood in: they do a
// task's work, and only a check of another part may have it done for it.
RigTForm standInEyeRbt(const std::shared_ptr<SgTransformNode>& world, const std::shared_ptr<SgTransformNode>& eye);
void standInDraw(SgTransformNode& world, const RigTForm& invEyeRbt, const ShaderState& curSS);
RigTForm standInPathAccumRbt(const std::shared_ptr<SgTransformNode>& source,
                             const std::shared_ptr<SgTransformNode>& destination, int offsetFromDestination);

// Throws the stand-ins' std::logic_error unless part is stood in (name: the stand-in, for the message).
void requireStandIn(StandIn part, const char* name);

// The runner's: turns on the stand-ins named in list ("eye,view,draw,accumulator", or "" for
// none). Throws std::invalid_argument naming an unknown one. A submission that calls it is refused
// by the grader (grading/pipeline/build-step.sh), as for every oracle.
void setStandIns(const std::string& list);
