// Pose files (see posefile.h), read with nlohmann-json.
#include "session/posefile.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "app.h"
#include "files/image.h"

using json = nlohmann::json;

namespace {

// The n finite numbers of j[key], or a PoseError saying where.
std::vector<double> numbers(const json& j, const char* key, size_t n, const std::string& where) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_array() || j[key].size() != n)
    throw PoseError(where + ": \"" + key + "\" must be an array of " + std::to_string(n) + " numbers");
  std::vector<double> values;
  for (const auto& v : j[key]) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw PoseError(where + ": \"" + key + "\" has a value that is not a finite number");
    values.push_back(v.get<double>());
  }
  return values;
}

}  // namespace

void applyPose(App& app, const std::string& text, const std::string& fileName) {
  const json pose = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (pose.is_discarded()) throw PoseError(fileName + ": not valid JSON (expected a state file written by --state-out)");
  if (!pose.is_object() || !pose.contains("format") || pose["format"] != 1)
    throw PoseError(fileName + ": expected \"format\": 1 (a state file written by --state-out)");
  if (!pose.contains("nodes") || !pose["nodes"].is_array()) throw PoseError(fileName + ": no \"nodes\" array");

  std::vector<std::pair<std::shared_ptr<SgRbtNode>, RigTForm>> updates;
  for (size_t i = 0; i < pose["nodes"].size(); ++i) {
    const json& entry = pose["nodes"][i];
    const std::string where = fileName + ": nodes[" + std::to_string(i) + "]";
    if (!entry.is_object() || !entry.contains("name") || !entry["name"].is_string())
      throw PoseError(where + ": needs a \"name\" string");
    const std::string name = entry["name"].get<std::string>();
    const auto node = findNodeByName(app.scene().world, name);
    if (!node) throw PoseError(where + ": this scene has no node called '" + name + "'");
    const auto rbtNode = std::dynamic_pointer_cast<SgRbtNode>(node);
    if (!rbtNode) continue;  // the world: its RBT is the identity by definition
    if (!entry.contains("rbt")) throw PoseError(where + " ('" + name + "'): needs an \"rbt\"");
    const auto t = numbers(entry["rbt"], "t", 3, where + " ('" + name + "').rbt");
    const auto q = numbers(entry["rbt"], "q", 4, where + " ('" + name + "').rbt");
    const Quat rotation(q[0], q[1], q[2], q[3]);
    if (!(norm(rotation) > 1e-12)) throw PoseError(where + " ('" + name + "').rbt: \"q\" is zero, not a rotation");
    // Scaled by its largest component before normalising: |q| of a finite q can overflow (q =
    // (1e200, 0, 0, 0) is the identity, but its norm is infinite and q / |q| would be zero).
    const double largest = std::max({std::abs(q[0]), std::abs(q[1]), std::abs(q[2]), std::abs(q[3])});
    updates.emplace_back(rbtNode, RigTForm(Cvec3(t[0], t[1], t[2]), normalize(rotation * (1.0 / largest))));
  }
  std::string eye;
  if (pose.contains("eye")) {
    if (!pose["eye"].is_string()) throw PoseError(fileName + ": \"eye\" must be a node name");
    eye = pose["eye"].get<std::string>();
    if (!app.canBeEye(eye)) throw PoseError(fileName + ": \"eye\" '" + eye + "' is not the sky or a robot");
  }
  for (const auto& [node, rbt] : updates) node->setRbt(rbt);
  if (!eye.empty()) app.setEye(eye);
}

void loadPoseFile(App& app, const std::string& path) {
  std::string text;
  try {
    text = readWholeFile(path, "pose file");
  } catch (const std::runtime_error& e) {
    throw PoseError(e.what());
  }
  applyPose(app, text, path);
}
