// Soak test: a long run of random events (keys, the teaching views, undo, redo, reset and the pose
// keys, picks at random pixels, passive mouse motion, drags with every button combination, resizes
// down to 1x1 and 0x0, screenshots, state files) replayed through the headless runner (replay.h)
// on one App and one OSMesa context, with the scene's invariants checked after every event:
// everything finite, every rotation unit, every accumulated frame orthonormal, the undo history
// within its bound, undo then redo giving back the pose exactly, and memory flat after a warm-up. Frames are drawn every
// --frame-every events (picks always use the real ID pass). Usage: asst4-soak [--events N]
// [--seed S] [--frame-every N] [--home-every N] [--shaders gl2|gl3] (or ASST4_SOAK_EVENTS /
// ASST4_SOAK_SEED), parsed with CLI11; exit 0 clean, 1 a broken invariant, 2 bad usage.
#include <GL/glew.h>
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/graph/paths.h"
#include "app/oracle/pathproduct.h"
#include "app/app.h"
#include "front/headless/offscreen.h"
#include "session/options.h"
#include "session/posefile.h"
#include "session/replay/replay.h"
#include "session/replay/script.h"
#include "session/statejson.h"
#include "support/memory_probe.h"
#include "support/window_pixel.h"

namespace fs = std::filesystem;

namespace {

constexpr double kUnitTolerance = 1e-9;
constexpr double kGrowthLimitMb = 20.0;  // generous: a real leak over 10^6 events is far larger

struct Settings {
  long events = 10000;
  long long seed = 20240607;
  long frameEvery = 50;
  long homeEvery = 100;  // events between reloads of the starting pose
  ShaderVariant shaders = ShaderVariant::Gl3;
};

struct SoakFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Figures {
  long keys = 0, picks = 0, pickHits = 0, drags = 0, partDrags = 0, resizes = 0, screenshots = 0, states = 0,
       frames = 0;
  long minimisedScreenshots = 0;
  long undos = 0, redos = 0, resets = 0, poseFiles = 0, roundTrips = 0;
  double worstUnit = 0, worstOrthonormal = 0;
};

// ---------------------------------------------------------------- random events

class EventMaker {
public:
  EventMaker(unsigned long long seed, Figures& figures) : rng_(seed), figures_(figures) {}

  // The next few script events (a drag is several) for the app as it is now.
  std::vector<ScriptEvent> next(const App& app) {
    std::vector<ScriptEvent> out;
    const int width = app.windowWidth(), height = app.windowHeight();
    const int kind = uniform(0, 99);
    if (kind < 25) {
      key(out);
    } else if (kind < 30) {
      hover(out, width, height);
    } else if (kind < 45) {
      pick(out, app);
    } else if (kind < 90) {
      drag(out, width, height);
      if (app.pickedNode()) ++figures_.partDrags;
    } else if (kind < 98) {
      resize(out);
    } else {
      single(out, ScriptEventType::State).path = "soak-state.json";
      ++figures_.states;
    }
    return out;
  }

private:
  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }

  ScriptEvent& single(std::vector<ScriptEvent>& out, ScriptEventType type) {
    out.emplace_back();
    out.back().type = type;
    out.back().file = "soak";
    out.back().line = ++line_;
    return out.back();
  }

  // A pixel: mostly inside the window, sometimes just outside it, rarely very far away.
  int coordinate(int size) {
    if (chance(0.005)) return uniform(-kMaxScriptCoordinate, kMaxScriptCoordinate);
    const int margin = size / 5 + 2;
    return uniform(-margin, size + margin);
  }

  // The window's keys: app/keys.h's table's bound keys less Esc (it would quit), space held and
  // released, and keys the window ignores. Undo and redo come twice as often as the others.
  static std::vector<unsigned char> soakKeys() {
    std::vector<unsigned char> keys = {'x', 'q', '1', keyFor(KeyCommand::Undo), keyFor(KeyCommand::Redo)};
    for (const KeyBinding& binding : kKeyBindings)
      if (binding.command != KeyCommand::None && binding.command != KeyCommand::Quit) keys.push_back(binding.code);
    return keys;
  }

