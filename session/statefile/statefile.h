// State files read back: the poses, eye, picked node, mode and window of a state JSON (format 1)
// written by --state-out or a script's `state` line, checked completely. Used by --pose
// (posefile.h), by the compare command, by scripts' `expect state` and by the grader's judge. Needs
// no App and no GL: its own library (asst4_statefile), which the grader links without any task file.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "rigtform.h"

// A file that is not a readable state file of format 1: "FILE: what is wrong".
struct StateFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct NodeState {
  std::string name;
  std::string parent;  // "" for the world (the root)
  bool hasRbt = false, hasWorld = false;
  RigTForm rbt;    // the node's RBT relative to its parent; rotation normalised
  RigTForm world;  // getPathAccumRbt(world, node); rotation normalised
};

struct ShapeState {
  std::string parent;       // the transform node it hangs from
  Cvec3 center;             // the world position of its local origin (the unit cube's or sphere's centre)
  Cvec3 axes[3];            // the world images of its local unit x, y and z
  Cvec3 lo{-0.5}, hi{0.5};  // the box around its geometry's vertices in its own frame (the unit cube's
                            // where the file names no geometry); world point = center + sum of axes[a] * p[a]
};

struct SceneState {
  bool hasWindow = false;
  int width = 0, height = 0;  // the window (0 x 0: minimised)
  bool hasEye = false;
  std::string eye;         // the eye node's name
  bool hasPicked = false;  // the file has a "picked" entry
  std::string picked;      // "" = nothing picked (null)
  bool hasMode = false;
  std::string mode;                // the sky camera's frame: "world-sky" or "sky-sky"
  std::vector<NodeState> nodes;    // in the file's order (depth first)
  std::vector<ShapeState> shapes;  // "shapes", where the file has them (each needs a parent and a world_matrix)
};

// Parses and checks a state file's text: JSON with "format": 1 and a "nodes" array whose entries
// each have a "name"; "parent", "rbt" and "world", where present, must be well formed (t: 3 finite
// numbers, q: 4 finite numbers, not all zero). "eye" must be a string, "picked" a string or null,
// "window" two integers. Shapes, where present, need a "parent" string and a 16-number
// "world_matrix" (row-major); a shape's "geometry", where present, must name an entry of
// "geometries" whose "positions" are arrays of 3 finite numbers (only their bounds are read, for
// Task 4's rule). Throws StateFileError naming fileName and the entry at fault.
SceneState parseStateFile(const std::string& text, const std::string& fileName);

// Reads the file and parses it; an unreadable file is a StateFileError naming the path.
SceneState readStateFile(const std::string& path);

// Checks that a parsed state has everything a comparison needs (the window, the eye, "picked", and
// every node's RBT and world frame), as every file written by the programs does.
void requireCompleteState(const SceneState& state, const std::string& fileName);
