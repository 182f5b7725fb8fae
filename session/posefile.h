// Pose files: a state JSON written by --state-out (or a script's `state` event) read back, so a
// pose can be saved, shared with a bug report, and restored with --pose FILE. Every transform
// node's "rbt" is restored by name, and the eye too. Reading and checking is statefile.h's.
#pragma once

#include <string>

#include "session/statefile.h"

class App;

// A bad pose file is a bad state file, or one that does not fit the app's scene.
using PoseError = StateFileError;

// Validates the whole text first, then applies it: on any error (not JSON, format is not 1, a node
// name the scene does not have, a missing or non-finite number, a zero quaternion) it throws
// PoseError "FILE: what is wrong" and leaves the app unchanged. Quaternions are normalised.
void applyPose(App& app, const std::string& text, const std::string& fileName);

// Reads the file and applies it; an unreadable file is a PoseError naming the path.
void loadPoseFile(App& app, const std::string& path);
