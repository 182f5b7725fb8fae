// The pose of a scene as the tests compare it: every transform node's RBT, in the scene graph's
// depth-first order. Needs no GL context.
#pragma once

#include <vector>

#include "app/graph/paths.h"
#include "app/app.h"

inline std::vector<RigTForm> allRbts(const App& app) {
  std::vector<RigTForm> rbts;
  for (const auto& visit : listPaths(app.scene().world))
    if (!visit.shape) rbts.push_back(visit.path.back()->getRbt());
  return rbts;
}

// The same numbers exactly (not "close"): undo and a view switched on and off change no bit.
inline bool identicalRbts(const std::vector<RigTForm>& a, const std::vector<RigTForm>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!(a[i].getTranslation() == b[i].getTranslation()) || !(a[i].getRotation() == b[i].getRotation())) return false;
  return true;
}