  void key(std::vector<ScriptEvent>& out) {
    static const std::vector<unsigned char> kKeys = soakKeys();
    const unsigned char k = kKeys[uniform(0, static_cast<int>(kKeys.size()) - 1)];
    const KeyCommand command = keyCommand(k);
    // Screenshots and pose files are slow and fill the folder: fewer of them.
    if ((command == KeyCommand::Screenshot || command == KeyCommand::SavePose) && !chance(0.05)) return key(out);
    if (command == KeyCommand::MiddleButton) {
      single(out, chance(0.5) ? ScriptEventType::KeyDown : ScriptEventType::KeyUp).key = k;
    } else {
      single(out, ScriptEventType::Key).key = k;
    }
    if (command == KeyCommand::Undo && chance(0.25))
      single(out, ScriptEventType::Key).key = keyFor(KeyCommand::Redo);  // a round trip
    figures_.screenshots += command == KeyCommand::Screenshot;
    figures_.undos += command == KeyCommand::Undo;
    figures_.redos += command == KeyCommand::Redo;
    figures_.resets += command == KeyCommand::Reset;
    figures_.poseFiles += command == KeyCommand::SavePose || command == KeyCommand::LoadPose;
    ++figures_.keys;
  }

  // The mouse moving with no button down (the ID view's title follows it).
  void hover(std::vector<ScriptEvent>& out, int width, int height) {
    ScriptEvent& move = single(out, ScriptEventType::Move);
    move.x = coordinate(width);
    move.y = coordinate(height);
  }

  // p and a left click: at a random pixel, or (half of the time) near where a random part's
  // centre is drawn, so that parts get picked and then dragged as often as the eye.
  void pick(std::vector<ScriptEvent>& out, const App& app) {
    single(out, ScriptEventType::Key).key = 'p';
    ScriptEvent& click = single(out, ScriptEventType::Click);
    click.button = ScriptButton::Left;
    click.x = coordinate(app.windowWidth());
    click.y = coordinate(app.windowHeight());
    if (chance(0.5)) {
      std::vector<Cvec3> centres;
      for (const auto& visit : listPaths(app.scene().world))
        if (visit.shape)
          centres.push_back(
              Cvec3(rigTFormToMatrix(pathProductRbt(visit.path)) * visit.shape->getAffineMatrix() * Cvec4(0, 0, 0, 1)));
      try {
        const Pixel p =
            windowPixelOf(app, centres[static_cast<size_t>(uniform(0, static_cast<int>(centres.size()) - 1))]);
        click.x = std::clamp(p.x + uniform(-3, 3), -kMaxScriptCoordinate, kMaxScriptCoordinate);
        click.y = std::clamp(p.y + uniform(-3, 3), -kMaxScriptCoordinate, kMaxScriptCoordinate);
      } catch (const std::runtime_error&) {
        // behind the eye or minimised: the random pixel stays
      }
    }
    ++figures_.picks;
  }

  // Presses 1-3 buttons (every combination, space sometimes held), moves 1-20 steps of random
  // length, releases in a random order.
  void drag(std::vector<ScriptEvent>& out, int width, int height) {
    std::vector<ScriptButton> buttons;
    const int combination = uniform(1, 7);  // bit 0 left, 1 middle, 2 right
    for (int b = 0; b < 3; ++b)
      if (combination & (1 << b)) buttons.push_back(static_cast<ScriptButton>(b));
    std::shuffle(buttons.begin(), buttons.end(), rng_);
    const bool space = chance(0.15);
    if (space) single(out, ScriptEventType::KeyDown).key = ' ';
    int x = coordinate(width), y = coordinate(height);
    for (ScriptButton b : buttons) {
      ScriptEvent& down = single(out, ScriptEventType::Down);
      down.button = b;
      down.x = x;
      down.y = y;
    }
    const int steps = uniform(1, 20);
    const int reach = chance(0.02) ? 4 * std::max(width, height) + 10 : std::max(width, height) / 30 + 2;
    for (int i = 0; i < steps; ++i) {
      x = std::clamp(x + uniform(-reach, reach), -kMaxScriptCoordinate, kMaxScriptCoordinate);
      y = std::clamp(y + uniform(-reach, reach), -kMaxScriptCoordinate, kMaxScriptCoordinate);
      ScriptEvent& move = single(out, ScriptEventType::Move);
      move.x = x;
      move.y = y;
    }
    std::shuffle(buttons.begin(), buttons.end(), rng_);
    for (ScriptButton b : buttons) {
      ScriptEvent& up = single(out, ScriptEventType::Up);
      up.button = b;
      up.x = x;
      up.y = y;
    }
    if (space) single(out, ScriptEventType::KeyUp).key = ' ';
    ++figures_.drags;
  }

