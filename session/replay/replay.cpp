// Replaying a script on the App (see replay.h): events, set-up events, expectations and --strict's checks.
#include "session/replay/replay.h"

#include <cmath>
#include <memory>
#include <ostream>
#include <stdexcept>

#include "app/app.h"
#include "app/files/fileio.h"
#include "app/files/image.h"
#include "app/graph/paths.h"
#include "session/replay/partpixel.h"
#include "session/shell.h"
#include "session/statejson.h"

namespace {

MouseButton toMouseButton(ScriptButton b) {
  switch (b) {
    case ScriptButton::Middle: return MouseButton::Middle;
    case ScriptButton::Right: return MouseButton::Right;
    case ScriptButton::Left: break;
  }
  return MouseButton::Left;
}

// The node a turn or shift moves: a transform node with an RBT of its own, or null.
std::shared_ptr<SgRbtNode> movableNode(const App& app, const std::string& name) {
  return std::dynamic_pointer_cast<SgRbtNode>(findNodeByName(app.scene().world, name));
}

// turn: RBT * R_axis(degrees), about the node's own origin and axis; shift: T(x, y, z) * RBT, in
// its parent's frame. One undoable step, as a loaded pose.
void applySetUpMotion(App& app, const ScriptEvent& e) {
  const std::shared_ptr<SgRbtNode> node = movableNode(app, e.name);
  if (!node) throw std::runtime_error("this scene has no node called '" + e.name + "' with an RBT");
  RigTForm rbt = node->getRbt();
  if (e.type == ScriptEventType::Turn) {
    const Quat turn = e.axis == 0   ? Quat::makeXRotation(e.degrees)
                      : e.axis == 1 ? Quat::makeYRotation(e.degrees)
                                    : Quat::makeZRotation(e.degrees);
    rbt = rbt * RigTForm(turn);
  } else {
    rbt = RigTForm(Cvec3(e.shift[0], e.shift[1], e.shift[2])) * rbt;
  }
  app.setRbts({{node, rbt}});
}

// One replay: the events in order, the failures found so far, and the pick --strict waits to see
// an `expect picked` for.
class Replayer {
public:
  Replayer(App& app, ReplaySurface& context, const ExpectedFiles& expected, const ReplaySettings& settings,
           std::ostream& log)
      : app_(app),
        context_(context),
        expected_(expected),
        settings_(settings),
        log_(log),
        shell_(app.messages(), log, Shell::Failures::Throw, settings.outDir) {
    shell_.attach(app);
  }

  // Replays one event; false if it quits (Esc).
  bool replay(const ScriptEvent& e);
  // After the last event replayed: the expectations that Esc (at quitAt) kept from being reached,
  // and a pick that activated nothing with no `expect picked` after it.
  void finish(const std::vector<ScriptEvent>& events, size_t replayed, const ScriptEvent* quitAt);

  ReplayOutcome outcome;

private:
  void fail(const ScriptEvent& e, const std::string& what, bool strict);
  void press(const ScriptEvent& e, ScriptButton b, int x, int y);
  void release(ScriptButton b, int x, int y);
  void expect(const ScriptEvent& e);
  void resolvePendingPick();

