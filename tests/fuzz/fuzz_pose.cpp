// libFuzzer target for pose files (posefile.h), the one JSON file the programs read (--pose): any
// bytes either apply or throw PoseError. A rejected file changes nothing; an accepted one leaves
// every RBT finite with a unit rotation, and the state written afterwards reads back to the same
// pose. A broken contract aborts, which the fuzzer reports as a crash. No GL is needed.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "app/graph/paths.h"
#include "app/app.h"
#include "session/posefile.h"
#include "session/statejson.h"

namespace {

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz_pose: contract broken: %s\n", what.c_str());
  std::abort();
}

struct Pose {
  std::vector<std::string> names;
  std::vector<RigTForm> rbts;
  std::string eye;
};

Pose poseOf(const App& app) {
  Pose pose;
  for (const auto& visit : listPaths(app.scene().world)) {
    if (visit.shape) continue;
    pose.names.push_back(visit.path.back()->getName());
    pose.rbts.push_back(visit.path.back()->getRbt());
  }
  pose.eye = app.eyeNode()->getName();
  return pose;
}

bool exactlyEqual(const RigTForm& a, const RigTForm& b) {
  return a.getTranslation() == b.getTranslation() && a.getRotation() == b.getRotation();
}

// |a - b| within tolerance, componentwise; q and -q are the same rotation.
bool nearlyEqual(const RigTForm& a, const RigTForm& b, double tolerance) {
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(a.getTranslation()[i] - b.getTranslation()[i]) <= tolerance)) return false;
  return std::abs(std::abs(dot(a.getRotation(), b.getRotation())) - 1) <= tolerance;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::ostringstream out;
  const AppOptions options;
  App app(options, out);
  const Pose before = poseOf(app);
  try {
    applyPose(app, text, "fuzz.json");
  } catch (const PoseError& error) {
    if (std::string(error.what()).rfind("fuzz.json", 0) != 0)
      broken(std::string("message names no file: ") + error.what());
    const Pose after = poseOf(app);
    if (after.eye != before.eye) broken("a rejected pose changed the eye");
    for (size_t i = 0; i < before.rbts.size(); ++i)
      if (!exactlyEqual(before.rbts[i], after.rbts[i])) broken("a rejected pose changed " + before.names[i]);
    return 0;
  }
  const Pose applied = poseOf(app);
  for (size_t i = 0; i < applied.rbts.size(); ++i) {
    const RigTForm& r = applied.rbts[i];
    if (!isFinite(r)) broken("accepted a pose that makes " + applied.names[i] + " non-finite");
    if (!(std::abs(norm(r.getRotation()) - 1) <= 1e-9))
      broken("accepted a pose with a non-unit rotation at " + applied.names[i]);
  }
  // What --state-out writes now must restore the same pose on a fresh app.
  App fresh(options, out);
  try {
    applyPose(fresh, stateToJson(app), "state.json");
  } catch (const PoseError& error) {
    broken(std::string("the state of an accepted pose does not read back: ") + error.what());
  }
  const Pose restored = poseOf(fresh);
  if (restored.eye != applied.eye) broken("the eye did not round-trip");
  for (size_t i = 0; i < applied.rbts.size(); ++i)
    if (!nearlyEqual(applied.rbts[i], restored.rbts[i], 1e-15 * (1 + norm(applied.rbts[i].getTranslation()))))
      broken(applied.names[i] + " did not round-trip");
  return 0;
}
