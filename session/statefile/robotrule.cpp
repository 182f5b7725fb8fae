// Task 4's rule (see robotrule.h).
#include "session/statefile/robotrule.h"

#include <algorithm>
#include <cmath>
#include <limits>

const RobotPart kRobotParts[9] = {
    {"neck", "", "head"},
    {"left-shoulder", "", "left upper arm"},
    {"left-elbow", "left-shoulder", "left lower arm"},
    {"right-shoulder", "", "right upper arm"},
    {"right-elbow", "right-shoulder", "right lower arm"},
    {"left-hip", "", "left upper leg"},
    {"left-knee", "left-hip", "left lower leg"},
    {"right-hip", "", "right upper leg"},
    {"right-knee", "right-hip", "right lower leg"},
};

namespace {

struct Box {
  Cvec3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
  void add(const Cvec3& p) {
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  }
  bool empty() const { return !(lo[0] <= hi[0]); }
  Cvec3 middle() const { return (lo + hi) * 0.5; }
};

// Grows box by the 8 corners of shape's own bounds (statefile.h), in the frame toFrame maps into.
void addShape(Box& box, const ShapeState& shape, const RigTForm& toFrame) {
  for (int corner = 0; corner < 8; ++corner) {
    Cvec3 p = shape.center;
    for (int a = 0; a < 3; ++a) p += shape.axes[a] * ((corner >> a & 1) ? shape.hi[a] : shape.lo[a]);
    box.add(Cvec3(toFrame * Cvec4(p, 1.0)));
  }
}

const NodeState* findNode(const SceneState& s, const std::string& name) {
  for (const NodeState& n : s.nodes)
    if (n.name == name) return &n;
  return nullptr;
}

bool isBelow(const SceneState& s, const std::string& name, const std::string& ancestor) {
  for (const NodeState* n = findNode(s, name); n && !n->parent.empty(); n = findNode(s, n->parent))
    if (n->parent == ancestor) return true;
  return false;
}

std::string point(const Cvec3& c) {
  return "(" + std::to_string(c[0]).substr(0, 6) + ", " + std::to_string(c[1]).substr(0, 6) + ", " +
         std::to_string(c[2]).substr(0, 6) + ")";
}

}  // namespace

std::vector<std::string> robotRuleProblems(const SceneState& s, const std::string& robot) {
  std::vector<std::string> problems;
  const NodeState* robotNode = findNode(s, robot);
  if (!robotNode) return {"there is no node '" + robot + "'"};
  if (!robotNode->hasWorld) return {"'" + robot + "' has no world frame in the state"};
  const RigTForm toRobot = inv(robotNode->world);
  // The torso's box: the bounds of every shape directly under the robot node.
  Box torso;
  for (const ShapeState& shape : s.shapes)
    if (shape.parent == robot) addShape(torso, shape, toRobot);
  if (torso.empty()) return {"'" + robot + "' has no shape directly under it (the torso)"};
  for (const RobotPart& part : kRobotParts) {
    const std::string name = robot + "/" + part.joint;
    const NodeState* joint = findNode(s, name);
    const std::string label = std::string("the ") + part.what + " (" + name + ")";
    if (!joint) {
      problems.push_back(label + " is missing: no joint of that name");
      continue;
    }
    if (*part.parent && joint->parent != robot + "/" + part.parent)
      problems.push_back(label + " hangs from '" + joint->parent + "', not from " + robot + "/" + part.parent);
    else if (!isBelow(s, name, robot))
      problems.push_back(label + " is not below " + robot);
    // The part is all its shapes (a ball at the joint as much as the limb): its place is the
    // middle of their bounds, so a ball inside the torso's edge does not make a leg "not below".
    Box bounds;
    int shapes = 0;
    for (const ShapeState& shape : s.shapes) {
      if (shape.parent != name) continue;
      ++shapes;
      addShape(bounds, shape, toRobot);
    }
    if (shapes == 0) {
      problems.push_back(label + " has no shape directly under its joint");
      continue;
    }
    const Cvec3 c = bounds.middle();
    const std::string its = shapes == 1 ? std::string("its shape") : "its " + std::to_string(shapes) + " shapes";
    const std::string at =
        label + ", centred at " + point(c) + " in the robot's frame (the middle of the bounds of " + its + "),";
    const std::string jointName = part.joint;
    const bool head = jointName == "neck";
    const bool leg = jointName.find("hip") != std::string::npos || jointName.find("knee") != std::string::npos;
    const bool left = jointName.rfind("left", 0) == 0, right = jointName.rfind("right", 0) == 0;
    if (head && !(c[1] > torso.hi[1])) problems.push_back(at + " is not above the torso");
    if (leg && !(c[1] < torso.lo[1])) problems.push_back(at + " is not below the torso");
    if (!head && !leg && !(c[0] < torso.lo[0] || c[0] > torso.hi[0]))
      problems.push_back(at + " is not beside the torso");
    if (left && !(c[0] < 0)) problems.push_back(at + " is not on the robot's left (-x) side");
    if (right && !(c[0] > 0)) problems.push_back(at + " is not on the robot's right (+x) side");
  }
  return problems;
}
