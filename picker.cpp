// The ID-pass picker (assignment Task 2; see picker.h).
#include "picker.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "pickcull.h"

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
    while (glGetError() != GL_NO_ERROR) {
    }
  }
  ColorBits bits;
  bits.r = clampBits(r);
  bits.g = clampBits(g);
  bits.b = clampBits(b);
  return bits;
}

Picker::Picker(const RigTForm& initialRbt, const ShaderState& curSS, ColorBits bits)
    : bits_(bits), drawer_(initialRbt, curSS) {}

// TASK 2 BEGIN: Picker::visit and Picker::postVisit for transform nodes
bool Picker::visit(SgTransformNode& node) {
  pathEntries_.push_back({currentEntry_, &node});
  currentEntry_ = static_cast<int>(pathEntries_.size()) - 1;
  return drawer_.visit(node);
}

bool Picker::postVisit(SgTransformNode& node) {
  currentEntry_ = pathEntries_[static_cast<size_t>(currentEntry_)].parent;
  return drawer_.postVisit(node);
}
// TASK 2 STARTER
//| // TODO(Task 2): "Picker::visit(SgTransformNode&) and postVisit should call the corresponding
//| // Drawer's visit", and keep track of the transform node being visited: record it with
//| // pathEntries_.push_back({currentEntry_, &node}) and make it current; postVisit makes its
//| // parent current again. The shapes below it are mapped to it.
//| bool Picker::visit(SgTransformNode& node) {
//|   (void)node;
//|   return true;
//| }
//|
//| bool Picker::postVisit(SgTransformNode& node) {
//|   (void)node;
//|   return true;
//| }
// TASK 2 END

bool Picker::visit(SgShapeNode& node) {
  const auto* geometryShape = dynamic_cast<const MyShapeNode*>(&node);
  const bool pickable = geometryShape == nullptr || geometryShape->isPickable();
  Cvec3 idColor;  // ID 0: drawn (it still hides what is behind it) but picks nothing
  // TASK 2 BEGIN: Picker::visit(SgShapeNode&): a new ID, mapped to the shape's parent
  if (pickable) {
    const long id = ++idCounter_;
    checkIdFits(id);
    // The shape's parent is the transform node being visited: remember the path to it.
    addToMap(id, currentEntry_);
    idColor = idToColor(id, bits_);
  }
  // TASK 2 STARTER
//|   // TODO(Task 2): "Picker::visit(SgShapeNode&) should: increment idCounter_, add an entry to
//|   // the map from idCounter_ to the parent of the shape node, compute the color for the ID and
//|   // set the uIdColor uniform" (done below, from idColor). IDs start at 1: ID 0 is the
//|   // background. Use checkIdFits(id), addToMap(id, currentEntry_) and idToColor(id, bits_).
//|   (void)pickable;
  // TASK 2 END
  if (culler_ && geometryShape && culler_->missesRay(*geometryShape, drawer_.getAccumRbt()))
    return true;  // numbered above like every other shape, just not drawn
  const ShaderState& ss = drawer_.getCurSS();
  glUniform3f(ss.h_uIdColor, static_cast<float>(idColor[0]), static_cast<float>(idColor[1]),
              static_cast<float>(idColor[2]));
  return drawer_.visit(node);  // draws once; postVisit below draws nothing
}

void Picker::checkIdFits(long id) const {
  if (id > bits_.maxId())
    throw std::runtime_error("picking: the scene has more than " + std::to_string(bits_.maxId()) +
                             " pickable shapes, more than this framebuffer's " + std::to_string(bits_.r) + "/" +
                             std::to_string(bits_.g) + "/" + std::to_string(bits_.b) + " colour bits can number");
}

void Picker::addToMap(long id, int parentEntry) {
  if (id != static_cast<long>(idToEntry_.size()) + 1)
    throw std::logic_error("Picker::addToMap: IDs must be added in order 1, 2, 3, ...; got " + std::to_string(id));
  idToEntry_.push_back(parentEntry);
}

void Picker::setCuller(PickCuller* culler) { culler_ = culler; }

bool Picker::postVisit(SgShapeNode& node) { return drawer_.postVisit(node); }

SgPath Picker::find(long id) const {
  SgPath path;
  if (id < 1 || id > static_cast<long>(idToEntry_.size())) return path;
  for (int e = idToEntry_[static_cast<size_t>(id - 1)]; e >= 0; e = pathEntries_[static_cast<size_t>(e)].parent) {
    SgTransformNode* node = pathEntries_[static_cast<size_t>(e)].node;
    path.push_back(std::static_pointer_cast<SgTransformNode>(node->shared_from_this()));
  }
  std::reverse(path.begin(), path.end());  // root first
  return path;
}

Cvec3 Picker::idToColor(long id, ColorBits bits) {
  const long r = id & levels(bits.r);
  const long g = (id >> bits.r) & levels(bits.g);
  const long b = (id >> (bits.r + bits.g)) & levels(bits.b);
  return Cvec3(static_cast<double>(r) / levels(bits.r), static_cast<double>(g) / levels(bits.g),
               static_cast<double>(b) / levels(bits.b));
}

long Picker::colorToId(const unsigned char rgb[3], ColorBits bits) {
  // A b-bit channel read back as 8 bits holds round(k * 255 / (2^b - 1)); invert with rounding.
  auto channel = [](unsigned char byte, int channelBits) {
    return std::lround(byte * static_cast<double>(levels(channelBits)) / 255.0);
  };
  return channel(rgb[0], bits.r) | (channel(rgb[1], bits.g) << bits.r) | (channel(rgb[2], bits.b) << (bits.r + bits.g));
}

