// State files read back (see statefile.h), with nlohmann-json.
#include "session/statefile/statefile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <tuple>
#include <utility>

#include "app/files/fileio.h"

using json = nlohmann::json;

namespace {

// The n finite numbers of j[key], or a StateFileError saying where.
std::vector<double> numbers(const json& j, const char* key, size_t n, const std::string& where) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_array() || j[key].size() != n)
    throw StateFileError(where + ": \"" + key + "\" must be an array of " + std::to_string(n) + " numbers");
  std::vector<double> values;
  for (const auto& v : j[key]) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw StateFileError(where + ": \"" + key + "\" has a value that is not a finite number");
    values.push_back(v.get<double>());
  }
  return values;
}

// {"t": [x, y, z], "q": [w, x, y, z]} with q normalised.
RigTForm rigTForm(const json& j, const std::string& where) {
  const auto t = numbers(j, "t", 3, where);
  const auto q = numbers(j, "q", 4, where);
  const Quat rotation(q[0], q[1], q[2], q[3]);
  if (!(norm(rotation) > 1e-12)) throw StateFileError(where + ": \"q\" is zero, not a rotation");
  // Scaled by its largest component before normalising: |q| of a finite q can overflow (q =
  // (1e200, 0, 0, 0) is the identity, but its norm is infinite and q / |q| would be zero).
  const double largest = std::max({std::abs(q[0]), std::abs(q[1]), std::abs(q[2]), std::abs(q[3])});
  // A quaternion of unit length to rounding (every one the app writes) is kept as written, so a
  // saved pose loads back bit for bit and an undo after a load is exact.
  const bool unit = std::abs(dot(rotation, rotation) - 1) <= 8 * std::numeric_limits<double>::epsilon();
  return RigTForm(Cvec3(t[0], t[1], t[2]), unit ? rotation : normalize(rotation * (1.0 / largest)));
}

NodeState node(const json& entry, const std::string& where) {
  if (!entry.is_object() || !entry.contains("name") || !entry["name"].is_string())
    throw StateFileError(where + ": needs a \"name\" string");
  NodeState n;
  n.name = entry["name"].get<std::string>();
  const std::string named = where + " ('" + n.name + "')";
  if (entry.contains("parent")) {
    const json& parent = entry["parent"];
    if (!parent.is_null() && !parent.is_string()) throw StateFileError(named + ": \"parent\" must be a name or null");
    if (parent.is_string()) n.parent = parent.get<std::string>();
  }
  if ((n.hasRbt = entry.contains("rbt"))) n.rbt = rigTForm(entry["rbt"], named + ".rbt");
  if ((n.hasWorld = entry.contains("world"))) n.world = rigTForm(entry["world"], named + ".world");
  return n;
}

void readTopLevel(const json& state, const std::string& fileName, SceneState& s) {
  if ((s.hasEye = state.contains("eye"))) {
    if (!state["eye"].is_string()) throw StateFileError(fileName + ": \"eye\" must be a node name");
    s.eye = state["eye"].get<std::string>();
  }
  if ((s.hasPicked = state.contains("picked"))) {
    const json& picked = state["picked"];
    if (!picked.is_null() && !picked.is_string())
      throw StateFileError(fileName + ": \"picked\" must be a name or null");
    if (picked.is_string()) s.picked = picked.get<std::string>();
  }
  if ((s.hasMode = state.contains("mode"))) {
    const json& mode = state["mode"];
    if (!mode.is_string() || (mode != "world-sky" && mode != "sky-sky"))
      throw StateFileError(fileName + ": \"mode\" must be \"world-sky\" or \"sky-sky\"");
    s.mode = mode.get<std::string>();
  }
  if ((s.hasWindow = state.contains("window"))) {
    const json& w = state["window"];
    const auto size = [&](const char* key) {
      if (!w.is_object() || !w.contains(key) || !w[key].is_number_integer() || w[key].get<long long>() < 0 ||
          w[key].get<long long>() > 1000000)
        throw StateFileError(fileName + ": \"window\" needs \"width\" and \"height\", whole numbers 0..1000000");
      return static_cast<int>(w[key].get<long long>());
    };
    s.width = size("width");
    s.height = size("height");
  }
}

