// Undo and redo of the pose (see history.h).
#include "history.h"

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
