// Drawer: the visitor that draws the scene graph (assignment, "Visitor Pattern"). It keeps a stack
// of RBTs whose top is inv(eye) · C(node): each transform node pushes top · its RBT, each shape is
// drawn with MVM = top · its affine matrix and the normal matrix of that, postVisit pops.
#pragma once

#include <vector>

#include "glsupport.h"
#include "scenegraph.h"

// Beyond the course: a test the Drawer asks before drawing each shape (the pick pass leaves out
// the shapes that cannot reach the clicked pixel; app/pick/pickcull.h).
class ShapeCuller {
public:
  virtual ~ShapeCuller() = default;
  // True if the shape need not be drawn; toEye is the Drawer's accumulated RBT at the shape.
  virtual bool culls(const SgShapeNode& shape, const RigTForm& toEye) = 0;
};

class Drawer : public SgNodeVisitor {
public:
  // initialRbt is the handout's invEyeRbt, as in the course. Beyond the course: with `highlight` (a path from
  // the traversal's root), only the shapes directly under its last node are drawn, with the
  // picked-part tint (the app draws the picked part again so, over the frame); the shapes culler
  // culls are not drawn. Null for either: as in the course.
  Drawer(const RigTForm& initialRbt, const ShaderState& curSS, const SgPath* highlight = nullptr,
         ShapeCuller* culler = nullptr)
      : rbtStack_(1, initialRbt), curSS_(curSS), highlight_(highlight), culler_(culler) {}

  bool visit(SgTransformNode& node) override {
    rbtStack_.push_back(rbtStack_.back() * node.getRbt());
    // matched_ = how many leading nodes of the current path equal the highlight path's.
    const size_t depth = rbtStack_.size() - 1;  // 1 for the root
    if (highlight_ && matched_ == depth - 1 && depth <= highlight_->size() && *(*highlight_)[depth - 1] == node)
      matched_ = depth;
    return true;
  }

  bool postVisit(SgTransformNode&) override {
    if (matched_ == rbtStack_.size() - 1) --matched_;
    rbtStack_.pop_back();
    return true;
  }

  bool visit(SgShapeNode& shape) override {
    if (culler_ && culler_->culls(shape, rbtStack_.back())) return true;
    const bool highlighted =
        highlight_ && !highlight_->empty() && matched_ == highlight_->size() && matched_ == rbtStack_.size() - 1;
    if (highlight_ && !highlighted) return true;
    const Matrix4 mvm = rigTFormToMatrix(rbtStack_.back()) * shape.getAffineMatrix();
    sendModelViewNormalMatrix(curSS_, mvm, normalMatrix(mvm));
    glUniform1f(curSS_.h_uHighlight, highlighted ? 1.0f : 0.0f);
    shape.draw(curSS_);
    return true;
  }

  bool postVisit(SgShapeNode&) override { return true; }

  const ShaderState& getCurSS() const { return curSS_; }

private:
  std::vector<RigTForm> rbtStack_;
  const ShaderState& curSS_;
  const SgPath* highlight_;
  ShapeCuller* culler_;
  size_t matched_ = 0;
};
