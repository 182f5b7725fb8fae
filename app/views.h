// The teaching views App switches on (keys c and t): the picker's ID frame on screen, and axis
// triads of Task 3's frames, and the ID under the mouse for the title; App holds the state. Needs a
// current GL context.
#pragma once

#include <vector>

#include "geometry.h"
#include "glsupport.h"
#include "picker.h"
#include "rigtform.h"

// Off; Raw: the ID pass exactly as the picker draws it (ID k of an 8/8/8 framebuffer is red k/255,
// so a small scene is nearly black); Brightened: the same frame read back, each pixel decoded to
// its ID and shown in that ID's own bright colour (brightIdColor).
enum class IdView { Off, Raw, Brightened };

// Black for ID 0 (nothing); otherwise a saturated colour whose hue steps by the golden ratio of a
// turn per ID, so that the neighbouring IDs of one robot's parts differ strongly.
Cvec3 brightIdColor(long id);

// Whether Brightened can be shown: it copies the decoded frame back through a framebuffer object.
bool canShowBrightenedIds();

// Reads the width x height frame just drawn by the ID pass (call it from drawIdFrame's readBack)
// and decodes every pixel with the picker's colorToId. Bottom row first.
std::vector<long> readIdFrame(const Picker& picker, int width, int height);

// Replaces the current framebuffer's width x height pixels with brightIdColor of each ID.
// Precondition: canShowBrightenedIds(). Restores the framebuffer and texture bindings it changes.
void showBrightenedIds(const std::vector<long>& ids, int width, int height);

// How a triad is drawn: three boxes from the origin along +x (red), +y (green), +z (blue), sized in
// screen pixels at the origin's depth so that it reads the same near and far, with a dark outline.
struct TriadLook {
  double lengthPixels, thicknessPixels;
  int dashes;  // 1: solid; n > 1: n dashes with gaps between them
};
const TriadLook kPartTriad{60, 6, 1};       // C(l): the manipulated node's frame, thick
const TriadLook kParentTriad{40, 3, 1};     // C(s): its parent's frame, short and thin
const TriadLook kAuxiliaryTriad{90, 3, 5};  // A, the auxiliary frame: long, dashed
const TriadLook kEyeTriad{40, 4, 1};        // C(e)'s axes, in the lower-left corner (below)
constexpr double kEyeTriadInset = 56;       // pixels from the left and bottom edges to its origin

// One triad whose frame, in eye coordinates, is frameInEye (origin in front of the eye); pixelSize
// is the eye-space length of a pixel at the origin's depth. outline: draw the dark outline (no
// depth writes) instead of the axes; draw every outline first so that no outline covers an axis.
// ss: the solid shader, in use with its projection sent.
void drawTriad(const ShaderState& ss, const Geometry& cube, const RigTForm& frameInEye, double pixelSize,
               const TriadLook& look, bool outline);
