// The scene's state as JSON (format 1): window, eye, picked node, projection, every transform node
// (RBT and world frame), every shape (draw order) and the geometries. For graders and bug reports.
#pragma once

#include <string>

#include "session/statefile/statefile.h"

class App;

std::string stateToJson(const App& app);  // pretty-printed, floats in shortest round-trip form

// The part of that state a state file reads back (statefile.h), taken from the app directly: the
// same as parseStateFile(stateToJson(app)) but for the last bits of rotations, which the reader
// normalises again.
SceneState captureState(const App& app);
