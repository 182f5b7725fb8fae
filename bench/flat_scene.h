// The benchmarks' baseline: the "hard-coded sequence" a scene graph replaces. The scene is flattened
// once into arrays (transforms depth-first with their parent's index, shapes with their transform's
// index), so a plain loop makes exactly the products and GL calls the Drawer makes, in the same order.
#pragma once

#include <vector>

#include "geometry.h"
#include "glsupport.h"
#include "scenegraph.h"  // MyShapeNode

class FlatScene {
public:
  // Copies the RBTs, affine matrices, geometry and colours as they are now. Precondition: every
  // shape is a MyShapeNode (as in makeScene) and the graph is a tree.
  explicit FlatScene(SgTransformNode& root);

  // out[i] = inv(eye) · C(transform of shape i) · affine(i), in the Drawer's drawing order; each
  // transform's C is computed once, from its parent's.
  void computeMvms(const RigTForm& invEye, std::vector<Matrix4>& out) const;
  // The same, as hand-written code would: each shape multiplies the whole chain of RBTs from the
  // root down to its transform (inv(eye) · O · S · L · affine), sharing no products with others.
  void computeMvmsByChains(const RigTForm& invEye, std::vector<Matrix4>& out) const;
  // The Drawer's GL calls for every shape (nothing highlighted), with ss in use.
  void draw(const RigTForm& invEye, const ShaderState& ss) const;

  size_t numTransforms() const { return transforms_.size(); }
  size_t numShapes() const { return shapes_.size(); }

private:
  struct Transform {
    int parent;  // index into transforms_, earlier in the array; -1 for the root
    RigTForm rbt;
  };
  struct Shape {
    int transform;             // index into transforms_
    int chainBegin, chainEnd;  // chains_[chainBegin, chainEnd): the transforms from the root to it
    Matrix4 affine;
    const Geometry* geometry;
    Cvec3 color;
  };
  void accumulate(const RigTForm& invEye) const;  // accum_[i] = inv(eye) · C(transform i)

  std::vector<Transform> transforms_;
  std::vector<Shape> shapes_;
  std::vector<int> chains_;
  mutable std::vector<RigTForm> accum_;
};

// The Drawer's products without the GL calls: a visitor with the Drawer's RBT stack writes every
// shape's MVM into out (resized to the number of shapes), in drawing order.
void computeMvmsWithVisitor(SgTransformNode& root, const RigTForm& invEye, std::vector<Matrix4>& out);

// A traversal that only counts the nodes: what visiting alone (double dispatch, following the
// children's pointers) costs.
size_t countNodesWithVisitor(SgTransformNode& root);
