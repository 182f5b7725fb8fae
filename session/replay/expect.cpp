// Scripts' expectations (see expect.h).
#include "app/graph/paths.h"
#include "session/replay/expect.h"

#include "session/statefile/robotrule.h"

#include <cstdio>
#include <ostream>

#include "app/app.h"
#include "session/compare/imagecompare.h"
#include "session/compare/statecompare.h"
#include "app/files/image.h"
#include "session/statejson.h"

namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

StateTolerance stateTolerance(const ScriptEvent& e) {
  StateTolerance t;
  if (e.translationTolerance) t.translation = *e.translationTolerance;
  if (e.angleTolerance) t.angleDegrees = *e.angleTolerance;
  return t;
}

ImageTolerance imageTolerance(const ScriptEvent& e) {
  ImageTolerance t;
  if (e.maxFraction) t.maxFraction = *e.maxFraction;
  return t;
}

void loadStateFile(const ScriptEvent& e, const App& app, ExpectedFiles& files) {
  if (files.states.count(e.path)) return;
  SceneState state = readStateFile(e.path);
  requireCompleteState(state, e.path);
  compareStates(state, captureState(app), StateTolerance(), e.path, "this run's scene");  // throws if another scene
  files.states.emplace(e.path, std::move(state));
}

void checkNames(const ScriptEvent& e, const App& app) {
  if (e.expect == ExpectKind::Eye && !app.canBeEye(e.name))
    throw std::runtime_error("'" + e.name + "' is not the sky or a robot, so it cannot be the eye");
  if (e.expect == ExpectKind::Picked && !e.name.empty()) {
    const auto node = findNodeByName(app.scene().world, e.name);
    if (!node || !std::dynamic_pointer_cast<SgRbtNode>(node))
      throw std::runtime_error("this scene has no part called '" + e.name + "' that a pick could activate");
  }
}

ExpectationResult checkState(App& app, const ScriptEvent& e, const SceneState& expected) {
  const StateTolerance tolerance = stateTolerance(e);
  ExpectationResult r;
  r.expected = "state " + e.path + " within " + number(tolerance.translation) + " units and " +
               number(tolerance.angleDegrees) + " degrees";
  const StateComparison c = compareStates(expected, captureState(app), tolerance, e.path, "this run");
  r.passed = c.same();
  if (!r.passed) r.seen = stateDifferences(c);
  return r;
}

ExpectationResult checkImage(App& app, const ScriptEvent& e, const Image& expected, const std::string& diffPath,
                             std::ostream& log) {
  const ImageTolerance tolerance = imageTolerance(e);
  ExpectationResult r;
  r.expected = "image " + e.path + " with at most " + number(tolerance.maxFraction * 100) +
               "% of its pixels off by more than " + std::to_string(tolerance.channelThreshold);
  const int width = app.framebufferWidth(), height = app.framebufferHeight();
  if (width < 1 || height < 1 || width != expected.width || height != expected.height) {
    r.passed = false;
    r.seen = "a " + sizeText(width, height) + " frame (the file is " + sizeText(expected.width, expected.height) + ")";
    return r;
  }
  app.display();
  const Image frame = readFramebuffer(width, height);
  const ImageComparison c = compareImages(expected, frame, tolerance);
  r.passed = c.same();
  if (r.passed) return r;
  r.seen = number(c.fraction * 100) + "% (" + std::to_string(c.differing) + " pixels, in x " + std::to_string(c.left) +
           ".." + std::to_string(c.right) + " y " + std::to_string(c.top) + ".." + std::to_string(c.bottom) +
           "; max difference " + std::to_string(c.maxDifference) + "); diff image " + diffPath;
  writePngAtomic(diffPath, diffImage(expected, frame, tolerance.channelThreshold));
  log << "wrote " << diffPath << '\n';
  return r;
}

}  // namespace

ExpectedFiles loadExpectedFiles(const std::vector<ScriptEvent>& events, const App& app) {
  ExpectedFiles files;
  for (const ScriptEvent& e : events) {
    if (e.type != ScriptEventType::Expect) continue;
    try {
      checkNames(e, app);
      if (e.expect == ExpectKind::State) loadStateFile(e, app, files);
      if (e.expect == ExpectKind::Image && !files.images.count(e.path)) files.images.emplace(e.path, readPng(e.path));
    } catch (const std::exception& error) {
      throw ScriptError(e.where() + ": " + expectationText(e) + ": " + error.what());
    }
  }
  return files;
}

ExpectationResult checkExpectation(App& app, const ScriptEvent& e, const ExpectedFiles& files,
                                   const std::string& diffPath, std::ostream& log) {
  ExpectationResult r;
  switch (e.expect) {
    case ExpectKind::Picked: {
      const auto picked = app.pickedNode();
      const std::string seen = picked ? picked->getName() : "none";
      r.expected = "picked " + (e.name.empty() ? std::string("none") : e.name);
      r.passed = (picked ? picked->getName() : "") == e.name;
      r.seen = "picked " + seen;
      return r;
    }
    case ExpectKind::Eye:
      r.expected = "eye " + e.name;
      r.seen = "eye " + app.eyeNode()->getName();
      r.passed = app.eyeNode()->getName() == e.name;
      return r;
    case ExpectKind::Mode:
      r.expected = std::string("mode ") + (e.worldSky ? "world-sky" : "sky-sky");
      r.seen = std::string("mode ") + (app.worldSkyMode() ? "world-sky" : "sky-sky");
      r.passed = app.worldSkyMode() == e.worldSky;
      return r;
    case ExpectKind::State: return checkState(app, e, files.states.at(e.path));
    case ExpectKind::Image: return checkImage(app, e, files.images.at(e.path), diffPath, log);
    case ExpectKind::Robot: {
      const std::vector<std::string> problems =
          robotRuleProblems(parseStateFile(stateToJson(app), "the state"), e.name);
      r.expected = "robot " + e.name + " complete (the handout's parts)";
      r.passed = problems.empty();
      r.seen = r.passed ? r.expected
                        : problems.front() +
                              (problems.size() > 1 ? " (and " + std::to_string(problems.size() - 1) + " more)" : "");
      return r;
    }
  }
  return r;
}
