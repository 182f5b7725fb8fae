// ID colours and the framebuffer's colour bits (see idcolor.h).
#include "app/pick/idcolor.h"

#include <algorithm>
#include <cmath>

#include "glsupport.h"

namespace {
int levels(int bits) { return (1 << bits) - 1; }  // largest value of a channel with that many bits

int clampBits(GLint bits) { return bits <= 0 ? 8 : std::min(8, static_cast<int>(bits)); }
}  // namespace

ColorBits queryColorBits() {
  GLint r = 0, g = 0, b = 0;
  if (GLEW_VERSION_3_0) {
    // Works in core and compatibility profiles; the default framebuffer names its colour buffer
    // GL_BACK_LEFT when double-buffered (a window) and GL_FRONT_LEFT when not (OSMesa).
    GLint fbo = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
    GLboolean doubleBuffered = GL_FALSE;
    glGetBooleanv(GL_DOUBLEBUFFER, &doubleBuffered);
    const GLenum attachment = fbo ? GL_COLOR_ATTACHMENT0 : (doubleBuffered ? GL_BACK_LEFT : GL_FRONT_LEFT);
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE, &r);
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE, &g);
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE, &b);
    if (glGetError() != GL_NO_ERROR) r = g = b = 0;
  }
  if (r <= 0) {  // older GL; in a core profile GL_RED_BITS is an error, cleared below
    glGetIntegerv(GL_RED_BITS, &r);
    glGetIntegerv(GL_GREEN_BITS, &g);
    glGetIntegerv(GL_BLUE_BITS, &b);
    while (glGetError() != GL_NO_ERROR) {}
  }
  ColorBits bits;
  bits.r = clampBits(r);
  bits.g = clampBits(g);
  bits.b = clampBits(b);
  return bits;
}

Cvec3 encodeIdColor(long id, ColorBits bits) {
  const long r = id & levels(bits.r);
  const long g = (id >> bits.r) & levels(bits.g);
  const long b = (id >> (bits.r + bits.g)) & levels(bits.b);
  return Cvec3(static_cast<double>(r) / levels(bits.r), static_cast<double>(g) / levels(bits.g),
               static_cast<double>(b) / levels(bits.b));
}

long decodeIdColor(const PackedPixel& pixel, ColorBits bits) {
  // A b-bit channel read back as 8 bits holds round(k * 255 / (2^b - 1)); invert with rounding.
  auto channel = [](unsigned char byte, int channelBits) {
    return std::lround(byte * static_cast<double>(levels(channelBits)) / 255.0);
  };
  return channel(pixel.r, bits.r) | (channel(pixel.g, bits.g) << bits.r) |
         (channel(pixel.b, bits.b) << (bits.r + bits.g));
}