// The box around the vertices of geometry `name` ("geometries" in the state), in its own frame.
std::pair<Cvec3, Cvec3> geometryBounds(const json& state, const std::string& name, const std::string& where) {
  const std::string at = where + ": geometry '" + name + "'";
  if (!state.contains("geometries") || !state["geometries"].is_object() || !state["geometries"].contains(name))
    throw StateFileError(at + " is not in \"geometries\"");
  const json& geometry = state["geometries"][name];
  if (!geometry.is_object() || !geometry.contains("positions") || !geometry["positions"].is_array() ||
      geometry["positions"].empty())
    throw StateFileError(at + " has no \"positions\"");
  Cvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const json& p : geometry["positions"]) {
    if (!p.is_array() || p.size() != 3) throw StateFileError(at + ": a position is not 3 numbers");
    for (size_t a = 0; a < 3; ++a) {
      if (!p[a].is_number() || !std::isfinite(p[a].get<double>()))
        throw StateFileError(at + ": a position is not 3 finite numbers");
      lo[static_cast<int>(a)] = std::min(lo[static_cast<int>(a)], p[a].get<double>());
      hi[static_cast<int>(a)] = std::max(hi[static_cast<int>(a)], p[a].get<double>());
    }
  }
  return {lo, hi};
}

}  // namespace

SceneState parseStateFile(const std::string& text, const std::string& fileName) {
  const json state = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (state.is_discarded())
    throw StateFileError(fileName + ": not valid JSON (expected a state file written by --state-out)");
  if (!state.is_object() || !state.contains("format") || state["format"] != 1)
    throw StateFileError(fileName + ": expected \"format\": 1 (a state file written by --state-out)");
  if (!state.contains("nodes") || !state["nodes"].is_array()) throw StateFileError(fileName + ": no \"nodes\" array");
  SceneState s;
  readTopLevel(state, fileName, s);
  for (size_t i = 0; i < state["nodes"].size(); ++i)
    s.nodes.push_back(node(state["nodes"][i], fileName + ": nodes[" + std::to_string(i) + "]"));
  if (state.contains("shapes")) {
    if (!state["shapes"].is_array()) throw StateFileError(fileName + ": \"shapes\" is not an array");
    std::map<std::string, std::pair<Cvec3, Cvec3>> bounds;  // of each geometry read so far
    for (size_t i = 0; i < state["shapes"].size(); ++i) {
      const json& shape = state["shapes"][i];
      const std::string where = fileName + ": shapes[" + std::to_string(i) + "]";
      if (!shape.is_object() || !shape.contains("parent") || !shape["parent"].is_string())
        throw StateFileError(where + ": no \"parent\" name");
      const json& m = shape.contains("world_matrix") ? shape["world_matrix"] : json();
      if (!m.is_array() || m.size() != 16) throw StateFileError(where + ": \"world_matrix\" must be 16 numbers");
      double v[16];
      for (size_t k = 0; k < 16; ++k) {
        if (!m[k].is_number() || !std::isfinite(m[k].get<double>()))
          throw StateFileError(where + ": \"world_matrix\" must be 16 finite numbers");
        v[k] = m[k].get<double>();
      }
      ShapeState out;
      out.parent = shape["parent"].get<std::string>();
      out.center = Cvec3(v[3], v[7], v[11]);
      for (int a = 0; a < 3; ++a) out.axes[a] = Cvec3(v[a], v[4 + a], v[8 + a]);
      if (shape.contains("geometry")) {
        if (!shape["geometry"].is_string()) throw StateFileError(where + ": \"geometry\" must be a name");
        const std::string name = shape["geometry"].get<std::string>();
        if (!bounds.count(name)) bounds[name] = geometryBounds(state, name, where);
        std::tie(out.lo, out.hi) = bounds[name];
      }
      s.shapes.push_back(out);
    }
  }
  return s;
}

SceneState readStateFile(const std::string& path) {
  std::string text;
  try {
    text = readWholeFile(path, "state file");
  } catch (const std::runtime_error& e) {
    throw StateFileError(e.what());
  }
  return parseStateFile(text, path);
}

void requireCompleteState(const SceneState& state, const std::string& fileName) {
  const std::string written = " (every state file written by --state-out has it)";
  if (!state.hasWindow) throw StateFileError(fileName + ": no \"window\"" + written);
  if (!state.hasEye) throw StateFileError(fileName + ": no \"eye\"" + written);
  if (!state.hasPicked) throw StateFileError(fileName + ": no \"picked\"" + written);
  if (state.nodes.empty()) throw StateFileError(fileName + ": \"nodes\" is empty" + written);
  for (size_t i = 0; i < state.nodes.size(); ++i) {
    const NodeState& n = state.nodes[i];
    if (!n.hasRbt || !n.hasWorld)
      throw StateFileError(fileName + ": nodes[" + std::to_string(i) + "] ('" + n.name +
                           "'): needs an \"rbt\" and a \"world\"" + written);
  }
}
