// One run of asst4-headless from its options to its exit status: read and check the script, the
// pose and the expected files, replay, write the final frame and state. The single-script mode
// and each script of a batch (batch.h) go through runHeadless, so a script's outputs are the same
// either way. Relies on a RunGl for the surface and the shader programs: OSMesa's in asst4-headless
// (offscreen_run.h), the window's in asst4 --script; this file needs no OSMesa.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "app/app.h"
#include "session/replay/exitstatus.h"
#include "session/replay/surface.h"
#include "session/options.h"

struct RunOptions {
  CommonOptions common;                    // the app's options (size, shaders, pick, crowd), --state-out, --pose
  std::string script;                      // "" none, "-" stdin
  std::string screenshot;                  // the final frame, as PNG
  std::string outDir;                      // every file the run writes goes under it ("" = as named); made if missing
  bool strict = false;                     // --strict (replay.h)
  ColorFormat color = ColorFormat::RGBA8;  // --color: the framebuffer's bits per channel (8/8/8 or 5/6/5)
  int frames = 0;                          // benchmark frames to draw at the end
  std::vector<std::string> reservedNames;  // output names the run may not write under outDir (the batch's logs)
  std::string program = "asst4-headless";  // the prefix of error messages
};

// The GL a run draws with: the surface, current, sized options.width x options.height and with the
// colour format asked for (throws if it cannot be made), and the app's shader programs for options' variant and folder (throws
// ShaderError). Implementations may keep both for the next run, as a batch does.
class RunGl {
public:
  virtual ReplaySurface& surface(const AppOptions& options, ColorFormat color) = 0;
  virtual std::shared_ptr<const AppShaders> shaders(const AppOptions& options) = 0;

protected:
  ~RunGl() = default;
};

struct RunResult {
  int status = kExitOk;
  std::string problem;  // the first failure ("s.txt:4: failed: ...") or the error; "" when passed
  int failures = 0;     // failed expectations and --strict checks
};

// Runs the script of options. What the App prints (what the window would print) goes to out; the
// runner's notes ("wrote x.png"), failed expectations, the expectations' tally and errors (with
// the prefix "asst4-headless: ") go to err. Nothing is replayed or written when the script, the
// pose, an expected file or an output path is bad (status 2).
RunResult runHeadless(const RunOptions& options, RunGl& gl, std::ostream& out, std::ostream& err);
