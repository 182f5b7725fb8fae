// Pose files (see posefile.h): a parsed state file (statefile.h) checked against the app's scene,
// then applied.
#include "session/posefile.h"

#include <memory>
#include <utility>
#include <vector>

#include "app.h"
#include "files/image.h"

namespace {

void applyState(App& app, const SceneState& state, const std::string& fileName) {
  std::vector<std::pair<std::shared_ptr<SgRbtNode>, RigTForm>> updates;
  for (size_t i = 0; i < state.nodes.size(); ++i) {
    const NodeState& entry = state.nodes[i];
    const std::string where = fileName + ": nodes[" + std::to_string(i) + "]";
    const auto node = findNodeByName(app.scene().world, entry.name);
    if (!node) throw PoseError(where + ": this scene has no node called '" + entry.name + "'");
    const auto rbtNode = std::dynamic_pointer_cast<SgRbtNode>(node);
    if (!rbtNode) continue;  // the world: its RBT is the identity by definition
    if (!entry.hasRbt) throw PoseError(where + " ('" + entry.name + "'): needs an \"rbt\"");
    updates.emplace_back(rbtNode, entry.rbt);
  }
  if (state.hasEye && !app.canBeEye(state.eye))
    throw PoseError(fileName + ": \"eye\" '" + state.eye + "' is not the sky or a robot");
  for (const auto& [node, rbt] : updates) node->setRbt(rbt);
  if (state.hasEye) app.setEye(state.eye);
}

}  // namespace

void applyPose(App& app, const std::string& text, const std::string& fileName) {
  applyState(app, parseStateFile(text, fileName), fileName);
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
