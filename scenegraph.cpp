// Scene graph traversal and the RBT accumulator (assignment Task 3, "RBT Accumulator").
#include "scenegraph.h"

#include <algorithm>
#include <stdexcept>

bool SgTransformNode::accept(SgNodeVisitor& v) {
  v.path_.push_back(std::static_pointer_cast<SgTransformNode>(shared_from_this()));
  if (!v.visit(*this)) return false;
  for (const auto& child : children_)
    if (!child->accept(v)) return false;  // a false anywhere below ends everything, postVisits too
  if (!v.postVisit(*this)) return false;
  v.path_.pop_back();
  return true;
}

void SgTransformNode::addChild(std::shared_ptr<SgNode> child) {
  if (!child) throw std::invalid_argument("SgTransformNode::addChild: null child under '" + name_ + "'");
  children_.push_back(std::move(child));
}

void SgTransformNode::removeChild(const std::shared_ptr<SgNode>& child) {
  children_.erase(std::remove(children_.begin(), children_.end(), child), children_.end());
}

bool SgShapeNode::accept(SgNodeVisitor& v) {
  if (!v.visit(*this)) return false;
  return v.postVisit(*this);
}

RigTForm accumRbt(const SgPath& path, int offsetFromEnd) {
  const int last = static_cast<int>(path.size()) - 1 - offsetFromEnd;
  if (offsetFromEnd < 0 || last < 0)
    throw std::invalid_argument("accumRbt: offset " + std::to_string(offsetFromEnd) + " is outside a path of " +
                                std::to_string(path.size()) + " nodes");
  RigTForm result;
  for (int i = 1; i <= last; ++i) result = result * path[static_cast<size_t>(i)]->getRbt();
  return result;
}

namespace {

// Stops (visit returns false) when the target is reached, so the base's path is then the path to it.
class PathFinder : public SgNodeVisitor {
public:
  explicit PathFinder(const SgTransformNode& target) : target_(target) {}
  bool visit(SgTransformNode& node) override {
    if (node == target_) {
      found_ = true;
      return false;
    }
    return true;
  }
  SgPath foundPath() const { return found_ ? path() : SgPath(); }

private:
  const SgTransformNode& target_;
  bool found_ = false;
};

// The assignment's RbtAccumVisitor: an accumulated RBT stack whose top is C(node) relative to the
// traversal's start (whose own RBT is excluded). It ends the traversal at the target. It keeps its
// own stack beside the base's node path because that stack is what the handout asks the student
// to write (Task 3, "RBT Accumulator").
class RbtAccumVisitor : public SgNodeVisitor {
public:
  explicit RbtAccumVisitor(const SgTransformNode& target) : target_(target) {}

  // TASK 3 BEGIN: RbtAccumVisitor::visit and postVisit
  bool visit(SgTransformNode& node) override {
    rbtStack_.push_back(rbtStack_.empty() ? RigTForm() : rbtStack_.back() * node.getRbt());
    if (node == target_) {
      found_ = true;
      return false;
    }
    return true;
  }
  bool postVisit(SgTransformNode&) override {
    rbtStack_.pop_back();
    return true;
  }
  // TASK 3 STARTER
//|   // TODO(Task 3): "As the scene is traversed, maintain a stack of RigTForms: for joint j the
//|   // accumulated C(j). Once the target is hit, visit should return false", and set found_.
//|   // The traversal's start contributes the identity, not its own RBT.
//|   bool visit(SgTransformNode& node) override {
//|     (void)node;
//|     return true;
//|   }
//|   // TODO(Task 3): undo what visit pushed.
//|   bool postVisit(SgTransformNode&) override { return true; }
  // TASK 3 END

