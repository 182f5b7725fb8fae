// Task 4 judged by the handout's rule, not by another robot's pixels: "a complete robot with at
// least the following parts: head, left/right upper arm, left/right lower arm, left/right upper
// leg, left/right lower leg". Read from a state file (statefile.h), in the robot's own frame, so
// any proportions and shapes pass. Used by scripts' `expect robot` and by the grader's judge.
#pragma once

#include <string>
#include <vector>

#include "session/statefile/statefile.h"

// The joints the rule looks for, each below ROBOT (robot1, ...) as ROBOT/NAME.
struct RobotPart {
  const char* joint;   // "left-elbow"
  const char* parent;  // the joint it must hang from ("left-shoulder"), or "" (anywhere below the robot)
  const char* what;    // "left lower arm"
};
extern const RobotPart kRobotParts[9];

// What breaks the rule for robot `robot` in `state`, one sentence each; empty if it holds. The rule:
// the robot node has a shape (the torso); every part of kRobotParts is a joint of its own with at
// least one shape directly under it, each lower limb's joint hangs from its upper limb's, and every
// part is below the robot node; in the robot's frame (x its right, y up), with the torso's box the
// bounds of the shapes directly under the robot node and a part's centre the middle of the bounds
// of all the shapes directly under its joint (a ball at a hip counts with the leg it turns, not
// alone): the head is centred above the box, the legs below it, the arms beside it; left parts are
// centred on the robot's -x side, right parts on +x. A shape's bounds are its geometry's
// (statefile.h: a sphere's reach its radius, a cube's half its side).
std::vector<std::string> robotRuleProblems(const SceneState& state, const std::string& robot);
