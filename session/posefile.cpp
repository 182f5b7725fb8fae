// Pose files (see posefile.h): a parsed state file (statefile.h) checked against the app's scene,
// then applied.
#include "app/graph/paths.h"
#include "session/posefile.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <ostream>
#include <utility>
#include <vector>

#include "app/app.h"
#include "app/files/fileio.h"
#include "session/statejson.h"

namespace {

void applyState(App& app, const SceneState& state, const std::string& fileName) {
  RbtAssignment updates;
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
  app.setRbts(updates);
  if (state.hasEye) app.setEye(state.eye);
}

// pose-NNNN.json, with at least one digit: the names SavedPoses::save writes.
bool isSavedPoseName(const std::string& name) {
  const std::string prefix = "pose-", suffix = ".json";
  if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return false;
  return std::all_of(name.begin() + static_cast<long>(prefix.size()), name.end() - static_cast<long>(suffix.size()),
                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
}

// folder/name; "" is the working folder.
std::string inFolder(const std::string& folder, const std::string& name) {
  if (folder.empty()) return name;
  return folder.back() == '/' ? folder + name : folder + "/" + name;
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

std::string SavedPoses::save(const App& app) {
  std::string folder;  // a '%' in the folder's name stays a literal in the pattern
  for (char c : folder_) folder += c == '%' ? std::string("%%") : std::string(1, c);
  lastSaved_ = writeFileNoOverwrite(inFolder(folder, "pose-%04d.json"), stateToJson(app), "pose file");
  return lastSaved_;
}

std::string SavedPoses::latest() const {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!lastSaved_.empty() && fs::is_regular_file(lastSaved_, error)) return lastSaved_;
  std::string best;
  fs::file_time_type bestTime;
  for (const auto& entry : fs::directory_iterator(folder_.empty() ? "." : folder_, error)) {
    const std::string name = entry.path().filename().string();
    if (!isSavedPoseName(name) || !entry.is_regular_file(error)) continue;
    const auto time = entry.last_write_time(error);
    if (error) continue;
    // Newest first; at equal times the higher number (same width: the longer, then the larger name).
    if (best.empty() || time > bestTime ||
        (time == bestTime && (name.size() > best.size() || (name.size() == best.size() && name > best)))) {
      best = name;
      bestTime = time;
    }
  }
  return best.empty() ? best : inFolder(folder_, best);
}

void SavedPoses::run(KeyAction action, App& app, std::ostream& out) {
  if (action == KeyAction::SavePose) {
    const std::string path = save(app);
    out << "pose saved: " << path << '\n';
  } else if (action == KeyAction::LoadPose) {
    const std::string path = latest();
    if (path.empty()) {
      out << "pose: no pose-NNNN.json to load here (" << keyName(keyFor(KeyCommand::SavePose)) << " saves one)\n";
    } else {
      loadPoseFile(app, path);
      out << "pose loaded: " << path << '\n';
    }
  }
  out.flush();
}
