// Task 4's rule (see robotrule.h).
#include "statefile/robotrule.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

const RobotPart kRobotParts[9] = {
    {"neck", "", "head"},
    {"left-shoulder", "", "left upper arm"},   {"left-elbow", "left-shoulder", "left lower arm"},
    {"right-shoulder", "", "right upper arm"}, {"right-elbow", "right-shoulder", "right lower arm"},
    {"left-hip", "", "left upper leg"},        {"left-knee", "left-hip", "left lower leg"},
    {"right-hip", "", "right upper leg"},      {"right-knee", "right-hip", "right lower leg"},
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
};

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

}  // namespace

std::vector<std::string> robotRuleProblems(const SceneState& s, const std::string& robot) {
  std::vector<std::string> problems;
  const NodeState* robotNode = findNode(s, robot);
  if (!robotNode) return {"there is no node '" + robot + "'"};
  if (!robotNode->hasWorld) return {"'" + robot + "' has no world frame in the state"};
  const RigTForm toRobot = inv(robotNode->world);
  const auto inRobot = [&](const Cvec3& world) { return Cvec3(toRobot * Cvec4(world, 1.0)); };
  // The torso's box: every corner of every shape directly under the robot node.
  Box torso;
  for (const ShapeState& shape : s.shapes) {
    if (shape.parent != robot) continue;
    for (int corner = 0; corner < 8; ++corner) {
      Cvec3 p = shape.center;
      for (int a = 0; a < 3; ++a) p += shape.axes[a] * ((corner >> a & 1) ? 0.5 : -0.5);
      torso.add(inRobot(p));
    }
  }
  if (!(torso.lo[0] <= torso.hi[0])) return {"'" + robot + "' has no shape directly under it (the torso)"};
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
    int shapes = 0;
    for (const ShapeState& shape : s.shapes) {
      if (shape.parent != name) continue;
      ++shapes;
      const Cvec3 c = inRobot(shape.center);
      const std::string at = label + "'s shape, centred at (" + std::to_string(c[0]).substr(0, 6) + ", " +
                             std::to_string(c[1]).substr(0, 6) + ", " + std::to_string(c[2]).substr(0, 6) +
                             ") in the robot's frame,";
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
    if (shapes == 0) problems.push_back(label + " has no shape directly under its joint");
  }
  return problems;
}
