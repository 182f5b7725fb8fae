// The ID pass around the student's Picker (given code, beyond the course): the GL state that keeps
// ID colours exact, the scissored pass over one pixel for a click, the same pass over the whole
// frame for the ID view, and what a click hit (the node and the path to the drawing clicked).
#pragma once

#include <functional>
#include <memory>

#include "picker.h"

// What a click hit: the activated node (the shape's SgRbtNode) and the path to it.
// Empty (node == null) for the background, a click outside the window, or a shape no robot owns.
struct PickResult {
  std::shared_ptr<SgRbtNode> node;
  SgPath path;  // root .. node
  long id = 0;  // the ID at the pixel: 1, 2, ... in draw order; 0 for the background
  explicit operator bool() const { return node != nullptr; }
};

struct PickOptions {
  bool scissor = true;     // rasterise only the clicked pixel
  bool cullToRay = false;  // skip drawing shapes whose bounding sphere the pixel's ray misses (same answer)
};

// The whole ID pass: with pickSS already in use and its projection sent, turns off what alters
// written colours (dithering, blending, multisampling, sRGB), clears the (1x1 scissored) pixel to ID
// 0, draws the IDs with a Picker, asks it for the node at pixel (x, y) (framebuffer pixels, origin
// bottom-left), reads the pixel's ID and finds the path of that drawing in one more traversal
// (shapes counted as the Picker numbers them), and restores the GL state exactly. Never swaps
// buffers: the ID image is not seen.
// With cullToRay, the projection is read back from pickSS's uProjMatrix and the viewport from GL to
// build the pixel's ray. Throws std::runtime_error if the scene has more shapes than the
// framebuffer has IDs.
PickResult pickWithIdPass(SgTransformNode& root, const RigTForm& invEyeRbt, const ShaderState& pickSS, int x, int y,
                          int framebufferWidth, int framebufferHeight, const PickOptions& options = {});

// The same pass over the whole viewport, for showing the ID frame on screen (App's ID view): the
// same state, shader and IDs, no scissor and no culling. readBack(picker) runs once the IDs are
// drawn, while the pass's state still holds (e.g. to read the frame back); then the GL state is
// restored. With pickSS in use and its projection sent; never swaps buffers.
void drawIdFrame(SgTransformNode& root, const RigTForm& invEyeRbt, const ShaderState& pickSS,
                 const std::function<void(Picker&)>& readBack);
