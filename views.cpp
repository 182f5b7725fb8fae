// The teaching views (see views.h): the brightened ID frame through a texture and a framebuffer
// blit, and triads as thin boxes of the unit cube drawn with the solid shader (core profiles have
// no wide lines).
#include "views.h"

#include <algorithm>
#include <cmath>

namespace {
const Cvec3 kOutlineColor(0.08, 0.08, 0.08);
const double kOutlinePixels = 1.5;  // how far the outline reaches beyond an axis, on every side

// h, s, v in [0, 1].
Cvec3 hsvToRgb(double h, double s, double v) {
  const double sector = std::fmod(h, 1.0) * 6.0;
  const int i = static_cast<int>(sector);
  const double f = sector - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (i % 6) {
    case 0: return Cvec3(v, t, p);
    case 1: return Cvec3(q, v, p);
    case 2: return Cvec3(p, v, t);
    case 3: return Cvec3(p, q, v);
    case 4: return Cvec3(t, p, v);
    default: return Cvec3(v, p, q);
  }
}
}  // namespace

Cvec3 brightIdColor(long id) {
  if (id <= 0) return Cvec3(0, 0, 0);
  const double goldenTurn = 0.6180339887498949;
  return hsvToRgb(std::fmod(static_cast<double>(id) * goldenTurn, 1.0), 0.8, id % 2 ? 1.0 : 0.8);
}

bool canShowBrightenedIds() { return GLEW_VERSION_3_0 || GLEW_ARB_framebuffer_object; }

std::vector<long> readIdFrame(const Picker& picker, int width, int height) {
  std::vector<unsigned char> rgba(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());  // 4-byte rows: any alignment
  std::vector<long> ids(rgba.size() / 4);
  // Neighbouring pixels mostly hold the same colour: decode each run once. With the same for the
  // colours below, a brightened 512x512 frame takes 8 ms instead of 17 (llvmpipe).
  long id = 0;
  const unsigned char* last = nullptr;
  for (size_t i = 0; i < ids.size(); ++i) {
    const unsigned char* pixel = &rgba[4 * i];
    if (!last || pixel[0] != last[0] || pixel[1] != last[1] || pixel[2] != last[2])
      id = Picker::colorToId(pixel, picker.colorBits());
    ids[i] = id;
    last = pixel;
  }
  return ids;
}

void showBrightenedIds(const std::vector<long>& ids, int width, int height) {
  std::vector<unsigned char> rgba(ids.size() * 4);
  unsigned char color[4] = {0, 0, 0, 255};
  for (size_t i = 0; i < ids.size(); ++i) {
    if (i == 0 || ids[i] != ids[i - 1]) {  // one colour per run of equal IDs
      const Cvec3 c = brightIdColor(ids[i]);
      for (int k = 0; k < 3; ++k) color[k] = static_cast<unsigned char>(std::lround(c[k] * 255));
    }
    std::copy(color, color + 4, &rgba[4 * i]);
  }
  GLint readFramebuffer = 0, texture = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFramebuffer);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
  const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);  // a blit is scissored too
  glDisable(GL_SCISSOR_TEST);

  GLuint image = 0, source = 0;
  glGenTextures(1, &image);
  glBindTexture(GL_TEXTURE_2D, image);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glGenFramebuffers(1, &source);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
  glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, image, 0);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);

  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(readFramebuffer));
  glDeleteFramebuffers(1, &source);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture));
  glDeleteTextures(1, &image);
  if (scissor) glEnable(GL_SCISSOR_TEST);
}

void drawTriad(const ShaderState& ss, const Geometry& cube, const RigTForm& frameInEye, double pixelSize,
               const TriadLook& look, bool outline) {
  const Matrix4 frame = rigTFormToMatrix(frameInEye);
  const double length = look.lengthPixels * pixelSize, thickness = look.thicknessPixels * pixelSize;
  const double border = outline ? kOutlinePixels * pixelSize : 0.0;
  const int dashes = look.dashes < 1 ? 1 : look.dashes;
  const double dash = length / (2 * dashes - 1);  // dashes and gaps of one length, a dash at each end
  if (outline) glDepthMask(GL_FALSE);
  glUniform1f(ss.h_uHighlight, 0.0f);
  for (int axis = 0; axis < 3; ++axis) {
    Cvec3 color;
    color[axis] = 1.0;
    sendColor(ss, outline ? kOutlineColor : color);
    for (int d = 0; d < dashes; ++d) {
      // A box of the unit cube from 2d * dash to (2d + 1) * dash along the axis, centred across it.
      Cvec3 center, size(thickness + 2 * border);
      center[axis] = (2 * d + 0.5) * dash;
      size[axis] = dash + 2 * border;
      const Matrix4 mvm = frame * Matrix4::makeTranslation(center) * Matrix4::makeScale(size);
      sendModelViewNormalMatrix(ss, mvm, normalMatrix(mvm));
      cube.draw(ss);
    }
  }
  if (outline) glDepthMask(GL_TRUE);
}
