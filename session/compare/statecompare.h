// Two scene states compared within tolerances: per node, how far apart the two RBTs (and the two
// world frames) are, as a translation distance and a rotation angle; and whether the window, the
// eye and the picked node are the same. One implementation for asst4-compare and for scripts'
// `expect state`. Relies on statefile.h's SceneState only: no App, no GL.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "session/compare/rbtdifference.h"
#include "session/statefile/statefile.h"

// Defaults that ignore floating-point rounding (a 1-step and a 100-step drag differ by ~1e-15) and
// catch any pose a frame could show: at the sky camera's distance a 512x512 pixel is ~0.01 units.
// The angle is small enough that its lever arm over a robot (< 5 units) stays below the distance.
constexpr double kDefaultTranslationTolerance = 1e-6;  // world units
constexpr double kDefaultAngleToleranceDegrees = 1e-5;

struct StateTolerance {
  double translation = kDefaultTranslationTolerance;
  double angleDegrees = kDefaultAngleToleranceDegrees;
};

struct NodeComparison {
  std::string name;
  RbtDifference rbt, world;
  bool within = true;  // both differences within the tolerance
};

// The parts of a state compared as a whole.
struct StateHeader {
  int width = 0, height = 0;
  std::string eye, picked;  // picked "" = none
};

struct StateComparison {
  StateTolerance tolerance;
  std::vector<NodeComparison> nodes;  // in the files' order
  int nodesOff = 0;                   // nodes not within the tolerance
  bool sameWindow = true, sameEye = true, samePicked = true;
  StateHeader expected, seen;

  bool same() const { return nodesOff == 0 && sameWindow && sameEye && samePicked; }
};

// Two states of different scenes: the node lists differ in length, names or parents.
struct StatesNotComparable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Compares node i of expected with node i of seen, for every i. Both must be complete
// (requireCompleteState). Throws StatesNotComparable naming the first node that differs in name
// or parent; expectedName and seenName (file names, or "the app") go into that message.
StateComparison compareStates(const SceneState& expected, const SceneState& seen, const StateTolerance& tolerance,
                              const std::string& expectedName, const std::string& seenName);

// "same: 24 nodes within 1e-06 units and 1e-05 degrees, window 512x512, eye sky, picked none" or
// "different: 2 of 24 nodes beyond 1e-06 units or 1e-05 degrees, eye robot1 vs sky".
std::string stateSummaryLine(const StateComparison& c);
// What differs, in one line, for a failed `expect state`: the nodes beyond the tolerance (the
// first few, with their distances and angles), then the window, eye and picked node if they differ.
std::string stateDifferences(const StateComparison& c);
// A table with one row per node: the RBT's and the world frame's distance and angle, and "same" or
// "DIFFERENT"; then the window, the eye and the picked node of each side.
std::string stateTable(const StateComparison& c);
