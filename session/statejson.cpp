// State dump (see statejson.h), with nlohmann-json.
#include "app/graph/paths.h"
#include "app/oracle/pathproduct.h"
#include "session/statejson.h"

#include <map>
#include <nlohmann/json.hpp>

#include "app/app.h"

using json = nlohmann::ordered_json;  // keys in the order written: "format" first

namespace {
json toJson(const Cvec3& v) { return json::array({v[0], v[1], v[2]}); }
json toJson(const Quat& q) { return json::array({q[0], q[1], q[2], q[3]}); }
json toJson(const RigTForm& r) { return json{{"t", toJson(r.getTranslation())}, {"q", toJson(r.getRotation())}}; }
json toJson(const Matrix4& m) {
  json a = json::array();
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) a.push_back(m(row, col));
  return a;
}
// Pretty-prints like dump(1), but an array of numbers or strings stays on one line, so that a
// vector, a quaternion or a matrix reads as one row.
void writeCompactLeaves(const json& j, int indent, std::string& out) {
  const auto isLeafArray = [](const json& a) {
    for (const auto& e : a)
      if (e.is_structured()) return false;
    return true;
  };
  const std::string pad(static_cast<size_t>(indent + 1), ' '), closePad(static_cast<size_t>(indent), ' ');
  if (j.is_object() && !j.empty()) {
    out += "{\n";
    size_t i = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++i) {
      out += pad + json(it.key()).dump() + ": ";
      writeCompactLeaves(it.value(), indent + 1, out);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += closePad + "}";
  } else if (j.is_array() && !j.empty() && !isLeafArray(j)) {
    out += "[\n";
    for (size_t i = 0; i < j.size(); ++i) {
      out += pad;
      writeCompactLeaves(j[i], indent + 1, out);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += closePad + "]";
  } else {
    out += j.dump();  // numbers in shortest round-trip form
  }
}

}  // namespace

std::string stateToJson(const App& app) {
  json state;
  state["format"] = 1;
  state["window"] = {{"width", app.windowWidth()}, {"height", app.windowHeight()}};
  state["eye"] = app.eyeNode()->getName();
  state["picked"] = app.pickedNode() ? json(app.pickedNode()->getName()) : json(nullptr);
  state["mode"] = app.worldSkyMode() ? "world-sky" : "sky-sky";  // the sky camera's frame (m)
  state["projection"] = toJson(app.projection());

  json nodes = json::array(), shapes = json::array(), geometries = json::object();
  for (const SgPathVisit& visit : listPaths(app.scene().world)) {
    if (!visit.shape) {
      const auto& node = visit.path.back();
      json entry{{"name", node->getName()},
                 {"parent", visit.path.size() > 1 ? json(visit.path[visit.path.size() - 2]->getName()) : json(nullptr)},
                 {"rbt", toJson(node->getRbt())},
                 {"world", toJson(pathProductRbt(visit.path))}};
      nodes.push_back(entry);
      continue;
    }
    const auto* shape = dynamic_cast<const MyShapeNode*>(visit.shape.get());
    if (!shape) continue;
    const Mesh& mesh = shape->getGeometry()->mesh();
    shapes.push_back(
        {{"parent", visit.path.back()->getName()},
         {"geometry", mesh.name},
         {"color", toJson(shape->getColor())},
         {"world_matrix", toJson(rigTFormToMatrix(pathProductRbt(visit.path)) * shape->getAffineMatrix())}});
    if (!geometries.contains(mesh.name)) {
      json positions = json::array(), triangles = json::array();
      for (const auto& v : mesh.vertices) positions.push_back({v.p[0], v.p[1], v.p[2]});
      for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        triangles.push_back({mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]});
      geometries[mesh.name] = {{"positions", positions}, {"triangles", triangles}};
    }
  }
  state["nodes"] = nodes;
  state["shapes"] = shapes;
  state["geometries"] = geometries;
  std::string text;
  writeCompactLeaves(state, 0, text);
  return text + "\n";
}

SceneState captureState(const App& app) {
  SceneState state;
  state.hasWindow = state.hasEye = state.hasPicked = true;
  state.width = app.windowWidth();
  state.height = app.windowHeight();
  state.eye = app.eyeNode()->getName();
  state.picked = app.pickedNode() ? app.pickedNode()->getName() : "";
  for (const SgPathVisit& visit : listPaths(app.scene().world)) {
    if (visit.shape) continue;
    NodeState node;
    node.name = visit.path.back()->getName();
    node.parent = visit.path.size() > 1 ? visit.path[visit.path.size() - 2]->getName() : "";
    node.hasRbt = node.hasWorld = true;
    node.rbt = visit.path.back()->getRbt();
    node.world = pathProductRbt(visit.path);
    state.nodes.push_back(std::move(node));
  }
  return state;
}
