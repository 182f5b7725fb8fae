// Pose files: a state JSON written by --state-out (or a script's `state` event, or Ctrl-S) read
// back, so a pose can be saved, shared with a bug report, and restored with --pose FILE or Ctrl-O.
// Every transform node's "rbt" is restored by name, and the eye too. Reading and checking is
// statefile.h's.
#pragma once

#include <iosfwd>
#include <string>

#include "app/app.h"
#include "session/statefile/statefile.h"

// A bad pose file is a bad state file, or one that does not fit the app's scene.
using PoseError = StateFileError;

// Validates the whole text first, then applies it: on any error (not JSON, format is not 1, a node
// name the scene does not have, a missing or non-finite number, a zero quaternion) it throws
// PoseError "FILE: what is wrong" and leaves the app unchanged. Quaternions are normalised. The
// RBTs change as one undoable step (App::setRbts); the eye changes too, but is not part of it.
void applyPose(App& app, const std::string& text, const std::string& fileName);

// Reads the file and applies it; an unreadable file is a PoseError naming the path.
void loadPoseFile(App& app, const std::string& path);

// The window's pose keys, for both programs. Ctrl-S (KeyAction::SavePose) writes the state (format
// 1, as --state-out) to the first free pose-NNNN.json in the folder, never overwriting one. Ctrl-O
// (KeyAction::LoadPose) loads the pose saved last: the one this object saved last, else the newest
// pose-NNNN.json in the folder (by modification time, then number).
class SavedPoses {
public:
  explicit SavedPoses(std::string folder = "") : folder_(std::move(folder)) {}  // "": the working folder

  // Does the action and prints what it did to out ("pose saved: pose-0000.json", "pose loaded:
  // ..."). Throws (std::runtime_error, PoseError) naming the file when it cannot be written or read.
  void run(KeyAction action, App& app, std::ostream& out);

  std::string save(const App& app);  // the path written
  std::string latest() const;        // "" when there is none

private:
  std::string folder_;
  std::string lastSaved_;
};
