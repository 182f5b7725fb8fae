// Part picking (assignment Task 2). Picker is the ID-pass visitor: it draws every pickable shape
// through a Drawer with a unique ID colour, remembering for each ID the path to the shape's parent
// transform node; getRbtNodeAtXY reads one pixel back and maps it to that node. pickWithIdPass
// wraps the pass in the GL state it needs. (The ray-cast picker is raypick.h, the culling pickcull.h.)
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "drawer.h"
#include "geometry.h"
#include "scenegraph.h"

// What a click hit: the activated node (the shape's parent transform node) and the path to it.
// Empty (node == null) for the background, the ground, or a click outside the window.
struct PickResult {
  std::shared_ptr<SgRbtNode> node;
  SgPath path;  // root .. node
  long id = 0;   // the ID at the pixel: 1, 2, ... in draw order; 0 for the background and the ground
  explicit operator bool() const { return node != nullptr; }
};

// Bits per colour channel of the framebuffer the IDs are written to (at most 8 are used).
struct ColorBits {
  int r = 8, g = 8, b = 8;
  long maxId() const { return (1L << (r + g + b)) - 1; }  // ID 0 is the cleared background
};
ColorBits queryColorBits();  // of the current draw framebuffer; needs a GL context

class PickCuller;  // pickcull.h

class Picker : public SgNodeVisitor {
public:
  Picker(const RigTForm& initialRbt, const ShaderState& curSS, ColorBits bits = ColorBits());

  bool visit(SgTransformNode& node) override;
  bool postVisit(SgTransformNode& node) override;
  bool visit(SgShapeNode& node) override;
  bool postVisit(SgShapeNode& node) override;

  // Reads framebuffer pixel (x, y) (GL convention: origin bottom-left) and returns what was drawn
  // there. Call after the traversal. Outside the framebuffer: an empty result.
  PickResult getRbtNodeAtXY(int x, int y) const;

  ColorBits colorBits() const { return bits_; }  // how IDs are written as colours

  // From now on, shapes the culler finds cannot reach the pixel are not drawn. They still get their
  // IDs, so the numbering (and so the pick) is the same as without culling. Null: draw them all.
  void setCuller(PickCuller* culler);

  // ID <-> colour: the ID's bits are split into the low r bits (red), next g (green), next b (blue);
  // each channel value k is written as k / (2^bits - 1), which the framebuffer stores exactly.
  static Cvec3 idToColor(long id, ColorBits bits);
  // From an 8-bit-per-channel read-back of a framebuffer with `bits`: each channel is rounded to the
  // nearest of its 2^bits levels (so 5/6/5 buffers expanded to 8 bits decode exactly).
  static long colorToId(const unsigned char rgb[3], ColorBits bits);

  // The course's map from IDs to nodes: addToMap(id, entry) records that ID `id` (assigned in
  // order from 1) belongs to the transform node of path entry `entry`; find(id) is the path from
  // the root to that node, empty if the ID was not assigned (ID 0, the background, never is).
  void addToMap(long id, int parentEntry);
  SgPath find(long id) const;

private:
  void checkIdFits(long id) const;  // throws std::runtime_error if the framebuffer cannot hold id

  // Every transform node visit, with the index of its parent's entry (-1 for the root's): the path
  // to a shape's parent is rebuilt from its entry only for the ID that was clicked, so the pass
  // copies no paths and no shared_ptrs. The graph must not change before getRbtNodeAtXY.
  // These entries, not the base's path(), because keeping track of the node being visited is the
  // student's Task 2 work (the handout's Picker::visit / postVisit), and the base's path is gone
  // once the traversal ends.
  struct PathEntry {
    int parent;
    SgTransformNode* node;
  };
  std::vector<PathEntry> pathEntries_;
  int currentEntry_ = -1;       // the transform node being visited
  std::vector<int> idToEntry_;  // index = ID - 1: the entry of the shape's parent transform node
  int idCounter_ = 0;
  ColorBits bits_;
  Drawer drawer_;
  PickCuller* culler_ = nullptr;
};

struct PickOptions {
  bool scissor = true;       // rasterise only the clicked pixel
  bool cullToRay = false;    // skip shapes whose bounding sphere the pixel's ray misses (same answer)
};

// The whole ID pass: with pickSS already in use and its projection sent, turns off what alters
// written colours (dithering, blending, multisampling, sRGB), clears the (1x1 scissored) pixel to ID
// 0, draws the IDs, reads pixel (x, y) (framebuffer pixels, origin bottom-left), and restores the GL
// state exactly. Never swaps buffers: the ID image is not seen. With cullToRay, the projection is
// read back from pickSS's uProjMatrix and the viewport from GL to build the pixel's ray. Throws
// std::runtime_error if the scene has more pickable shapes than the framebuffer has IDs.
PickResult pickWithIdPass(SgTransformNode& root, const RigTForm& invEyeRbt, const ShaderState& pickSS, int x,
                          int y, int framebufferWidth, int framebufferHeight, const PickOptions& options = {});

// The same pass over the whole viewport, for showing the ID frame on screen (App's ID view): the
// same state, shader and IDs, no scissor and no culling. readBack(picker) runs once the IDs are
// drawn, while the pass's state still holds (e.g. to read the frame back); then the GL state is
// restored. With pickSS in use and its projection sent; never swaps buffers.
void drawIdFrame(SgTransformNode& root, const RigTForm& invEyeRbt, const ShaderState& pickSS,
                 const std::function<void(const Picker&)>& readBack);
