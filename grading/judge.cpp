// Judging outputs (see judge.h): states by node name within tolerances, images by the fraction of
// pixels that differ, getPathAccumRbt results against products the harness computes itself.
#include "grading/judge.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "compare/imagecompare.h"
#include "compare/rbtdifference.h"
#include "files/image.h"
#include "grading/probe_graph.h"

using json = nlohmann::json;

namespace {

bool readJson(const std::string& path, json& out, std::string& problem) {
  std::ifstream file(path);
  if (!file) {
    problem = "no state was written (the run ended before this line)";
    return false;
  }
  try {
    out = json::parse(file);
    return true;
  } catch (const std::exception&) {
    problem = "the state file is not JSON";
    return false;
  }
}

std::string nameOr(const json& state, const char* key, const char* ifNull) {
  if (!state.contains(key)) return std::string("(no \"") + key + "\" in the state)";
  const json& v = state[key];
  return v.is_string() ? v.get<std::string>() : v.is_null() ? ifNull : v.dump();
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << std::fixed << v;
  return s.str();
}

struct Pose {
  Cvec3 t;
  Quat q;
};

// Reads {"t": [x, y, z], "q": [w, x, y, z]}; false for anything else, a zero quaternion included.
bool readRbt(const json& rbt, Pose& pose) {
  if (!rbt.is_object() || !rbt.contains("t") || !rbt.contains("q")) return false;
  const json &t = rbt["t"], &q = rbt["q"];
  if (!t.is_array() || t.size() != 3 || !q.is_array() || q.size() != 4) return false;
  for (int i = 0; i < 3; ++i) {
    if (!t[i].is_number()) return false;
    pose.t[i] = t[i].get<double>();
  }
  for (int i = 0; i < 4; ++i) {
    if (!q[i].is_number()) return false;
    pose.q[i] = q[i].get<double>();
  }
  if (!(dot(pose.q, pose.q) > 0)) return false;
  pose.q = normalize(pose.q);
  return true;
}

RbtDifference difference(const Pose& a, const Pose& b) { return rbtDifference(RigTForm(a.t, a.q), RigTForm(b.t, b.q)); }

std::map<std::string, Pose> nodePoses(const json& state) {
  std::map<std::string, Pose> poses;
  if (!state.contains("nodes") || !state["nodes"].is_array()) return poses;
  for (const json& node : state["nodes"]) {
    Pose pose;
    if (node.is_object() && node.contains("name") && node["name"].is_string() && node.contains("rbt") &&
        readRbt(node["rbt"], pose))
      poses[node["name"].get<std::string>()] = pose;
  }
  return poses;
}

bool judgeState(const Expectation& e, const json& seen, const std::string& reference, Failure& f) {
  json expected;
  std::string problem;
  if (!readJson(reference, expected, problem)) {
    f.expected = "the reference state " + std::filesystem::path(reference).filename().string();
    f.seen = "the reference state is missing: the grader's expected files are incomplete";
    return false;
  }
  const double tt = e.tolerance >= 0 ? e.tolerance : kGradingTranslationTolerance;
  const double at = e.angleTolerance >= 0 ? e.angleTolerance : kGradingAngleTolerance;
  const auto want = nodePoses(expected), got = nodePoses(seen);
  // Nodes the submission lacks are the complete robot's business (Task 4's checks): a state check
  // judges the nodes both have, so that one missing part does not fail every other task's checks.
  std::string differences;
  int count = 0, common = 0;
  for (const auto& [name, pose] : want) {
    const auto found = got.find(name);
    if (found == got.end()) continue;
    ++common;
    const RbtDifference d = difference(pose, found->second);
    if (d.distance <= tt && d.angleDegrees <= at) continue;
    if (++count <= 4)
      differences += (differences.empty() ? "" : "; ") + name + ": off by " + fixed(d.distance, 4) + " and " +
                     fixed(d.angleDegrees, 2) + " deg";
  }
  if (common == 0) {
    f.expected = "the reference's nodes";
    f.seen = "none of them";
    return false;
  }
  if (count == 0) return true;
  f.expected = "every node's RBT as the reference's (within " + fixed(tt, 4) + " and " + fixed(at, 2) + " deg)";
  f.seen = std::to_string(count) + " node(s) differ: " + differences + (count > 4 ? "; ..." : "");
  return false;
}

bool judgeImage(const Expectation& e, const std::string& output, const std::string& reference, Failure& f,
                std::string& failedImage) {
  const double allowed = e.tolerance >= 0 ? e.tolerance : kGradingImageFraction;
  f.expected = "the frame as the reference's, at most " + fixed(100 * allowed, 2) + "% of the pixels different";
  Image seen, want;
  try {
    want = readPng(reference);
  } catch (const std::exception&) {
    f.seen = "the reference frame is missing: the grader's expected files are incomplete";
    return false;
  }
  try {
    seen = readPng(output);
  } catch (const std::exception&) {
    f.seen = "no frame was written (the run ended before this line)";
    return false;
  }
  failedImage = output;
  if (seen.width != want.width || seen.height != want.height) {
    f.seen = "a " + std::to_string(seen.width) + "x" + std::to_string(seen.height) + " frame, not " +
             std::to_string(want.width) + "x" + std::to_string(want.height);
    return false;
  }
  const ImageComparison c = compareImages(want, seen, ImageTolerance{kGradingChannelThreshold, allowed});
  if (c.same()) return true;
  f.seen = fixed(100 * c.fraction, 2) + "% of the pixels differ (" + std::to_string(c.differing) + ")";
  return false;
}

// The harness's own getPathAccumRbt over probeGraph(): walk up from destination to source.
bool expectedAccum(const Expectation& e, RigTForm& result) {
  const auto graph = probeGraph();
  std::map<std::string, ProbeNode> byName;
  for (const auto& n : graph) byName[n.name] = n;
  if (!byName.count(e.source) || !byName.count(e.destination)) return false;
  std::vector<RigTForm> below;  // RBTs from the destination up to (not including) the source
  std::string at = e.destination;
  while (at != e.source) {
    if (at.empty()) return false;  // reached the root: destination is not below source
    below.push_back(byName[at].rbt);
    at = byName[at].parent;
  }
  if (e.offset > static_cast<int>(below.size())) return false;
  result = RigTForm();
  for (size_t i = below.size(); i-- > static_cast<size_t>(e.offset);) result = result * below[i];
  return true;
}

std::string describeRbt(const Cvec3& t, const Quat& q) {
  return "t (" + fixed(t[0], 3) + ", " + fixed(t[1], 3) + ", " + fixed(t[2], 3) + "), q (" + fixed(q[0], 3) + ", " +
         fixed(q[1], 3) + ", " + fixed(q[2], 3) + ", " + fixed(q[3], 3) + ")";
}

}  // namespace