  void resize(std::vector<ScriptEvent>& out) {
    ScriptEvent& e = single(out, ScriptEventType::Resize);
    switch (uniform(0, 7)) {
      case 0:
        e.width = 0;
        e.height = 0;
        break;  // minimised
      case 1:
        e.width = 1;
        e.height = 1;
        break;
      case 2:
        e.width = uniform(0, 2);
        e.height = uniform(0, 400);
        break;  // slivers
      case 3:
        e.width = uniform(0, 400);
        e.height = uniform(0, 2);
        break;
      default:
        e.width = uniform(100, 400);
        e.height = uniform(100, 400);
        break;
    }
    ++figures_.resizes;
  }

  std::mt19937_64 rng_;
  Figures& figures_;
  int line_ = 0;
};

// ---------------------------------------------------------------- invariants

void require(bool ok, const std::string& what) {
  if (!ok) throw SoakFailure(what);
}

bool finite(const Cvec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

// The rotation of a frame: |q| = 1 and its matrix R has R^T R = I and det R = +1.
void checkFrame(const RigTForm& frame, const std::string& name, Figures& figures) {
  require(isFinite(frame), name + ": not finite");
  const double unit = std::abs(norm(frame.getRotation()) - 1);
  figures.worstUnit = std::max(figures.worstUnit, unit);
  require(unit <= kUnitTolerance, name + ": |q| - 1 = " + std::to_string(unit));
  const Matrix4 r = rigTFormToMatrix(frame);
  double worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double d = 0;
      for (int k = 0; k < 3; ++k) d += r(k, i) * r(k, j);
      worst = std::max(worst, std::abs(d - (i == j ? 1.0 : 0.0)));
    }
  const double det = r(0, 0) * (r(1, 1) * r(2, 2) - r(1, 2) * r(2, 1)) -
                     r(0, 1) * (r(1, 0) * r(2, 2) - r(1, 2) * r(2, 0)) +
                     r(0, 2) * (r(1, 0) * r(2, 1) - r(1, 1) * r(2, 0));
  worst = std::max(worst, std::abs(det - 1));
  figures.worstOrthonormal = std::max(figures.worstOrthonormal, worst);
  require(worst <= kUnitTolerance, name + ": frame not orthonormal (error " + std::to_string(worst) + ")");
}

void checkApp(const App& app, Figures& figures) {
  for (const auto& visit : listPaths(app.scene().world)) {
    if (visit.shape) continue;
    const auto& node = visit.path.back();
    checkFrame(node->getRbt(), node->getName() + " RBT", figures);
    checkFrame(pathProductRbt(visit.path), node->getName() + " world frame", figures);
  }
  checkFrame(app.eyeRbt(), "eye", figures);
  const Matrix4 p = app.projection();
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) require(std::isfinite(p(row, col)), "projection not finite");
  require(std::isfinite(app.fovY()) && app.fovY() > 0 && app.fovY() < 180, "fovY out of range");
  require(app.pickedPath().empty() == (app.pickedNode() == nullptr), "picked path and node disagree");
  require(finite(app.manipulatedNode()->getRbt().getTranslation()), "manipulated node not finite");
  require(!app.title().empty(), "no title");
  require(app.history().undoCount() <= PoseHistory::kMaxSteps, "the history holds more than its bound");
}

// Every number in the state JSON is finite: nlohmann writes NaN and infinity as null, so the only
// nulls allowed are "picked" when nothing is picked and the world's "parent".
void checkJson(const nlohmann::json& j, const std::string& where) {
  if (j.is_null())
    require(where == "/picked" || where == "/nodes/0/parent", "null (a NaN or infinity) in the state at " + where);
  if (j.is_number_float()) require(std::isfinite(j.get<double>()), "non-finite number at " + where);
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) checkJson(it.value(), where + "/" + it.key());
  if (j.is_array())
    for (size_t i = 0; i < j.size(); ++i) checkJson(j[i], where + "/" + std::to_string(i));
}

