// Replays a parsed event script (script.h) on the App, as the GLUT window would deliver the same
// events, on a ReplaySurface (surface.h): the headless runner's OSMesa buffer or the window itself.
// Needs no OSMesa. Used by asst4-headless, the window program's --script and the tests.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "session/replay/expect.h"
#include "session/replay/script.h"
#include "session/replay/surface.h"

class App;

// A failure while replaying (an unwritable file, a GL error...): "FILE:LINE: what went wrong".
struct ReplayError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Replays events in order on app, whose GL state lives in context:
//  - key K: app.keyboard(K) then app.keyboardUp(K); keydown / keyup: one of the two; the pose keys
//    (Ctrl-S, Ctrl-O) save and load pose-NNNN.json, as in the window (under the output folder);
//  - click: press and release at (X, Y); click-part: the same at partWindowPixel (partpixel.h),
//    a ReplayError if the part cannot be clicked; drag: press at the start, `steps` motions along the
//    straight line (rounded to whole pixels, the last one at the end), release at the end;
//  - down / up: app.mouse; move: app.motion while a button is down, app.passiveMotion while
//    none is (as GLUT's motion and passive motion callbacks);
//  - resize: context.resize(W, H) (at least 1x1) and app.reshape(W, H);
//  - screenshot: app.saveScreenshot(FILE); state: the state JSON, written atomically;
//  - expect: checkExpectation (expect.h), with the expected files loaded by loadExpectedFiles;
//  - the set-up events, on the scene graph and the App's state directly, through none of the tasks'
//    code: set-eye: app.setEye; set-mode: app.setWorldSkyMode; turn: the node's RBT times
//    R_axis(DEGREES) on the right; shift: T(X, Y, Z) times its RBT on the left; each turn or shift is
//    one undoable step (app.setRbts, as a loaded pose), and it ends a drag in progress as one does.
// Frames are drawn only where a screenshot or an expect image needs one. What the App prints goes
// to the App's own stream; the replayer's notes (files written, Esc) go to log. Esc (KeyAction::Quit) ends the
// replay as it closes the window. Returns the number of events replayed. Throws ReplayError at
// the first event that fails; events before it have taken effect.
// Failed expectations are written to log as they happen (see replayScript) and not counted here.
size_t runScript(App& app, ReplaySurface& context, const std::vector<ScriptEvent>& events, std::ostream& log);

// Checks the set-up events' names against app's scene before anything replays: set-eye must name
// the sky or a robot, turn and shift a node with an RBT (not the world). Throws ScriptError
// "FILE:LINE: ..." for the first that does not: a bad script. runScript checks them too.
void checkSetUpEvents(const std::vector<ScriptEvent>& events, const App& app);

struct ReplaySettings {
  // Every file the script writes (screenshot, state, an expect image's diff) goes under this
  // folder: "" = the paths as written, relative to the working directory. The caller has made it.
  std::string outDir;
  // --strict: a click, drag or press that starts outside the window fails, and so does a pick that
  // activates nothing unless an `expect picked` line follows it before the next pick.
  bool strict = false;
  // Asked before each event: true ends the replay there (a stop signal arrived, app/platform/platform.h).
  bool (*stop)() = nullptr;
};

struct ReplayOutcome {
  size_t replayed = 0;          // events replayed; Esc stops the replay
  bool stopped = false;         // ReplaySettings::stop ended the replay
  int expectations = 0;         // expect lines in the script, reached or not
  int expectationFailures = 0;  // ... that failed, or were not reached because of Esc
  int strictFailures = 0;
  std::vector<std::string> failures;  // "FILE:LINE: failed: ...", in the order found
  bool passed() const { return failures.empty(); }
};

// Replays events like runScript and checks the script's expectations as it reaches them, with
// `expected` from loadExpectedFiles. A failed expectation does not stop the replay: each failure
// is written to log when found ("s.txt:4: failed: expected picked robot1, saw picked none") and
// kept in the outcome. Expectations after an Esc fail as not reached; settings.stop ends the replay
// before an event, and nothing more is checked (outcome.replayed says where). Throws ReplayError for a
// runtime error, as runScript does (failures found before it have been written to log).
ReplayOutcome replayScript(App& app, ReplaySurface& context, const std::vector<ScriptEvent>& events,
                           const ExpectedFiles& expected, const ReplaySettings& settings, std::ostream& log);

// Where a file the script names lands: path itself without an output folder, else outDir/path.
std::string outputPath(const std::string& outDir, const std::string& path);