  bool found() const { return found_; }
  // The accumulated RBT offset entries below the top of the stack (offset 0 = the target's).
  RigTForm getAccumulatedRbt(int offsetFromStackTop) const {
    // TASK 3 BEGIN: the entry offsetFromStackTop below the top of the stack
    const int index = static_cast<int>(rbtStack_.size()) - 1 - offsetFromStackTop;
    // TASK 3 STARTER
//|     // TODO(Task 3): "A non zero offset value lets you get entries further down the stack."
//|     const int index = static_cast<int>(rbtStack_.size()) - 1;
    // TASK 3 END
    if (offsetFromStackTop < 0 || index < 0)
      throw std::invalid_argument("getPathAccumRbt: offset " + std::to_string(offsetFromStackTop) +
                                  " backs up past the source");
    return rbtStack_[static_cast<size_t>(index)];
  }

private:
  const SgTransformNode& target_;
  std::vector<RigTForm> rbtStack_;
  bool found_ = false;
};

class PathLister : public SgNodeVisitor {
public:
  bool visit(SgTransformNode&) override {
    visits_.push_back({path(), nullptr});
    return true;
  }
  bool visit(SgShapeNode& node) override {
    visits_.push_back({path(), std::static_pointer_cast<SgShapeNode>(node.shared_from_this())});
    return true;
  }
  std::vector<SgPathVisit> visits_;
};

// Passes the traversal on to an accumulator unchanged, except that the subtrees rooted at the
// accumulator's target on paths other than `along` are hidden from it (they exist only where the
// target is shared, in a DAG): the accumulator then meets its target only at the end of `along`.
class AlongPath : public SgNodeVisitor {
public:
  AlongPath(SgNodeVisitor& accumulator, const SgPath& along) : accumulator_(accumulator), along_(along) {}
  bool visit(SgTransformNode& node) override {
    if (hidden_ > 0 || (node == *along_.back() && path() != along_)) {
      ++hidden_;
      return true;
    }
    return accumulator_.visit(node);
  }
  bool postVisit(SgTransformNode& node) override {
    if (hidden_ > 0) {
      --hidden_;
      return true;
    }
    return accumulator_.postVisit(node);
  }
  bool visit(SgShapeNode& node) override { return hidden_ > 0 || accumulator_.visit(node); }
  bool postVisit(SgShapeNode& node) override { return hidden_ > 0 || accumulator_.postVisit(node); }

private:
  SgNodeVisitor& accumulator_;
  const SgPath& along_;
  int hidden_ = 0;  // depth inside a hidden subtree
};

}  // namespace

RigTForm getPathAccumRbt(const std::shared_ptr<SgTransformNode>& source,
                         const std::shared_ptr<SgTransformNode>& destination, int offsetFromDestination) {
  if (!source || !destination) throw std::invalid_argument("getPathAccumRbt: null node");
  RbtAccumVisitor accum(*destination);
  source->accept(accum);
  if (!accum.found())
    throw std::invalid_argument("getPathAccumRbt: '" + destination->getName() + "' is not below '" +
                                source->getName() + "'");
  return accum.getAccumulatedRbt(offsetFromDestination);
}

RigTForm getPathAccumRbt(const SgPath& path, int offsetFromDestination) {
  if (path.empty() || !path.front() || !path.back()) throw std::invalid_argument("getPathAccumRbt: empty path");
  RbtAccumVisitor accum(*path.back());
  AlongPath along(accum, path);
  path.front()->accept(along);
  if (!accum.found())
    throw std::invalid_argument("getPathAccumRbt: the path to '" + path.back()->getName() + "' is not in the graph");
  return accum.getAccumulatedRbt(offsetFromDestination);
}

SgPath findPath(const std::shared_ptr<SgTransformNode>& source, const std::shared_ptr<SgTransformNode>& destination) {
  if (!source || !destination) return {};
  PathFinder finder(*destination);
  source->accept(finder);
  return finder.foundPath();
}

std::shared_ptr<SgTransformNode> findNodeByName(const std::shared_ptr<SgTransformNode>& root, const std::string& name) {
  if (!root) return nullptr;
  if (root->getName() == name) return root;
  for (int i = 0; i < root->getNumChildren(); ++i) {
    auto child = std::dynamic_pointer_cast<SgTransformNode>(root->getChild(i));
    if (auto found = findNodeByName(child, name)) return found;
  }
  return nullptr;
}

std::vector<SgPathVisit> listPaths(const std::shared_ptr<SgTransformNode>& root) {
  PathLister lister;
  if (root) root->accept(lister);
  return std::move(lister.visits_);
}
