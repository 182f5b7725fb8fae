// Part picking (assignment Task 2): the picking visitor. It draws every shape through a Drawer in a
// solid colour that encodes an ID, remembers which SgRbtNode each ID activates, and getRbtNodeAtXY
// reads one pixel back. The GL state of the pass and its use by the app are given code (app/pick/).
#pragma once

#include <map>
#include <memory>
#include <vector>

#include "drawer.h"
#include "app/pick/idcolor.h"
#include "scenegraph.h"

class Picker : public SgNodeVisitor {
  // The nodes from the root down to the node being visited.
  std::vector<std::shared_ptr<SgNode>> nodeStack_;

  typedef std::map<int, std::shared_ptr<SgRbtNode>> IdToRbtNodeMap;
  IdToRbtNodeMap idToRbtNode_;  // the handout's idToRbtNode: which node an ID activates

  int idCounter_;

  Drawer drawer_;

  // ---- given utilities (the course's) ----
  ColorBits bits_;  // how IDs are written as colours (app/pick/idcolor.h)

  // Records that ID `id` activates `node` (null: nothing, e.g. a shape directly under the root).
  // IDs start at 1: ID 0 is what the pass clears to, the background. Throws if the ID is 0 or more
  // than the framebuffer's colour bits can tell apart.
  void addToMap(int id, std::shared_ptr<SgRbtNode> node);
  // The node addToMap recorded for `id`; null if the ID was never mapped (ID 0, the background).
  std::shared_ptr<SgRbtNode> find(int id);

  // ID <-> colour of the current framebuffer, exactly (app/pick/idcolor.h says how).
  Cvec3 idToColor(int id) const;
  int colorToId(const PackedPixel& p) const;

public:
  // initialRbt is invEyeRbt, as for the Drawer. bits and culler are this project's additions: the
  // framebuffer's colour bits, and shapes to leave undrawn because they cannot reach the pixel.
  Picker(const RigTForm& initialRbt, const ShaderState& curSS, ColorBits bits = ColorBits(),
         ShapeCuller* culler = nullptr);
  ~Picker() override;  // with the constructor and the utilities, in app/pick/pickerutil.cpp

  bool visit(SgTransformNode& node) override;
  bool postVisit(SgTransformNode& node) override;
  bool visit(SgShapeNode& node) override;
  bool postVisit(SgShapeNode& node) override;

  // After the traversal: the SgRbtNode drawn at framebuffer pixel (x, y) (GL's convention, origin
  // bottom-left), or null for the background.
  std::shared_ptr<SgRbtNode> getRbtNodeAtXY(int x, int y);

  // ---- given, for the pick pass (app/pick/idpass.cpp) and the ID view ----
  ColorBits colorBits() const { return bits_; }
};