// ---------------------------------------------------------------- the run

void addSettings(CLI::App& cli, Settings& s) {
  constexpr long kMost = std::numeric_limits<long>::max();
  cli.add_option("--events", s.events, "events to replay")
      ->envname("ASST4_SOAK_EVENTS")
      ->check(CLI::Range(0L, kMost))
      ->capture_default_str();
  cli.add_option("--seed", s.seed, "seed of the random events")
      ->envname("ASST4_SOAK_SEED")
      ->check(CLI::Range(0LL, std::numeric_limits<long long>::max()))
      ->capture_default_str();
  cli.add_option("--frame-every", s.frameEvery, "draw a frame every N events")
      ->check(CLI::Range(1L, kMost))
      ->capture_default_str();
  cli.add_option("--home-every", s.homeEvery, "reload the starting pose every N events")
      ->check(CLI::Range(1L, kMost))
      ->capture_default_str();
  cli.add_option_function<std::string>(
         "--shaders",
         [&s](const std::string& name) { s.shaders = name == "gl2" ? ShaderVariant::Gl2 : ShaderVariant::Gl3; },
         "GLSL 1.20 on a compatibility context, or GLSL 1.50 on a 3.2 core one (default)")
      ->check(CLI::IsMember({"gl2", "gl3"}).description(""))
      ->type_name("gl2|gl3");
}

// Replays one generated event (a drag is several script events, replayed together so that the
// replayer knows which buttons are down); a screenshot of a minimised window is the one failure
// that is expected.
void replay(App& app, OffscreenContext& context, const std::vector<ScriptEvent>& events, std::ostream& log,
            Figures& figures) {
  try {
    runScript(app, context, events, log);
  } catch (const ReplayError& error) {
    const bool minimised = app.framebufferWidth() < 1 || app.framebufferHeight() < 1;
    const bool screenshot = events.size() == 1 && events[0].type == ScriptEventType::Key && events[0].key == 's';
    if (!(minimised && screenshot && std::string(error.what()).find("nothing to save") != std::string::npos))
      throw SoakFailure(std::string("replay failed: ") + error.what());
    ++figures.minimisedScreenshots;
  }
}

// What one run measured, for the summary.
struct RunResult {
  long done = 0;  // events replayed
  double warmRss = 0, endRss = 0;
};

// One App and one context through settings.events random events, checking the invariants after
// each. Throws SoakFailure (or any error of the app) at the first broken one; `result` holds how
// far it got.
// Replays one generated event; Ctrl-Z then Ctrl-Y (with a step to undo) must give back exactly the
// pose before them.
void replayChecked(App& app, OffscreenContext& context, const std::vector<ScriptEvent>& events, std::ostream& log,
                   Figures& figures) {
  const bool roundTrip = events.size() == 2 && events[0].key == keyFor(KeyCommand::Undo) &&
                         events[1].key == keyFor(KeyCommand::Redo) && app.history().undoCount() > 0;
  const std::string before = roundTrip ? stateToJson(app) : "";
  replay(app, context, events, log, figures);
  if (!roundTrip) return;
  require(stateToJson(app) == before, "undo then redo did not give back the pose");
  ++figures.roundTrips;
}

// The files keys write in the working folder: s's screenshot, and Ctrl-S's poses (a few are kept
// for Ctrl-O, not thousands).
void removeWrittenFiles() {
  if (fs::exists("screenshot-0000.png")) fs::remove("screenshot-0000.png");
  if (fs::exists("pose-0004.json"))
    for (int n = 0; n <= 4; ++n) fs::remove("pose-000" + std::to_string(n) + ".json");
}

