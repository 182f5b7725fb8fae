// Undo and redo of the pose (and App's keys for them: r, Ctrl-Z, Ctrl-Y, defined in app/history.cpp):
// each step is the list of nodes whose RBT it changed, with the RBT
// before and after, so the history costs what the changed RBTs cost and nothing else (no copies of
// the scene, of unchanged nodes or of names). Needs only the scene graph (scenegraph.h).
#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <utility>
#include <vector>

#include "scenegraph.h"

struct RbtChange {
  std::shared_ptr<SgRbtNode> node;
  RigTForm before, after;
};
using PoseStep = std::vector<RbtChange>;

// RBTs for some of the scene's nodes, as a pose file or the starting scene gives them.
using RbtAssignment = std::vector<std::pair<std::shared_ptr<SgRbtNode>, RigTForm>>;

// Every SgRbtNode at or below the given nodes once (a shared subtree is listed once), with its
// RBT now: what `r` puts back.
RbtAssignment collectRbts(const std::vector<std::shared_ptr<SgRbtNode>>& roots);

// Exactly the same numbers: what "unchanged" means for undo, which puts RBTs back bit for bit.
bool identicalRbt(const RigTForm& a, const RigTForm& b);

class PoseHistory {
public:
  // The bounds: at most maxSteps steps holding at most maxChanges RBT changes in all (each is
  // about 130 bytes); the oldest steps are dropped first, and the newest step is always kept.
  static constexpr size_t kMaxSteps = 1000;
  static constexpr size_t kMaxChanges = 1000000;
  explicit PoseHistory(size_t maxSteps = kMaxSteps, size_t maxChanges = kMaxChanges)
      : maxSteps_(maxSteps), maxChanges_(maxChanges) {}

  // Opens a step if none is open, and remembers node's RBT as it is now unless the open step
  // already holds the node: call it before every setRbt that should be undoable.
  void noteBeforeChange(const std::shared_ptr<SgRbtNode>& node);
  // Closes the open step: nodes whose RBT is back where it was are left out; a step that changes
  // nothing is dropped. A new step empties the redo list. Nothing happens without an open step.
  void commit();

  // Commits the open step, then sets the RBTs of the newest step back (undo) or again (redo) and
  // moves it to the other list. Returns that step, or nullptr when there is nothing to undo / redo.
  const PoseStep* undo();
  const PoseStep* redo();

  size_t undoCount() const { return done_.size(); }
  size_t redoCount() const { return undone_.size(); }
  size_t changeCount() const { return changes_; }  // RBT changes held, in both lists
  void clear();

private:
  void dropOldest();

  size_t maxSteps_, maxChanges_;
  PoseStep open_;
  bool isOpen_ = false;
  std::deque<PoseStep> done_, undone_;
  size_t changes_ = 0;
};