// TASK 2 BEGIN: Picker::getRbtNodeAtXY
PickResult Picker::getRbtNodeAtXY(int x, int y) const {
  GLint viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_VIEWPORT, viewport);
  if (x < viewport[0] || y < viewport[1] || x >= viewport[0] + viewport[2] || y >= viewport[1] + viewport[3])
    return {};
  GLint packAlignment = 4;
  glGetIntegerv(GL_PACK_ALIGNMENT, &packAlignment);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  unsigned char pixel[4] = {0, 0, 0, 0};
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  glPixelStorei(GL_PACK_ALIGNMENT, packAlignment);
  const long id = colorToId(pixel, bits_);
  SgPath path = find(id);
  PickResult result;
  result.id = path.empty() ? 0 : id;
  if (path.empty()) return result;
  result.node = std::dynamic_pointer_cast<SgRbtNode>(path.back());
  if (result.node) result.path = std::move(path);  // a shape under the root itself activates nothing
  return result;
}
// TASK 2 STARTER
//| // TODO(Task 2): "read the pixel at (x, y) with glReadPixels", convert its colour to an ID with
//| // colorToId, and return the node (and path) find gives for that ID; the background (ID 0) and
//| // pixels outside the viewport activate nothing (an empty PickResult).
//| PickResult Picker::getRbtNodeAtXY(int x, int y) const {
//|   (void)x;
//|   (void)y;
//|   return {};
//| }
// TASK 2 END

namespace {

// Saves the state the ID pass changes, and puts it back exactly when it goes out of scope (also
// when the pass throws).
class PickStateGuard {
public:
  PickStateGuard() {
    hasSrgb_ = GLEW_VERSION_3_0 || GLEW_ARB_framebuffer_sRGB;
    for (size_t i = 0; i < kCaps; ++i) saved_[i] = capAvailable(i) && glIsEnabled(caps_[i]);
    glGetIntegerv(GL_SCISSOR_BOX, scissorBox_);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clearColor_);
    glGetBooleanv(GL_COLOR_WRITEMASK, colorMask_);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask_);
  }
  ~PickStateGuard() {
    for (size_t i = 0; i < kCaps; ++i)
      if (capAvailable(i)) (saved_[i] ? glEnable : glDisable)(caps_[i]);
    glScissor(scissorBox_[0], scissorBox_[1], scissorBox_[2], scissorBox_[3]);
    glClearColor(clearColor_[0], clearColor_[1], clearColor_[2], clearColor_[3]);
    glColorMask(colorMask_[0], colorMask_[1], colorMask_[2], colorMask_[3]);
    glDepthMask(depthMask_);
  }
  // Everything that could change the colour written for an ID is off; writes are on.
  void prepare() const {
    for (size_t i = 0; i < kCaps; ++i)
      if (capAvailable(i) && caps_[i] != GL_SCISSOR_TEST) glDisable(caps_[i]);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
  }
  PickStateGuard(const PickStateGuard&) = delete;
  PickStateGuard& operator=(const PickStateGuard&) = delete;

private:
  static constexpr size_t kCaps = 5;
  bool capAvailable(size_t i) const { return caps_[i] != GL_FRAMEBUFFER_SRGB || hasSrgb_; }
  const GLenum caps_[kCaps] = {GL_DITHER, GL_BLEND, GL_MULTISAMPLE, GL_FRAMEBUFFER_SRGB, GL_SCISSOR_TEST};
  bool hasSrgb_ = false;
  bool saved_[kCaps] = {};
  GLint scissorBox_[4] = {0, 0, 0, 0};
  GLfloat clearColor_[4] = {0, 0, 0, 0};
  GLboolean colorMask_[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
  GLboolean depthMask_ = GL_TRUE;
};

// The ID pass shared by picking and the ID view. pixel: the one framebuffer pixel the pass is for
// (origin bottom-left), or null for the whole viewport (then options are ignored).
void runIdPass(SgTransformNode& root, const RigTForm& invEyeRbt, const ShaderState& pickSS, const int* pixel,
               const PickOptions& options, const std::function<void(const Picker&)>& readBack) {
  const ColorBits bits = queryColorBits();
  PickStateGuard guard;
  guard.prepare();
  if (pixel && options.scissor) {
    glEnable(GL_SCISSOR_TEST);  // glClear and the draws below touch only the clicked pixel
    glScissor(pixel[0], pixel[1], 1, 1);
  } else {
    glDisable(GL_SCISSOR_TEST);
  }
  glClearColor(0, 0, 0, 0);  // ID 0: nothing
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  Picker picker(invEyeRbt, pickSS, bits);
  std::optional<PickCuller> culler;
  if (pixel && options.cullToRay && pickSS.h_uProjMatrix >= 0) {
    culler.emplace(pixelRay(pickSS, pixel[0], pixel[1]));
    picker.setCuller(&*culler);
  }
  root.accept(picker);
  glFlush();  // no swap: the ID image is never shown by the pass itself
  readBack(picker);
}

}  // namespace

PickResult pickWithIdPass(SgTransformNode& root, const RigTForm& invEyeRbt, const ShaderState& pickSS, int x,
                          int y, int framebufferWidth, int framebufferHeight, const PickOptions& options) {
  if (x < 0 || y < 0 || x >= framebufferWidth || y >= framebufferHeight) return {};
  const int pixel[2] = {x, y};
  PickResult result;
  runIdPass(root, invEyeRbt, pickSS, pixel, options,
            [&](const Picker& picker) { result = picker.getRbtNodeAtXY(x, y); });
  return result;
}

void drawIdFrame(SgTransformNode& root, const RigTForm& invEyeRbt, const ShaderState& pickSS,
                 const std::function<void(const Picker&)>& readBack) {
  runIdPass(root, invEyeRbt, pickSS, nullptr, PickOptions(), readBack);
}
