// asst4-headless: the same App as the window, on an OSMesa context with no display. Replays an
// event script (script.h, replay.h), then writes the final frame as PNG and the state as JSON.
#include <GL/glew.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "app.h"
#include "files/image.h"
#include "headless/offscreen.h"
#include "session/options.h"
#include "headless/replay.h"
#include "headless/script.h"
#include "session/statejson.h"

namespace {

struct HeadlessOptions {
  CommonOptions common;
  std::string script;      // "" none, "-" stdin
  std::string screenshot;  // the final frame
  int frames = 0;          // benchmark frames to draw at the end
};

// Draws `frames` frames and reports their mean time on stderr. Throws if there is nothing to draw.
void runFrames(App& app, const OffscreenContext& context, int frames) {
  if (app.framebufferWidth() < 1 || app.framebufferHeight() < 1)
    throw std::runtime_error("--frames: the window is " + std::to_string(app.windowWidth()) + "x" +
                             std::to_string(app.windowHeight()) + " (minimised), nothing to draw");
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) {
    app.display();
    glFinish();  // the frame is done only when the renderer is
  }
  const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
  checkGlErrors("--frames");
  std::ostringstream report;
  report << "frames: " << frames << ", mean " << std::fixed << std::setprecision(3) << elapsed.count() / frames
         << " ms/frame (" << app.framebufferWidth() << "x" << app.framebufferHeight() << ", " << context.renderer()
         << ")\n";
  std::cerr << report.str();
}

// The options of asst4-headless: the window's, and what to replay and write.
void addHeadlessOptions(CLI::App& cli, HeadlessOptions& options) {
  addCommonOptions(cli, options.common);
  cli.add_option("--script", options.script,
                 "events to replay, one per line (key p, click left X Y, drag left X0 Y0 X1 Y1 [STEPS], ...); - = stdin")
      ->type_name("FILE");
  cli.add_option("--screenshot", options.screenshot, "write the final frame as PNG")->type_name("FILE.png");
  cli.add_option("--crowd", options.common.app.robots, "N robots robot1..robotN on a grid instead of two")
      ->type_name("N")
      ->check(CLI::Range(1, 5000));
  cli.add_option("--frames", options.frames, "draw N frames at the end and report the mean frame time on stderr")
      ->type_name("N")
      ->check(CLI::Range(1, 1000000));
}

// The script, read and checked completely before anything runs. Returns 0, or 2 after reporting.
int readEvents(const std::string& script, std::vector<ScriptEvent>& events) {
  if (script.empty()) return 0;
  try {
    events = parseScript(readWholeFile(script, "script"), script == "-" ? "<stdin>" : script);
  } catch (const std::exception& e) {
    std::cerr << "asst4-headless: " << e.what() << '\n';
    return 2;
  }
  return 0;
}

// Replays the events, draws the final frame (the one the window would show at the end) and writes
// what was asked for. Throws at the first error.
void replayAndWrite(App& app, OffscreenContext& context, const std::vector<ScriptEvent>& events,
                    const HeadlessOptions& options) {
  runScript(app, context, events, std::cerr);
  app.display();
  checkGlErrors("the final frame");
  if (options.frames > 0) runFrames(app, context, options.frames);
  if (!options.screenshot.empty()) {
    app.saveScreenshot(options.screenshot);
    std::cerr << "wrote " << options.screenshot << '\n';
  }
  if (!options.common.stateOut.empty()) {
    writeFileAtomic(options.common.stateOut, stateToJson(app));
    std::cerr << "wrote " << options.common.stateOut << '\n';
  }
}

}  // namespace

// Exit status: 0 done; 2 a bad command line, script or --pose file (then nothing is replayed or
// written); 1 a runtime error (GL, shaders, a file that cannot be written), at the first one.
int main(int argc, char** argv) {
  HeadlessOptions options;
  CLI::App cli{"Robots and Part Picking, headless: replays an event script offscreen with OSMesa (no display "
               "needed), writes the final frame as PNG and the scene's state as JSON."};
  addHeadlessOptions(cli, options);
  if (const int status = parseCommandLine(cli, argc, argv, "asst4-headless"); status >= 0) return status;
  std::vector<ScriptEvent> events;
  if (const int status = readEvents(options.script, events); status != 0) return status;
  std::unique_ptr<OffscreenContext> context;  // declared first, so that it outlives the app's GL objects
  std::unique_ptr<App> app;
  if (const int status = createApp(options.common, std::cout, "asst4-headless", app); status != 0) return status;
  try {
    const AppOptions& appOptions = options.common.app;
    context = std::make_unique<OffscreenContext>(
        appOptions.width, appOptions.height,
        appOptions.shaders == ShaderVariant::Gl3 ? GlProfile::Core : GlProfile::Compatibility);
    app->initGL();
    replayAndWrite(*app, *context, events, options);
  } catch (const std::exception& e) {
    std::cout.flush();
    std::cerr << "asst4-headless: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
