// The graph the API probes build (asst4-probe) and the harness computes its expectations from
// (asst4-grade), independently: names, parents and RBTs only, in the assignment's notation
// (w = world, o = robot, s = shoulder, l = elbow), with decoy branches visited before the path.
#pragma once

#include <string>
#include <vector>

#include "rigtform.h"

struct ProbeNode {
  std::string name, parent;  // parent "" = the root
  RigTForm rbt;
  bool shapeBefore = false;  // a shape node is added under it before its children
};

inline std::vector<ProbeNode> probeGraph() {
  const auto at = [](double x, double y, double z, const Quat& q) { return RigTForm(Cvec3(x, y, z), q); };
  return {
      {"w", "", RigTForm(), true},
      {"decoy", "w", at(5, -1, 2, Quat::makeZRotation(40)), true},
      {"decoy-child", "decoy", at(0, 3, 0, Quat::makeXRotation(-70)), false},
      {"o", "w", at(-2, 1, 0.5, Quat::makeYRotation(30)), true},
      {"s2", "o", at(0.5, 0.75, 0, Quat::makeXRotation(25)), false},
      {"s2-child", "s2", at(0, -0.7, 0, Quat::makeZRotation(60)), true},
      {"s", "o", at(-0.5, 0.75, 0, Quat::makeZRotation(-35) * Quat::makeXRotation(15)), true},
      {"l", "s", at(0, -0.7, 0.1, Quat::makeXRotation(50)), true},
      {"hand", "l", at(0, -0.6, 0, Quat::makeYRotation(-20)), false},
  };
}