void runEvents(const Settings& settings, Figures& figures, RunResult& result) {
  AppOptions options;
  options.width = options.height = 256;
  options.shaders = settings.shaders;
  OffscreenContext context(options.width, options.height,
                           settings.shaders == ShaderVariant::Gl3 ? GlProfile::Core : GlProfile::Compatibility);
  std::ostringstream out;  // what the App prints; emptied after every event
  App app(options, out);
  app.initGL();
  EventMaker maker(static_cast<unsigned long long>(settings.seed), figures);
  const std::string startingPose = stateToJson(app);
  const long warmUp = std::max(1L, settings.events / 5);
  checkApp(app, figures);
  for (; result.done < settings.events; ++result.done) {
    const long done = result.done;
    const std::vector<ScriptEvent> events = maker.next(app);
    replayChecked(app, context, events, out, figures);
    if (events.back().type == ScriptEventType::Click && out.str().find("picked: robot") != std::string::npos)
      ++figures.pickHits;
    out.str("");
    checkApp(app, figures);
    removeWrittenFiles();
    if (done % settings.frameEvery == 0) {
      app.display();
      glFlush();  // what the window's swap does; without it OSMesa queues the frames' commands
      checkGlErrors("soak frame");
      ++figures.frames;
    }
    if (done % 5000 == 0) checkJson(nlohmann::json::parse(stateToJson(app)), "");
    // Random translations drift the robots and the eye out of sight: every so often the user
    // loads the starting pose again (--pose), so that picks keep finding parts.
    if (done % settings.homeEvery == 0) applyPose(app, startingPose, "start.json");
    if (done + 1 == warmUp) result.warmRss = residentMb();
  }
  checkJson(nlohmann::json::parse(stateToJson(app)), "");
  result.endRss = residentMb();
  if (kResidentMemoryIsMeaningful)
    require(result.endRss - result.warmRss < kGrowthLimitMb,
            "memory grew by " + std::to_string(result.endRss - result.warmRss) + " MB after warm-up");
}

void printSummary(const RunResult& r, const Figures& figures, double seconds, bool clean) {
  std::printf(
      "soak: %ld events in %.1f s: %ld keys (%ld screenshots, %ld of a minimised window refused), "
      "%ld picks (%ld hit a robot), %ld drags (%ld of a picked part), %ld resizes, %ld state files, %ld frames\n",
      r.done, seconds, figures.keys, figures.screenshots, figures.minimisedScreenshots, figures.picks, figures.pickHits,
      figures.drags, figures.partDrags, figures.resizes, figures.states, figures.frames);
  std::printf("soak: %ld undos (%ld undo-redo round trips exact), %ld redos, %ld resets, %ld pose saves and loads\n",
              figures.undos, figures.roundTrips, figures.redos, figures.resets, figures.poseFiles);
  std::printf("soak: worst | |q| - 1 | = %.3g, worst orthonormality error = %.3g (limit %g)\n", figures.worstUnit,
              figures.worstOrthonormal, kUnitTolerance);
  std::printf("soak: resident memory %.1f MB after warm-up, %.1f MB at the end (growth %+.2f MB, limit %.0f%s)\n",
              r.warmRss, r.endRss, r.endRss - r.warmRss, kGrowthLimitMb,
              kResidentMemoryIsMeaningful ? "" : "; not checked under AddressSanitizer");
  std::printf("soak: %s\n", clean ? "clean" : "FAILED");
}

int soak(const Settings& settings) {
  std::cout << "soak: " << settings.events << " events, seed " << settings.seed << " (rerun: --seed " << settings.seed
            << " --events " << settings.events << "), a frame every " << settings.frameEvery << " events, "
            << shaderSuffix(settings.shaders) << std::endl;
  // The 's' key writes screenshot-NNNN.png into the working directory: work in a fresh one.
  const fs::path home = fs::current_path();
  std::string pattern = (fs::temp_directory_path() / "asst4-soak-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  const fs::path work = pattern;
  fs::current_path(work);

  Figures figures;
  RunResult result;
  int status = 0;
  const auto start = std::chrono::steady_clock::now();
  try {
    runEvents(settings, figures, result);
  } catch (const std::exception& e) {
    std::cout << "soak: FAILED at event " << result.done << " (seed " << settings.seed << "): " << e.what()
              << std::endl;
    status = 1;
  }
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  fs::current_path(home);
  std::error_code ignored;
  fs::remove_all(work, ignored);
  printSummary(result, figures, elapsed.count(), status == 0);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  Settings settings;
  CLI::App cli{"asst4-soak: random events through the headless runner, with the scene's invariants checked"};
  addSettings(cli, settings);
  if (const int status = parseCommandLine(cli, argc, argv, "asst4-soak"); status >= 0) return status;
  return soak(settings);
}
