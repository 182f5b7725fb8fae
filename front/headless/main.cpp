// asst4-headless: the same App as the window, on an OSMesa context with no display. Replays an
// event script (script.h, replay.h) and checks its expectations (expect.h), then writes the final
// frame as PNG and the state as JSON (run.h); --batch runs many scripts in one process (batch.h).
#include <CLI/CLI.hpp>

#include <iostream>

#include "front/headless/batch.h"
#include "front/headless/offscreen_run.h"
#include "session/replay/run.h"
#include "session/options.h"
#include "app/platform/platform.h"

namespace {

struct HeadlessOptions {
  RunOptions run;
  std::vector<std::string> batch;  // --batch SCRIPT...
  std::string color = "rgba8";     // --color, into run.color
};

void addRunOptions(CLI::App& cli, HeadlessOptions& options) {
  RunOptions& run = options.run;
  requirePngName(cli.add_option("--screenshot", run.screenshot, "write the final frame as PNG")->type_name("FILE.png"));
  cli.add_option("--crowd", run.common.app.robots, "N robots robot1..robotN on a grid instead of two")
      ->type_name("N")
      ->check(CLI::Range(1, 5000));
  cli.add_option("--out-dir", run.outDir,
                 "write every output (--screenshot, --state-out, the script's screenshot and state, s) under DIR, "
                 "made if missing")
      ->type_name("DIR");
  cli.add_option("--color", options.color,
                 "the framebuffer's colour bits: rgba8 (8 per channel, the default) or rgb565 (5/6/5, as on some "
                 "displays: colour picking must round the channels it reads back)")
      ->type_name("rgba8|rgb565")
      ->check(CLI::IsMember({"rgba8", "rgb565"}));
  cli.add_flag("--strict", run.strict,
               "fail a click or drag that starts outside the window, and a pick that activates nothing without an "
               "'expect picked' after it");
  CLI::Option* script =
      cli.add_option("--script", run.script,
                     "events to replay, one per line (key p, click left X Y, drag left X0 Y0 X1 Y1 [STEPS], expect "
                     "picked NAME, ...); - = stdin")
          ->type_name("FILE");
  CLI::Option* frames =
      cli.add_option("--frames", run.frames, "draw N frames at the end and report the mean frame time on stderr")
          ->type_name("N")
          ->check(CLI::Range(1, 1000000));
  cli.add_option("--batch", options.batch,
                 "run each script with a fresh app on one GL context, into --out-dir/NAME/ (NAME: the file name "
                 "without extension), and print one summary line per script")
      ->type_name("SCRIPT...")
      ->expected(1, -1)
      ->excludes(script)
      ->excludes(frames);
}

}  // namespace

// Exit status (run.h): 0 done; 2 a bad command line, script, pose or expected file (then nothing
// is replayed or written); 1 a runtime error (GL, shaders, a file that cannot be written), at the
// first one; 3 an expectation or a --strict check failed; 128 + N after signal N (SIGINT, SIGTERM,
// SIGHUP), with --state-out written. A batch's status: batch.h.
int main(int argc, char** argv) {
  HeadlessOptions options;
  CLI::App cli{
      "Robots and Part Picking, headless: replays an event script offscreen with OSMesa (no display "
      "needed), checks its expectations, writes the final frame as PNG and the scene's state as JSON."};
  addCommonOptions(cli, options.run.common);
  addRunOptions(cli, options);
  if (const int status = parseCommandLine(cli, argc, argv, "asst4-headless"); status >= 0) return status;
  options.run.color = options.color == "rgb565" ? ColorFormat::RGB565 : ColorFormat::RGBA8;
  platform::catchStopSignals(/*restartCalls=*/false);  // so that a blocking read of the script from stdin returns
  if (!options.batch.empty() && options.run.outDir.empty()) {
    std::cerr << "asst4-headless: --batch needs --out-dir DIR: each script writes into DIR/NAME/\n\n" << cli.help();
    return kExitBadInput;
  }

  if (!options.batch.empty()) {
    BatchOptions batch;
    batch.each = options.run;
    batch.scripts = options.batch;
    batch.outDir = options.run.outDir;
    return runBatch(batch, std::cout, std::cerr);
  }
  OffscreenRunGl gl;
  return runHeadless(options.run, gl, std::cout, std::cerr).status;
}
