// Walking the scene graph by paths (see paths.h).
#include "app/graph/paths.h"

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

}  // namespace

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
