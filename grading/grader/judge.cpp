// Judging outputs (see judge.h): states (read by session/statefile/statefile.h) by node name within
// tolerances, images by the fraction of pixels that differ, getPathAccumRbt results against
// products the harness computes itself.
#include "grading/grader/judge.h"

#include "session/statefile/robotrule.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "session/compare/imagecompare.h"
#include "session/compare/rbtdifference.h"
#include "app/files/fileio.h"
#include "app/files/image.h"
#include "grading/probe/probe_graph.h"
#include "session/statefile/statefile.h"

namespace {

// The state file at path, parsed (session/statefile/statefile.h); false and `problem` if there is none or it
// is not a state file.
bool readState(const std::string& path, SceneState& state, std::string& problem) {
  std::string text;
  try {
    text = readWholeFile(path, "state file");
  } catch (const std::runtime_error&) {
    problem = "no state was written (the run ended before this line)";
    return false;
  }
  try {
    state = parseStateFile(text, std::filesystem::path(path).filename().string());
    return true;
  } catch (const StateFileError& e) {
    problem = std::string("the state written is not a state file: ") + e.what();
    return false;
  }
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << std::fixed << v;
  return s.str();
}

std::map<std::string, RigTForm> nodeRbts(const SceneState& state) {
  std::map<std::string, RigTForm> rbts;
  for (const NodeState& node : state.nodes)
    if (node.hasRbt) rbts[node.name] = node.rbt;
  return rbts;
}

bool judgeState(const Expectation& e, const SceneState& seen, const std::string& reference, Failure& f) {
  SceneState expected;
  std::string problem;
  if (!readState(reference, expected, problem)) {
    f.expected = "the reference state " + std::filesystem::path(reference).filename().string();
    f.seen = "the reference state is missing: the grader's expected files are incomplete";
    return false;
  }
  const double tt = e.tolerance >= 0 ? e.tolerance : kGradingTranslationTolerance;
  const double at = e.angleTolerance >= 0 ? e.angleTolerance : kGradingAngleTolerance;
  const auto got = nodeRbts(seen);
  // Nodes the submission lacks are the complete robot's business (Task 4's checks): a state check
  // judges the nodes both have, so that one missing part does not fail every other task's checks.
  int common = 0;
  for (const NodeState& node : expected.nodes) {
    const auto found = got.find(node.name);
    if (!node.hasRbt || found == got.end()) continue;
    ++common;
    const RbtDifference d = rbtDifference(node.rbt, found->second);
    if (d.distance > tt || d.angleDegrees > at) f.nodesOff.push_back({node.name, d.distance, d.angleDegrees});
  }
  if (common == 0) {
    f.expected = "the reference's nodes";
    f.seen = "none of them";
    return false;
  }
  if (f.nodesOff.empty()) return true;
  f.expected =
      "every node's RBT as the reference's (within " + fixed(tt, 4) + " world units and " + fixed(at, 2) + " degrees)";
  std::string list;
  for (size_t i = 0; i < f.nodesOff.size() && i < 4; ++i)
    list += (i ? "; " : "") + f.nodesOff[i].name + " is " + fixed(f.nodesOff[i].units, 4) + " world units and " +
            fixed(f.nodesOff[i].degrees, 2) + " degrees off";
  f.seen = std::to_string(f.nodesOff.size()) + " node(s) differ: " + list + (f.nodesOff.size() > 4 ? "; ..." : "");
  return false;
}

bool judgeImage(const Expectation& e, const std::string& output, const std::string& reference, Failure& f) {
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
  if (seen.width != want.width || seen.height != want.height) {
    f.seen = "a " + std::to_string(seen.width) + "x" + std::to_string(seen.height) + " frame, not " +
             std::to_string(want.width) + "x" + std::to_string(want.height);
    return false;
  }
  const ImageComparison c = compareImages(want, seen, ImageTolerance{kGradingChannelThreshold, allowed});
  f.fraction = c.fraction;
  if (c.same()) return true;
  f.seen = fixed(100 * c.fraction, 2) + "% of the pixels differ (" + std::to_string(c.differing) + ", in x " +
           std::to_string(c.left) + ".." + std::to_string(c.right) + " y " + std::to_string(c.top) + ".." +
           std::to_string(c.bottom) + ")";
  f.comparison = comparisonStrip(want, seen, kGradingChannelThreshold);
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

bool judgeScriptExpectation(const Expectation& e, const std::string& output, const std::string& reference, Failure& f) {
  f.line = e.line;
  f.expectation = e.text;
  if (e.kind == CheckExpectKind::Image) return judgeImage(e, output, reference, f);
  SceneState seen;
  std::string problem;
  if (!readState(output, seen, problem)) {
    f.expected = e.kind == CheckExpectKind::State ? "a state to compare" : e.value;
    f.seen = problem;
    return false;
  }
  const auto named = [](bool has, const std::string& name, const char* ifEmpty, const char* key) {
    return !has ? std::string("(no \"") + key + "\" in the state)" : name.empty() ? std::string(ifEmpty) : name;
  };
  switch (e.kind) {
    case CheckExpectKind::Picked: f.seen = named(seen.hasPicked, seen.picked, "none", "picked"); break;
    case CheckExpectKind::Eye: f.seen = named(seen.hasEye, seen.eye, "(none)", "eye"); break;
    case CheckExpectKind::Mode: f.seen = named(seen.hasMode, seen.mode, "(none)", "mode"); break;
    case CheckExpectKind::State: return judgeState(e, seen, reference, f);
    case CheckExpectKind::Robot: {
      // The handout's rule on the submission's own scene, not the reference's robot.
      const std::vector<std::string> problems = robotRuleProblems(seen, e.value);
      f.expected = e.value + " complete: a head, left and right upper and lower arms and legs, each a joint of its own";
      if (problems.empty()) return true;
      f.seen = problems.front();
      for (size_t i = 1; i < problems.size() && i < 4; ++i) f.seen += "; " + problems[i];
      if (problems.size() > 4) f.seen += "; and " + std::to_string(problems.size() - 4) + " more";
      return false;
    }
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
      Cvec3 t;
      Quat q;
      for (int k = 0; k < 3; ++k) in >> t[k];
      for (int k = 0; k < 4; ++k) in >> q[k];
      f.seen = in ? describeRbt(t, q) : "unreadable output";
      if (in && defined && dot(q, q) > 0) {
        const RbtDifference d = rbtDifference(want, RigTForm(t, normalize(q)));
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
