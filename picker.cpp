// The picking visitor (assignment Task 2; see picker.h): the visits and getRbtNodeAtXY are the
// task. The course's utilities they call (addToMap, find, idToColor, colorToId) and the
// constructor are given, in app/pick/pickerutil.cpp.
#include "picker.h"

#include "glsupport.h"

using namespace std;

// TASK 2 BEGIN: your own includes, constants and helpers for Task 2
// TASK 2 STARTER
//| // Your #include lines, constants and helper functions for Task 2 go here: the grade
//| // compiles only the code inside the task regions, and the starter's code outside them.
// TASK 2 END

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
//| // green and blue bytes of one pixel (app/pick/idcolor.h); find is the course's utility below. The
//| // background gives null.
//| shared_ptr<SgRbtNode> Picker::getRbtNodeAtXY(int x, int y) {
//|   (void)x;
//|   (void)y;
//|   return nullptr;
//| }
// TASK 2 END
