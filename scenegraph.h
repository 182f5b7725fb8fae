// Scene graph (assignment Task 1): transform nodes hold an RBT relative to their parent, shape
// nodes hold geometry placed by an affine matrix. Traversal uses the Visitor pattern: node.accept(v)
// calls v.visit(node), passes v to the children, then calls v.postVisit(node); any false ends the
// whole traversal at once. Nodes are shared_ptrs; the graph may be a DAG (a shared subtree is
// visited once per path). Children are owned by parents; nothing points back up, so no cycles.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cvec.h"
#include "glsupport.h"
#include "matrix4.h"
#include "rigtform.h"

class SgTransformNode;
class SgShapeNode;
class Geometry;  // geometry.h

// A path of transform nodes from a root down to a node (front = root). In a DAG a node may be
// reached by several paths; a path names one of them, so its accumulated frame is unambiguous.
using SgPath = std::vector<std::shared_ptr<SgTransformNode>>;

// The base keeps the node path, as OpenSceneGraph's NodeVisitor does: SgTransformNode::accept
// pushes the node before visit and pops it after postVisit, so in visit(SgTransformNode&) and
// postVisit the path ends at that node, and in visit(SgShapeNode&) at the shape's parent. When a
// visit returns false the path stays as it was where the traversal stopped.
class SgNodeVisitor {
public:
  virtual ~SgNodeVisitor() = default;
  // The defaults just traverse, so a visitor overrides only the node types it cares about.
  virtual bool visit(SgTransformNode&) { return true; }
  virtual bool visit(SgShapeNode&) { return true; }
  virtual bool postVisit(SgTransformNode&) { return true; }
  virtual bool postVisit(SgShapeNode&) { return true; }

  SgPath path() const;  // from the node the traversal started at; while those nodes live

private:
  friend class SgTransformNode;  // its accept keeps the path
  // Plain pointers, made into an SgPath only when asked: a shared_ptr pushed and popped at every
  // transform node of every traversal (every frame's Drawer too) costs four atomic operations.
  std::vector<SgTransformNode*> path_;
};

class SgNode : public std::enable_shared_from_this<SgNode> {
public:
  virtual ~SgNode() = default;
  // Traverses this node and its subtree with v; returns false if a visitor call ended the traversal.
  virtual bool accept(SgNodeVisitor& v) = 0;
};

// Identity comparison: two handles are equal when they refer to the same node.
inline bool operator==(const SgNode& a, const SgNode& b) { return &a == &b; }
inline bool operator!=(const SgNode& a, const SgNode& b) { return &a != &b; }

class SgTransformNode : public SgNode {
public:
  explicit SgTransformNode(std::string name) : name_(std::move(name)) {}
  bool accept(SgNodeVisitor& v) override;
  virtual RigTForm getRbt() const = 0;

  const std::string& getName() const { return name_; }
  void addChild(std::shared_ptr<SgNode> child);  // precondition: child non-null, not an ancestor
  void removeChild(const std::shared_ptr<SgNode>& child);
  int getNumChildren() const { return static_cast<int>(children_.size()); }
  std::shared_ptr<SgNode> getChild(int i) const { return children_.at(static_cast<size_t>(i)); }

private:
  std::string name_;
  std::vector<std::shared_ptr<SgNode>> children_;
};

inline SgPath SgNodeVisitor::path() const {
  SgPath path;
  path.reserve(path_.size());
  for (SgTransformNode* node : path_)
    path.push_back(std::static_pointer_cast<SgTransformNode>(node->shared_from_this()));
  return path;
}

// The world frame: its RBT is the identity.
class SgRootNode : public SgTransformNode {
public:
  explicit SgRootNode(std::string name = "world") : SgTransformNode(std::move(name)) {}
  RigTForm getRbt() const override { return RigTForm(); }
};

// A transform node whose RBT can be changed: the robots, their joints, the sky camera.
class SgRbtNode : public SgTransformNode {
public:
  SgRbtNode(std::string name, const RigTForm& rbt = RigTForm()) : SgTransformNode(std::move(name)), rbt_(rbt) {}
  RigTForm getRbt() const override { return rbt_; }
  void setRbt(const RigTForm& rbt) { rbt_ = rbt; }

private:
  RigTForm rbt_;
};

class SgShapeNode : public SgNode {
public:
  bool accept(SgNodeVisitor& v) override;
  virtual Matrix4 getAffineMatrix() const = 0;  // shape frame relative to the parent transform node
  virtual void draw(const ShaderState& ss) const = 0;
};

// A shape drawn from a Geometry (geometry.h) with a colour: its draw sets uColor and delegates to
// the Geometry's draw.
template <typename Geometry>
class SgGeometryShapeNode : public SgShapeNode {
public:
  SgGeometryShapeNode(std::shared_ptr<Geometry> geometry, const Cvec3& color, const Matrix4& affine)
      : geometry_(std::move(geometry)), color_(color), affine_(affine) {}

  Matrix4 getAffineMatrix() const override { return affine_; }
  void draw(const ShaderState& ss) const override {
    sendColor(ss, color_);
    geometry_->draw(ss);
  }
  const std::shared_ptr<Geometry>& getGeometry() const { return geometry_; }
  const Cvec3& getColor() const { return color_; }

private:
  std::shared_ptr<Geometry> geometry_;
  Cvec3 color_;
  Matrix4 affine_;
};

// The app's shapes: a course Geometry (geometry.h: a mesh in a VBO/IBO) with a colour.
using MyShapeNode = SgGeometryShapeNode<Geometry>;

// The assignment's getPathAccumRbt (Task 3 writes the RbtAccumVisitor it runs, scenegraph.cpp):
// the product of the RBTs on the path from source to destination, excluding source's own RBT,
// backing up offsetFromDestination nodes from the destination. Examples: (w,l) = O·S·L, (o,l) = S·L,
// (s,l) = L, (l,l) = I, (w,l,1) = O·S. In a DAG, the first path found depth-first. Throws
// std::invalid_argument if destination is not below source or the offset backs up past source.
RigTForm getPathAccumRbt(const std::shared_ptr<SgTransformNode>& source,
                         const std::shared_ptr<SgTransformNode>& destination, int offsetFromDestination = 0);
