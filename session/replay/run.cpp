// One run of a script with its outputs, for asst4-headless and asst4 --script (see run.h).
#include "session/replay/run.h"

#include <GL/glew.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "app/files/fileio.h"
#include "app/files/image.h"
#include "session/replay/expect.h"
#include "session/replay/replay.h"
#include "session/replay/script.h"
#include "session/posefile.h"
#include "app/platform/platform.h"
#include "session/statejson.h"

namespace fs = std::filesystem;

namespace {

// Bad input found before anything runs: exit 2.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The script's text; "-" is stdin. Throws BadInput naming the path. A stop signal while it is read
// (from stdin, say) is no error: the run then stops before its first event.
std::string readScript(const std::string& path) {
  try {
    return readWholeFile(path, "script", platform::stopRequested);
  } catch (const std::runtime_error& e) {
    if (platform::stopRequested()) return "";
    throw BadInput(e.what());
  }
}

// With an output folder, every output path must stay inside it: relative, with no "..", and not
// one of the names the caller keeps for itself. `what` names the path in the message.
void checkOutputPath(const RunOptions& options, const std::string& path, const std::string& what) {
  if (options.outDir.empty()) return;
  const fs::path p(path);
  if (p.is_absolute())
    throw BadInput(what + ": '" + path + "' is absolute, but with --out-dir outputs are written under it");
  for (const auto& part : p)
    if (part == "..") throw BadInput(what + ": '" + path + "' leaves --out-dir (it has '..')");
  for (const std::string& reserved : options.reservedNames)
    if (p.lexically_normal() == fs::path(reserved))
      throw BadInput(what + ": '" + path + "' is where --batch keeps the script's " + reserved);
}

void checkOutputPaths(const RunOptions& options, const std::vector<ScriptEvent>& events) {
  checkOutputPath(options, options.screenshot, "--screenshot");
  checkOutputPath(options, options.common.stateOut, "--state-out");
  for (const ScriptEvent& e : events)
    if (e.type == ScriptEventType::Screenshot || e.type == ScriptEventType::State)
      checkOutputPath(options, e.path, e.where());
}

// The final outputs' folders exist and take new files (app/files/fileio.h), so that the end of a run is
// not lost. An --out-dir the run is still to make is checked when it is made.
void checkWritableOutputs(const RunOptions& options) {
  if (!options.outDir.empty() && !fs::is_directory(options.outDir)) return;
  const std::pair<const std::string*, const char*> outputs[] = {{&options.screenshot, "--screenshot"},
                                                                {&options.common.stateOut, "--state-out"}};
  for (const auto& [path, what] : outputs) {
    if (path->empty()) continue;
    try {
      checkWritableDestination(outputPath(options.outDir, *path));
    } catch (const std::runtime_error& e) {
      throw BadInput(std::string(what) + ": " + e.what());
    }
  }
}

// Draws `frames` frames, or fewer if a stop signal comes, and reports their mean time on err.
// Throws if there is nothing to draw.
void runFrames(App& app, const ReplaySurface& context, int frames, std::ostream& err) {
  if (app.framebufferWidth() < 1 || app.framebufferHeight() < 1)
    throw std::runtime_error("--frames: the window is " + sizeText(app.windowWidth(), app.windowHeight()) +
                             " (minimised), nothing to draw");
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  int drawn = 0;
  for (; drawn < frames && !platform::stopRequested(); ++drawn) {
    app.display();
    glFinish();  // the frame is done only when the renderer is
  }
  const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
  checkGlErrors("--frames");
  if (drawn == 0) return;
  std::ostringstream report;
  report << "frames: " << drawn << ", mean " << std::fixed << std::setprecision(3) << elapsed.count() / drawn
         << " ms/frame (" << sizeText(app.framebufferWidth(), app.framebufferHeight()) << ", " << context.renderer()
         << ")\n";
  err << report.str();
}

// What a run reads and checks before anything replays.
struct Prepared {
  std::vector<ScriptEvent> events;
  std::unique_ptr<App> app;
  ExpectedFiles expected;
};

// The script, the app with its --pose, the expected files and the output paths. Throws BadInput.
Prepared prepare(const RunOptions& options, std::ostream& out) {
  Prepared p;
  try {
    if (!options.script.empty())
      p.events = parseScript(readScript(options.script), options.script == "-" ? "<stdin>" : options.script);
    checkOutputPaths(options, p.events);
    checkWritableOutputs(options);
    AppOptions appOptions = options.common.app;
    appOptions.screenshotDir = options.outDir;
    p.app = std::make_unique<App>(appOptions, out);
    if (!options.common.pose.empty()) loadPoseFile(*p.app, options.common.pose);
    p.app->clearHistory();  // the loaded pose is where undo stops
    checkSetUpEvents(p.events, *p.app);
    p.expected = loadExpectedFiles(p.events, *p.app);
  } catch (const BadInput&) {
    throw;
  } catch (const ScriptError& e) {
    throw BadInput(e.what());
  } catch (const StateFileError& e) {
    throw BadInput(e.what());
  }
  return p;
}

// "s.txt: 1 of 5 expectations failed, 1 --strict failure", "s.txt: all 5 expectations passed";
// nothing if the script has no expectations and --strict found nothing.
void printTally(const RunOptions& options, const ReplayOutcome& r, std::ostream& err) {
  std::vector<std::string> parts;
  const std::string n = std::to_string(r.expectations);
  if (r.expectations > 0 && r.expectationFailures > 0)
    parts.push_back(std::to_string(r.expectationFailures) + " of " + n + " expectations failed");
  else if (r.expectations > 0)
    parts.push_back(r.expectations == 1 ? "1 expectation passed" : "all " + n + " expectations passed");
  if (r.strictFailures > 0)
    parts.push_back(std::to_string(r.strictFailures) + " --strict failure" + (r.strictFailures == 1 ? "" : "s"));
  if (parts.empty()) return;
  err << (options.script == "-" ? "<stdin>" : options.script) << ": " << parts[0];
  for (size_t i = 1; i < parts.size(); ++i) err << ", " << parts[i];
  err << '\n';
}

// Replays and writes the final outputs; a stop signal ends it before them (outcome.stopped).
// Throws for a runtime error.
ReplayOutcome replayAndWrite(const RunOptions& options, Prepared& p, RunGl& gl, std::ostream& err) {
  if (!options.outDir.empty()) {
    std::error_code error;
    fs::create_directories(options.outDir, error);
    if (error) throw std::runtime_error("cannot make --out-dir '" + options.outDir + "': " + error.message());
  }
  const AppOptions& appOptions = options.common.app;
  ReplaySurface& context = gl.surface(appOptions, options.color);
  p.app->initGL(gl.shaders(appOptions));
  ReplaySettings settings;
  settings.outDir = options.outDir;
  settings.strict = options.strict;
  settings.stop = platform::stopRequested;
  ReplayOutcome outcome = replayScript(*p.app, context, p.events, p.expected, settings, err);
  if (outcome.stopped) return outcome;
  p.app->display();  // the frame the window would show at the end
  checkGlErrors("the final frame");
  if (options.frames > 0) runFrames(*p.app, context, options.frames, err);
  outcome.stopped = platform::stopRequested();
  if (outcome.stopped) return outcome;
  if (!options.screenshot.empty()) {
    const std::string path = outputPath(options.outDir, options.screenshot);
    p.app->saveScreenshot(path);
    err << "wrote " << path << '\n';
  }
  if (!options.common.stateOut.empty()) {
    const std::string path = outputPath(options.outDir, options.common.stateOut);
    writeFileAtomic(path, stateToJson(*p.app));
    err << "wrote " << path << '\n';
  }
  return outcome;
}

// A stop signal came (app/platform/platform.h): --state-out is written as at the end of a run, the final
// screenshot is not. Returns the exit status: 128 + the signal, or 1 if the state cannot be written.
RunResult stopAfterSignal(const RunOptions& options, const App& app, std::ostream& out, std::ostream& err) {
  RunResult result;
  result.status = 128 + platform::stopSignal();
  result.problem = std::string("stopped by ") + platform::stopSignalName(platform::stopSignal());
  out.flush();
  err << options.program << ": " << result.problem << '\n';
  if (options.common.stateOut.empty()) return result;
  const std::string path = outputPath(options.outDir, options.common.stateOut);
  try {
    if (!options.outDir.empty()) fs::create_directories(options.outDir);
    writeFileAtomic(path, stateToJson(app));
  } catch (const std::exception& e) {
    err << options.program << ": " << e.what() << '\n';
    result.status = kExitRuntimeError;
    return result;
  }
  err << "wrote " << path << '\n';
  return result;
}

}  // namespace

