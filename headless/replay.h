// Replays a parsed event script (script.h) on the App, as the GLUT window would deliver the same
// events, on the headless runner's OSMesa context. Used by asst4-headless and the tests.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <stdexcept>
#include <vector>

#include "headless/script.h"

class App;
class OffscreenContext;

// A failure while replaying (an unwritable file, a GL error...): "FILE:LINE: what went wrong".
struct ReplayError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Replays events in order on app, whose GL state lives in context:
//  - key K: app.keyboard(K) then app.keyboardUp(K); keydown / keyup: one of the two;
//  - click: press and release at (X, Y); drag: press at the start, `steps` motions along the
//    straight line (rounded to whole pixels, the last one at the end), release at the end;
//  - down / up: app.mouse; move: app.motion while a button is down (GLUT reports no motion
//    without one, so neither do we);
//  - resize: context.resize(W, H) (at least 1x1) and app.reshape(W, H);
//  - screenshot: app.saveScreenshot(FILE); state: the state JSON, written atomically.
// Frames are drawn only where a screenshot needs one. What the App prints goes to the App's own
// stream; the replayer's notes (files written, Esc) go to log. Esc (KeyAction::Quit) ends the
// replay as it closes the window. Returns the number of events replayed. Throws ReplayError at
// the first event that fails; events before it have taken effect.
size_t runScript(App& app, OffscreenContext& context, const std::vector<ScriptEvent>& events, std::ostream& log);