  App& app_;
  ReplaySurface& context_;
  const ExpectedFiles& expected_;
  const ReplaySettings& settings_;
  std::ostream& log_;
  // The events as the window's shell takes them (session/shell.h): the buttons down, so that `move`
  // is a drag's motion while one is and a passive one while none is; Ctrl-S and Ctrl-O, pose files
  // under the output folder. An event that throws stops the replay there.
  Shell shell_;
  const ScriptEvent* pickedNothing_ = nullptr;  // --strict: the last pick, if it activated nothing
};

void Replayer::fail(const ScriptEvent& e, const std::string& what, bool strict) {
  const std::string message = e.where() + ": failed: " + (strict ? "(--strict) " : "") + what;
  log_ << message << '\n';
  outcome.failures.push_back(message);
  (strict ? outcome.strictFailures : outcome.expectationFailures) += 1;
}

void Replayer::press(const ScriptEvent& e, ScriptButton b, int x, int y) {
  if (settings_.strict && (x < 0 || y < 0 || x >= app_.windowWidth() || y >= app_.windowHeight())) {
    const char* what = e.type == ScriptEventType::Click || e.type == ScriptEventType::ClickPart ? "click"
                       : e.type == ScriptEventType::Drag                                        ? "drag"
                                                                                                : "press";
    fail(e,
         std::string(what) + " at (" + std::to_string(x) + ", " + std::to_string(y) + ") starts outside the " +
             sizeText(app_.windowWidth(), app_.windowHeight()) + " window",
         true);
  }
  const bool picking = b == ScriptButton::Left && app_.pickingMode();
  shell_.mouse(toMouseButton(b), true, x, y);
  if (!picking || app_.pickingMode()) return;  // no pick happened
  resolvePendingPick();
  if (settings_.strict && !app_.pickedNode()) pickedNothing_ = &e;
}

void Replayer::release(ScriptButton b, int x, int y) { shell_.mouse(toMouseButton(b), false, x, y); }

void Replayer::resolvePendingPick() {
  if (!pickedNothing_) return;
  fail(*pickedNothing_, "the pick activated nothing, and no 'expect picked' line follows it", true);
  pickedNothing_ = nullptr;
}

void Replayer::expect(const ScriptEvent& e) {
  ++outcome.expectations;
  if (e.expect == ExpectKind::Picked) pickedNothing_ = nullptr;  // the line says what the pick should do
  const std::string diffPath = outputPath(settings_.outDir, "expect-" + std::to_string(e.line) + "-diff.png");
  const ExpectationResult r = checkExpectation(app_, e, expected_, diffPath, log_);
  if (!r.passed) fail(e, "expected " + r.expected + ", saw " + r.seen, false);
}

bool Replayer::replay(const ScriptEvent& e) {
  switch (e.type) {
    case ScriptEventType::Key:
      if (!shell_.key(e.key)) return false;  // Esc: the window closes before the key is released
      shell_.keyUp(e.key);
      return true;
    case ScriptEventType::KeyDown: return shell_.key(e.key);
    case ScriptEventType::KeyUp: shell_.keyUp(e.key); return true;
    case ScriptEventType::Click:
      press(e, e.button, e.x, e.y);
      release(e.button, e.x, e.y);
      return true;
    case ScriptEventType::ClickPart: {
      const PartPixel p = partWindowPixel(app_, e.name);  // a part that cannot be clicked throws
      press(e, e.button, p.x, p.y);
      release(e.button, p.x, p.y);
      return true;
    }
    case ScriptEventType::Drag: {
      press(e, e.button, e.x, e.y);
      const double dx = static_cast<double>(e.x1) - e.x, dy = static_cast<double>(e.y1) - e.y;
      for (int i = 1; i <= e.steps; ++i) {
        const double t = static_cast<double>(i) / e.steps;
        shell_.motion(static_cast<int>(std::lround(e.x + dx * t)), static_cast<int>(std::lround(e.y + dy * t)));
      }
      release(e.button, e.x1, e.y1);
      return true;
    }
    case ScriptEventType::Down: press(e, e.button, e.x, e.y); return true;
    case ScriptEventType::Up: release(e.button, e.x, e.y); return true;
    case ScriptEventType::Move: shell_.move(e.x, e.y); return true;
    case ScriptEventType::Resize:
      context_.resize(e.width, e.height);
      shell_.reshape(e.width, e.height);
      return true;
    case ScriptEventType::Screenshot: {
      const std::string path = outputPath(settings_.outDir, e.path);
      app_.saveScreenshot(path);
      log_ << "wrote " << path << '\n';
      return true;
    }
    case ScriptEventType::State: {
      const std::string path = outputPath(settings_.outDir, e.path);
      writeFileAtomic(path, stateToJson(app_));
      log_ << "wrote " << path << '\n';
      return true;
    }
    case ScriptEventType::Expect: expect(e); return true;
    case ScriptEventType::SetEye: app_.setEye(e.name); return true;
    case ScriptEventType::SetMode: app_.setWorldSkyMode(e.worldSky); return true;
    case ScriptEventType::Turn:
    case ScriptEventType::Shift: applySetUpMotion(app_, e); return true;
  }
  return true;
}

void Replayer::finish(const std::vector<ScriptEvent>& events, size_t replayed, const ScriptEvent* quitAt) {
  for (size_t i = replayed; i < events.size(); ++i) {
    if (events[i].type != ScriptEventType::Expect) continue;
    ++outcome.expectations;
    fail(events[i], expectationText(events[i]) + " was not reached: Esc at " + quitAt->where() + " closed the window",
         false);
  }
  resolvePendingPick();
  outcome.replayed = replayed;
}

}  // namespace

void checkSetUpEvents(const std::vector<ScriptEvent>& events, const App& app) {
  for (const ScriptEvent& e : events) {
    const bool eye = e.type == ScriptEventType::SetEye;
    const bool moves = e.type == ScriptEventType::Turn || e.type == ScriptEventType::Shift;
    if (eye && !app.canBeEye(e.name))
      throw ScriptError(e.where() + ": set-eye " + e.name + ": '" + e.name +
                        "' is not the sky or a robot, so it cannot be the eye");
    if (moves && !movableNode(app, e.name))
      throw ScriptError(e.where() + ": " + (e.type == ScriptEventType::Turn ? "turn " : "shift ") + e.name +
                        ": this scene has no node called '" + e.name + "' with an RBT to " +
                        (e.type == ScriptEventType::Turn ? "turn" : "shift"));
  }
}

std::string outputPath(const std::string& outDir, const std::string& path) {
  if (outDir.empty()) return path;
  return outDir.back() == '/' ? outDir + path : outDir + "/" + path;
}

ReplayOutcome replayScript(App& app, ReplaySurface& context, const std::vector<ScriptEvent>& events,
                           const ExpectedFiles& expected, const ReplaySettings& settings, std::ostream& log) {
  Replayer replayer(app, context, expected, settings, log);
  for (size_t i = 0; i < events.size(); ++i) {
    if (settings.stop && settings.stop()) {
      replayer.outcome.replayed = i;  // a signal: the caller ends the run
      replayer.outcome.stopped = true;
      return replayer.outcome;
    }
    const ScriptEvent& e = events[i];
    bool goOn = true;
    try {
      goOn = replayer.replay(e);
    } catch (const std::exception& error) {
      throw ReplayError(e.where() + ": " + error.what());
    }
    if (!goOn) {
      const size_t rest = events.size() - i - 1;
      log << e.where() << ": Esc closes the window";
      if (rest > 0)
        log << "; " << rest << (rest == 1 ? " event after it is" : " events after it are") << " not replayed";
      log << '\n';
      replayer.finish(events, i + 1, &e);
      return replayer.outcome;
    }
  }
  replayer.finish(events, events.size(), nullptr);
  return replayer.outcome;
}

size_t runScript(App& app, ReplaySurface& context, const std::vector<ScriptEvent>& events, std::ostream& log) {
  checkSetUpEvents(events, app);
  const ExpectedFiles expected = loadExpectedFiles(events, app);
  return replayScript(app, context, events, expected, ReplaySettings(), log).replayed;
}
