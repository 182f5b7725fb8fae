// Scene graph traversal and the RBT accumulator (assignment Task 3, "RBT Accumulator"): the course's
// scenegraph.cpp. getPathAccumRbt runs RbtAccumVisitor from the source to the destination.
#include "scenegraph.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "app/oracle/standin.h"

using namespace std;

// TASK 3 BEGIN: your own includes, constants and helpers for Task 3
// TASK 3 STARTER
//| // Your #include lines, constants and helper functions for Task 3 go here: the grade
//| // compiles only the code inside the task regions, and the starter's code outside them.
// TASK 3 END

bool SgTransformNode::accept(SgNodeVisitor& v) {
  v.path_.push_back(this);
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

namespace {

// "This visitor's job is to build up an accumulated RBT stack as the scene is traversed. For joint
// j, this is the accumulated C(j) matrix. Once the target is hit, visit should return false."
// The traversal starts at getPathAccumRbt's source, whose own RBT is left out.
class RbtAccumVisitor : public SgNodeVisitor {
protected:
  vector<RigTForm> rbtStack_;
  SgTransformNode& target_;
  bool found_;

public:
  explicit RbtAccumVisitor(SgTransformNode& target) : target_(target), found_(false) {}

  // TASK 3 BEGIN: RbtAccumVisitor: getAccumulatedRbt, visit and postVisit
  const RigTForm getAccumulatedRbt(int offsetFromStackTop = 0) {
    return rbtStack_[rbtStack_.size() - 1 - static_cast<size_t>(offsetFromStackTop)];
  }

  bool visit(SgTransformNode& node) override {
    rbtStack_.push_back(rbtStack_.empty() ? RigTForm() : rbtStack_.back() * node.getRbt());
    if (target_ == node) {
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
//|   // TODO(Task 3): "Then the getAccumulatedRbt member will allow you to get the last accumulated
//|   // matrix from that saved stack in the visitor. A non zero offset value lets you get entries
//|   // further down the stack." The source's own RBT is excluded: getPathAccumRbt(l, l) is the
//|   // identity. getPathAccumRbt below checks the offset before it calls this.
//|   const RigTForm getAccumulatedRbt(int offsetFromStackTop = 0) {
//|     (void)offsetFromStackTop;
//|     return RigTForm();
//|   }
//|
//|   // TODO(Task 3): "build up an accumulated RBT stack as the scene is traversed. For joint j, this
//|   // is the accumulated C(j) matrix described above. Once the target target is hit, visit should
//|   // return false. This will cause the graph traverse to exit and stop the updating of the RBT
//|   // stack." "To compare if the two nodes, target_ and node, are the same, you can just write
//|   // if (target_ == node)". rbtStack_ is the stack; postVisit runs when the traversal leaves a
//|   // node for good.
//|   bool visit(SgTransformNode& node) override {
//|     (void)node;
//|     return true;
//|   }
//|
//|   bool postVisit(SgTransformNode& node) override {
//|     (void)node;
//|     return true;
//|   }
  // TASK 3 END
};

// The number of transform nodes on the path from the traversal's start down to destination, both
// included (0 when destination is not below the start): what getPathAccumRbt checks the offset
// against. It counts nodes and does nothing else.
class PathLengthVisitor : public SgNodeVisitor {
public:
  explicit PathLengthVisitor(SgTransformNode& destination) : destination_(destination) {}
  bool visit(SgTransformNode& node) override {
    if (!(destination_ == node)) return true;
    length_ = path().size();
    return false;
  }
  size_t length() const { return length_; }

private:
  SgTransformNode& destination_;
  size_t length_ = 0;
};

}  // namespace

RigTForm getPathAccumRbt(const shared_ptr<SgTransformNode>& source, const shared_ptr<SgTransformNode>& destination,
                         int offsetFromDestination) {
  if (!source || !destination) throw invalid_argument("getPathAccumRbt: null node");
  // Checked here, so that the accumulator is only asked for what the path has.
  PathLengthVisitor counter(*destination);
  source->accept(counter);
  const size_t pathLength = counter.length();  // source .. destination
  if (pathLength == 0)
    throw invalid_argument("getPathAccumRbt: '" + destination->getName() + "' is not below '" + source->getName() +
                           "'");
  if (offsetFromDestination < 0 || static_cast<size_t>(offsetFromDestination) >= pathLength)
    throw invalid_argument("getPathAccumRbt: offset " + to_string(offsetFromDestination) +
                           " backs up past the source (the path has " + to_string(pathLength) + " nodes)");
  // In the grader's checks of the view, the manipulation and the other tasks, the harness's own
  // path product answers instead (app/oracle/standin.h), so that those checks judge their parts alone.
  if (standingIn(StandIn::Accumulator)) return standInPathAccumRbt(source, destination, offsetFromDestination);
  RbtAccumVisitor accum(*destination);
  source->accept(accum);
  return accum.getAccumulatedRbt(offsetFromDestination);
}
