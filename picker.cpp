// The picking visitor (assignment Task 2; see picker.h). The course's utilities addToMap, find,
// idToColor and colorToId are given; the visits and getRbtNodeAtXY are the task.
#include "picker.h"

#include <stdexcept>
#include <string>

#include "glsupport.h"

using namespace std;

Picker::Picker(const RigTForm& initialRbt, const ShaderState& curSS, ColorBits bits, ShapeCuller* culler)
    : idCounter_(0), drawer_(initialRbt, curSS, nullptr, culler), bits_(bits) {}

// TASK 2 BEGIN: Picker::visit and Picker::postVisit for transform nodes
bool Picker::visit(SgTransformNode& node) {
  nodeStack_.push_back(node.shared_from_this());
  return drawer_.visit(node);
}

bool Picker::postVisit(SgTransformNode& node) {
  nodeStack_.pop_back();
  return drawer_.postVisit(node);
}
// TASK 2 STARTER
//| // TODO(Task 2): "you can use the stack to maintain the nodes from the root node to the current
//| // visited node". nodeStack_ is that stack: a visit comes in on the way down to a node, its
//| // postVisit on the way back up. "The scene graph will pass references to the scene graph nodes
//| // to your visitor. To store it in a stack, you want to convert it to a shared_ptr. This is
//| // accomplished by calling node.shared_from_this()". Keep drawer_'s visit and postVisit
//| // ("Just call its respective methods"), so that the pass draws what the Drawer draws.
//| bool Picker::visit(SgTransformNode& node) {
//|   return drawer_.visit(node);
//| }
//|
//| bool Picker::postVisit(SgTransformNode& node) {
//|   return drawer_.postVisit(node);
//| }
// TASK 2 END

// TASK 2 BEGIN: Picker::visit and Picker::postVisit for shape nodes
bool Picker::visit(SgShapeNode& node) {
  ++idCounter_;
  // The shape's joint: the SgRbtNode nearest the top of the stack (the robots' joints and the robot
  // nodes themselves; none for a shape directly under the root).
  shared_ptr<SgRbtNode> rbtNode;
  for (auto it = nodeStack_.rbegin(); it != nodeStack_.rend() && !rbtNode; ++it)
    rbtNode = dynamic_pointer_cast<SgRbtNode>(*it);
  addToMap(idCounter_, rbtNode);
  const Cvec3 idColor = idToColor(idCounter_);
  glUniform3f(drawer_.getCurSS().h_uIdColor, static_cast<float>(idColor[0]), static_cast<float>(idColor[1]),
              static_cast<float>(idColor[2]));
  return drawer_.visit(node);
}

bool Picker::postVisit(SgShapeNode& node) { return drawer_.postVisit(node); }
// TASK 2 STARTER
//| // TODO(Task 2): "when you have encountered a shape node, you increase the id counter, find the
//| // SgRbtNode that is closest from the top of the stack (which should be the shape node's parent),
//| // and add the association between the id counter and the SgRbtNode to the map." The handout's
//| // hints: dynamic_pointer_cast<SgRbtNode>(p) gives NULL when p is not an SgRbtNode, and addToMap
//| // records the association. "Before drawing the shape using drawer_, you should convert the ID to
//| // RGB color, set it to the uniform variable uIdColor through the handle h_uIdColor in
//| // ShaderState. You can query the drawer_ for the current ShaderState by calling its getCurSS()
//| // method." ID 0 is the background: the pass clears the framebuffer to it.
//| bool Picker::visit(SgShapeNode& node) {
//|   return drawer_.visit(node);
//| }
//|
//| bool Picker::postVisit(SgShapeNode& node) {
//|   return drawer_.postVisit(node);
//| }
// TASK 2 END

// TASK 2 BEGIN: Picker::getRbtNodeAtXY
shared_ptr<SgRbtNode> Picker::getRbtNodeAtXY(int x, int y) {
  unsigned char rgba[4] = {0, 0, 0, 0};  // GL_RGBA: the one format every GL reads back (WebGL too)
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  return find(colorToId(PackedPixel{rgba[0], rgba[1], rgba[2]}));
}
// TASK 2 STARTER
//| // TODO(Task 2): "read a pixel from the framebuffer, convert it to an ID, and looks up the ID in
//| // the map for the RbtNode. To read back from the framebuffer, you use the OpenGL call
//| // glReadPixels ... only read back 1 pixel positioned at the passed in x, y coordinates." x and
//| // y are already framebuffer pixels with GL's origin. colorToId takes a PackedPixel, the red,
//| // green and blue bytes of one pixel (pick/idcolor.h); find is the course's utility below. The
//| // background gives null.
//| shared_ptr<SgRbtNode> Picker::getRbtNodeAtXY(int x, int y) {
//|   (void)x;
//|   (void)y;
//|   return nullptr;
//| }
// TASK 2 END

// ---------------------------------------------------------------- the course's utilities

void Picker::addToMap(int id, shared_ptr<SgRbtNode> node) {
  if (id <= 0)
    throw logic_error("Picker::addToMap: ID " + to_string(id) +
                      " is the background's (the pass clears to ID 0): number the shapes from 1");
  if (id > bits_.maxId())
    throw runtime_error("picking: the scene has more than " + to_string(bits_.maxId()) +
                        " shapes, more than this framebuffer's " + to_string(bits_.r) + "/" + to_string(bits_.g) +
                        "/" + to_string(bits_.b) + " colour bits can number");
  idToRbtNode_[id] = node;
  // The path to the node in this drawing: the base visitor's path (root .. the shape's parent), cut
  // after the node's last occurrence. A node that is not on it keeps no path (pick/ then finds one).
  SgPath path = this->path();
  while (!path.empty() && !(node && path.back().get() == static_cast<SgTransformNode*>(node.get())))
    path.pop_back();
  idToPath_[id] = std::move(path);
}

shared_ptr<SgRbtNode> Picker::find(int id) {
  lastFoundId_ = id;
  const auto found = idToRbtNode_.find(id);
  return found == idToRbtNode_.end() ? nullptr : found->second;
}

Cvec3 Picker::idToColor(int id) const { return encodeIdColor(id, bits_); }

int Picker::colorToId(const PackedPixel& p) const { return static_cast<int>(decodeIdColor(p, bits_)); }

SgPath Picker::pathOf(int id) const {
  const auto found = idToPath_.find(id);
  return found == idToPath_.end() ? SgPath() : found->second;
}
