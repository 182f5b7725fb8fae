// The flattened scene and the MVM visitor (see flat_scene.h).
#include "flat_scene.h"

#include <stdexcept>

namespace {

// Records the transforms in visiting order with the index of their parent, and each shape with the
// index of the transform it hangs from. It keeps a stack of those indices beside the base's node
// path: in a DAG one node has one index per visit, which the node path cannot tell apart.
class Flattener : public SgNodeVisitor {
public:
  struct Transform {
    int parent;
    RigTForm rbt;
  };
  struct Shape {
    std::vector<int> chain;  // transform indices from the root to the shape's parent
    const MyShapeNode* node;
  };

  bool visit(SgTransformNode& node) override {
    transforms.push_back({stack_.empty() ? -1 : stack_.back(), node.getRbt()});
    stack_.push_back(static_cast<int>(transforms.size()) - 1);
    return true;
  }
  bool postVisit(SgTransformNode&) override {
    stack_.pop_back();
    return true;
  }
  bool visit(SgShapeNode& node) override {
    const auto* shape = dynamic_cast<const MyShapeNode*>(&node);
    if (!shape) throw std::invalid_argument("FlatScene: a shape that is not a MyShapeNode");
    shapes.push_back({stack_, shape});
    return true;
  }

  std::vector<Transform> transforms;
  std::vector<Shape> shapes;

private:
  std::vector<int> stack_;
};

// The Drawer's stack of inv(eye) · C(node), computing MVMs instead of drawing.
class MvmVisitor : public SgNodeVisitor {
public:
  MvmVisitor(const RigTForm& invEye, std::vector<Matrix4>& out) : rbtStack_(1, invEye), out_(out) {}
  bool visit(SgTransformNode& node) override {
    rbtStack_.push_back(rbtStack_.back() * node.getRbt());
    return true;
  }
  bool postVisit(SgTransformNode&) override {
    rbtStack_.pop_back();
    return true;
  }
  bool visit(SgShapeNode& shape) override {
    out_[next_++] = rigTFormToMatrix(rbtStack_.back()) * shape.getAffineMatrix();
    return true;
  }

private:
  std::vector<RigTForm> rbtStack_;
  std::vector<Matrix4>& out_;
  size_t next_ = 0;
};

// Counts nodes: a traversal that does nothing else, and sizes the MVM visitor's output.
class NodeCounter : public SgNodeVisitor {
public:
  bool visit(SgTransformNode&) override {
    ++transforms;
    return true;
  }
  bool visit(SgShapeNode&) override {
    ++shapes;
    return true;
  }
  size_t transforms = 0, shapes = 0;
};

}  // namespace

FlatScene::FlatScene(SgTransformNode& root) {
  Flattener flattener;
  root.accept(flattener);
  for (const auto& t : flattener.transforms) transforms_.push_back({t.parent, t.rbt});
  for (const auto& s : flattener.shapes) {
    const int begin = static_cast<int>(chains_.size());
    chains_.insert(chains_.end(), s.chain.begin(), s.chain.end());
    shapes_.push_back({s.chain.back(), begin, static_cast<int>(chains_.size()), s.node->getAffineMatrix(),
                       s.node->getGeometry().get(), s.node->getColor()});
  }
  accum_.resize(transforms_.size());
}

void FlatScene::accumulate(const RigTForm& invEye) const {
  for (size_t i = 0; i < transforms_.size(); ++i) {
    const Transform& t = transforms_[i];
    accum_[i] = (t.parent < 0 ? invEye : accum_[static_cast<size_t>(t.parent)]) * t.rbt;
  }
}

void FlatScene::computeMvms(const RigTForm& invEye, std::vector<Matrix4>& out) const {
  accumulate(invEye);
  out.resize(shapes_.size());
  for (size_t i = 0; i < shapes_.size(); ++i)
    out[i] = rigTFormToMatrix(accum_[static_cast<size_t>(shapes_[i].transform)]) * shapes_[i].affine;
}

void FlatScene::computeMvmsByChains(const RigTForm& invEye, std::vector<Matrix4>& out) const {
  out.resize(shapes_.size());
  for (size_t i = 0; i < shapes_.size(); ++i) {
    const Shape& shape = shapes_[i];
    RigTForm accum = invEye;
    for (int k = shape.chainBegin; k < shape.chainEnd; ++k)
      accum = accum * transforms_[static_cast<size_t>(chains_[static_cast<size_t>(k)])].rbt;
    out[i] = rigTFormToMatrix(accum) * shape.affine;
  }
}

void FlatScene::draw(const RigTForm& invEye, const ShaderState& ss) const {
  accumulate(invEye);
  for (const Shape& shape : shapes_) {
    const Matrix4 mvm = rigTFormToMatrix(accum_[static_cast<size_t>(shape.transform)]) * shape.affine;
    sendModelViewNormalMatrix(ss, mvm, normalMatrix(mvm));
    glUniform1f(ss.h_uHighlight, 0.0f);
    sendColor(ss, shape.color);
    shape.geometry->draw(ss);
  }
}

void computeMvmsWithVisitor(SgTransformNode& root, const RigTForm& invEye, std::vector<Matrix4>& out) {
  if (out.empty()) {
    NodeCounter counter;
    root.accept(counter);
    out.resize(counter.shapes);
  }
  MvmVisitor visitor(invEye, out);
  root.accept(visitor);
}

size_t countNodesWithVisitor(SgTransformNode& root) {
  NodeCounter counter;
  root.accept(counter);
  return counter.transforms + counter.shapes;
}