bool judgeScriptExpectation(const Expectation& e, const std::string& output, const std::string& reference,
                            Failure& f, std::string& failedImage) {
  f.line = e.line;
  f.expectation = e.text;
  if (e.kind == CheckExpectKind::Image) return judgeImage(e, output, reference, f, failedImage);
  json seen;
  std::string problem;
  if (!readJson(output, seen, problem)) {
    f.expected = e.kind == CheckExpectKind::State ? "a state to compare" : e.value;
    f.seen = problem;
    return false;
  }
  switch (e.kind) {
    case CheckExpectKind::Picked: f.seen = nameOr(seen, "picked", "none"); break;
    case CheckExpectKind::Eye: f.seen = nameOr(seen, "eye", "(none)"); break;
    case CheckExpectKind::Mode: f.seen = nameOr(seen, "mode", "(none)"); break;
    case CheckExpectKind::State: return judgeState(e, seen, reference, f);
    default: break;
  }
  f.expected = e.value;
  return f.seen == e.value;
}

std::vector<Failure> judgeProbe(const Check& check, const std::vector<std::string>& lines) {
  std::vector<Failure> failures;
  for (size_t i = 0; i < check.expectations.size(); ++i) {
    const Expectation& e = check.expectations[i];
    Failure f;
    f.line = e.line;
    f.expectation = e.text;
    RigTForm want;
    const bool defined = expectedAccum(e, want);
    f.expected = defined ? describeRbt(want.getTranslation(), want.getRotation()) : "an error (no such path)";
    std::istringstream in(i < lines.size() ? lines[i] : "");
    std::string status;
    in >> status;
    if (status == "ok") {
      Pose got;
      for (int k = 0; k < 3; ++k) in >> got.t[k];
      for (int k = 0; k < 4; ++k) in >> got.q[k];
      f.seen = in ? describeRbt(got.t, got.q) : "unreadable output";
      if (in && defined && dot(got.q, got.q) > 0) {
        const RbtDifference d = rbtDifference(want, RigTForm(got.t, normalize(got.q)));
        if (d.distance <= 1e-9 && d.angleDegrees <= 1e-6) continue;
      }
    } else if (status == "error") {
      std::string message;
      std::getline(in, message);
      f.seen = "an error:" + message;
      if (!defined) continue;
    } else {
      f.seen = i < lines.size() ? "unreadable output" : "no answer (the probe ended before this call)";
    }
    failures.push_back(f);
  }
  return failures;
}