RunResult runHeadless(const RunOptions& options, RunGl& gl, std::ostream& out, std::ostream& err) {
  RunResult result;
  const auto error = [&](int status, const std::string& message) {
    out.flush();
    err << options.program << ": " << message << '\n';
    result.status = status;
    result.problem = message;
    return result;
  };
  Prepared prepared;
  try {
    prepared = prepare(options, out);
  } catch (const BadInput& e) {
    return error(kExitBadInput, e.what());
  } catch (const std::exception& e) {
    return error(kExitRuntimeError, e.what());
  }
  if (platform::stopRequested()) return stopAfterSignal(options, *prepared.app, out, err);
  ReplayOutcome outcome;
  try {
    outcome = replayAndWrite(options, prepared, gl, err);
  } catch (const std::exception& e) {
    prepared.app.reset();  // its GL objects go while the context is current
    return error(kExitRuntimeError, e.what());
  }
  if (outcome.stopped) return stopAfterSignal(options, *prepared.app, out, err);
  printTally(options, outcome, err);
  result.failures = static_cast<int>(outcome.failures.size());
  if (!outcome.passed()) {
    result.status = kExitExpectationFailed;
    result.problem = outcome.failures.front();
  }
  // A signal during the last writes: they are whole.
  if (platform::stopRequested()) result.status = 128 + platform::stopSignal();
  return result;
}
