// Scripts' expectations (script.h's `expect` lines) checked against the App when the replay
// reaches them: the picked node, the eye, the sky camera's mode, every node's pose against a state
// file (session/compare/statecompare.h) and the frame against a PNG (session/compare/imagecompare.h). The files
// they name are read and checked before anything replays.
#pragma once

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "app/files/image.h"
#include "session/replay/script.h"
#include "session/statefile/statefile.h"

class App;

// The state files and PNGs a script's expectations name, each read once.
struct ExpectedFiles {
  std::map<std::string, SceneState> states;
  std::map<std::string, Image> images;
};

// Reads every file the script's expectations name (relative to the working directory) and checks
// each expectation against app's scene: a state file must be complete and of the same scene (the
// same nodes, in the same order, with the same parents), a PNG readable, `expect eye` must name
// the sky or a robot, `expect picked` a transform node. Throws ScriptError "FILE:LINE: ..." for
// the first that is not: a bad script, so nothing replays.
ExpectedFiles loadExpectedFiles(const std::vector<ScriptEvent>& events, const App& app);

// What checking one expectation found. For a failure: "FILE:LINE: failed: expected <expected>,
// saw <seen>".
struct ExpectationResult {
  bool passed = true;
  std::string expected;  // "picked robot1/left-elbow", "state ref.json within 1e-06 units and 1e-05 degrees"
  std::string seen;      // "picked none", "2 of 23 nodes off: ..."
};

// Checks expectation e (type Expect, its files in `files`) on the app as it is now:
//  - picked: the node the last pick activated (app.pickedNode()), or none;
//  - eye: app.eyeNode(); mode: world-sky or sky-sky, whichever eye is current;
//  - state: captureState(app) against the file with compareStates: every node's RBT and world
//    frame within the line's tolerances (else the defaults), and the same window, eye and picked
//    node: it passes exactly when asst4-compare FILE <the state now> would say "same";
//  - image: draws the frame (as `screenshot` would) and compares it with compareImages, the
//    default per-channel threshold and the line's MAX_FRACTION (else the default). When it fails,
//    the diff image (diffImage) is written to diffPath and the note "wrote diffPath" to log.
// Throws (std::runtime_error) only if the diff image cannot be written.
ExpectationResult checkExpectation(App& app, const ScriptEvent& e, const ExpectedFiles& files,
                                   const std::string& diffPath, std::ostream& log);
