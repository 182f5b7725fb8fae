// How the pick pass writes an ID as a colour and reads it back (given code, used by the Picker's
// idToColor / colorToId and by the ID view). Exact on any framebuffer with up to 8 bits per channel.
#pragma once

#include "cvec.h"

// One pixel's colour channels as glReadPixels reads them back (getRbtNodeAtXY reads GL_RGBA, the
// one format every GL reads back, and keeps r, g and b).
struct PackedPixel {
  unsigned char r, g, b;
};

// Bits per colour channel of the framebuffer the IDs are written to (at most 8 are used).
struct ColorBits {
  int r = 8, g = 8, b = 8;
  long maxId() const { return (1L << (r + g + b)) - 1; }  // ID 0 is the cleared background
};
ColorBits queryColorBits();  // of the current draw framebuffer; needs a GL context

// The ID's bits are split into the low r bits (red), the next g (green) and the next b (blue); a
// channel value k is written as k / (2^bits - 1), which the framebuffer stores exactly.
Cvec3 encodeIdColor(long id, ColorBits bits);
// From an 8-bit-per-channel read-back of a framebuffer with `bits`: each channel is rounded to the
// nearest of its 2^bits levels (so 5/6/5 buffers expanded to 8 bits decode exactly).
long decodeIdColor(const PackedPixel& pixel, ColorBits bits);
