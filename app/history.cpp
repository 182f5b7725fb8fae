// Undo and redo of the pose (see app/history.h), and the App's part of it: the keys r, Ctrl-Z and
// Ctrl-Y, and the steps a loaded pose or a reset makes. Given code, beyond the course.
#include "app/history.h"

#include <ostream>
#include <unordered_set>

#include "app/app.h"

namespace {
class RbtCollector : public SgNodeVisitor {
public:
  bool visit(SgTransformNode& node) override {
    if (auto* rbtNode = dynamic_cast<SgRbtNode*>(&node); rbtNode && seen_.insert(rbtNode).second)
      rbts.emplace_back(std::static_pointer_cast<SgRbtNode>(rbtNode->shared_from_this()), rbtNode->getRbt());
    return true;
  }
  RbtAssignment rbts;

private:
  std::unordered_set<const SgRbtNode*> seen_;
};
}  // namespace

RbtAssignment collectRbts(const std::vector<std::shared_ptr<SgRbtNode>>& roots) {
  RbtCollector collector;
  for (const auto& root : roots) root->accept(collector);
  return std::move(collector.rbts);
}

bool identicalRbt(const RigTForm& a, const RigTForm& b) {
  return a.getTranslation() == b.getTranslation() && a.getRotation() == b.getRotation();
}

void PoseHistory::noteBeforeChange(const std::shared_ptr<SgRbtNode>& node) {
  isOpen_ = true;
  for (const RbtChange& change : open_)
    if (change.node == node) return;
  open_.push_back({node, node->getRbt(), node->getRbt()});
}

void PoseHistory::commit() {
  if (!isOpen_) return;
  isOpen_ = false;
  PoseStep step;
  for (RbtChange& change : open_) {
    change.after = change.node->getRbt();
    if (!identicalRbt(change.before, change.after)) step.push_back(std::move(change));
  }
  open_.clear();
  if (step.empty()) return;
  for (const PoseStep& dropped : undone_) changes_ -= dropped.size();
  undone_.clear();
  changes_ += step.size();
  step.shrink_to_fit();
  done_.push_back(std::move(step));
  dropOldest();
}

void PoseHistory::dropOldest() {
  while (done_.size() > 1 && (done_.size() > maxSteps_ || changes_ > maxChanges_)) {
    changes_ -= done_.front().size();
    done_.pop_front();
  }
}

const PoseStep* PoseHistory::undo() {
  commit();
  if (done_.empty()) return nullptr;
  undone_.push_back(std::move(done_.back()));
  done_.pop_back();
  for (const RbtChange& change : undone_.back()) change.node->setRbt(change.before);
  return &undone_.back();
}

const PoseStep* PoseHistory::redo() {
  commit();
  if (undone_.empty()) return nullptr;
  done_.push_back(std::move(undone_.back()));
  undone_.pop_back();
  for (const RbtChange& change : done_.back()) change.node->setRbt(change.after);
  return &done_.back();
}

void PoseHistory::clear() {
  open_.clear();
  isOpen_ = false;
  done_.clear();
  undone_.clear();
  changes_ = 0;
}

// r
void App::resetKey() {
  if (resetRobots() > 0)
    out_ << "reset: every robot as in the starting scene\n";
  else
    out_ << "reset: every robot is already as in the starting scene\n";
}

// ---------------------------------------------------------------- the pose's history

void App::endDragForPoseChange() {
  history_.commit();
  if (leftDown_ || middleDown_ || rightDown_) dragIgnored_ = true;
}

size_t App::setRbts(const RbtAssignment& rbts) {
  endDragForPoseChange();
  size_t changed = 0;
  for (const auto& [node, rbt] : rbts) {
    if (identicalRbt(node->getRbt(), rbt)) continue;
    history_.noteBeforeChange(node);
    node->setRbt(rbt);
    ++changed;
  }
  history_.commit();
  if (changed > 0) updateUnderCursor();
  return changed;
}

size_t App::resetRobots() { return setRbts(startingRobots_); }

const PoseStep* App::undo() {
  endDragForPoseChange();
  return history_.undo();
}

const PoseStep* App::redo() {
  endDragForPoseChange();
  return history_.redo();
}

// "undo: robot1/left-elbow", "undo: 12 nodes", "undo: nothing to undo".
void App::printStep(const char* what, const PoseStep* step) {
  out_ << what << ": ";
  if (!step)
    out_ << "nothing to " << what;
  else if (step->size() == 1)
    out_ << step->front().node->getName();
  else
    out_ << step->size() << " nodes";
  out_ << '\n';
}
