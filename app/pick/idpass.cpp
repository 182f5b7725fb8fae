// The ID pass around the student's Picker (see idpass.h).
#include "app/pick/idpass.h"

#include <optional>
#include <utility>

#include "app/graph/paths.h"
#include "app/pick/pickcull.h"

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

// Stops at the shape numbered `id` as the Picker numbers them (the handout's "increase the id
// counter" at every shape: 1, 2, ... in traversal order), so the base's path is then root .. that
// shape's parent: in a DAG, the drawing with that ID.
class ShapeCounter : public SgNodeVisitor {
public:
  explicit ShapeCounter(long id) : id_(id) {}
  bool visit(SgShapeNode&) override { return ++count_ < id_; }
  SgPath foundPath() const { return count_ == id_ ? path() : SgPath(); }

private:
  long id_, count_ = 0;
};

// The ID the pass wrote at pixel (x, y), read as the Picker reads it.
long idAt(int x, int y, ColorBits bits) {
  unsigned char rgba[4] = {0, 0, 0, 0};
  glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  return decodeIdColor(PackedPixel{rgba[0], rgba[1], rgba[2]}, bits);
}

// The ID pass shared by picking and the ID view. pixel: the one framebuffer pixel the pass is for
// (origin bottom-left), or null for the whole viewport (then options are ignored).
void runIdPass(SgTransformNode& root, const RigTForm& invEyeRbt, const ShaderState& pickSS, const int* pixel,
               const PickOptions& options, const std::function<void(Picker&)>& readBack) {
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
  std::optional<PickCuller> culler;
  if (pixel && options.cullToRay && pickSS.h_uProjMatrix >= 0) culler.emplace(pixelRay(pickSS, pixel[0], pixel[1]));
  Picker picker(invEyeRbt, pickSS, bits, culler ? &*culler : nullptr);
  root.accept(picker);
  glFlush();  // no swap: the ID image is never shown by the pass itself
  readBack(picker);
}

}  // namespace

PickResult pickWithIdPass(SgTransformNode& root, const RigTForm& invEyeRbt, const ShaderState& pickSS, int x, int y,
                          int framebufferWidth, int framebufferHeight, const PickOptions& options) {
  if (x < 0 || y < 0 || x >= framebufferWidth || y >= framebufferHeight) return {};
  const int pixel[2] = {x, y};
  PickResult result;
  runIdPass(root, invEyeRbt, pickSS, pixel, options, [&](Picker& picker) {
    result.node = picker.getRbtNodeAtXY(x, y);
    if (!result.node) return;
    // The path of the drawing clicked, found once, after the pass: the pixel's ID names a shape,
    // and the node sits on that shape's path (cut after it). Else (a Picker that maps IDs other
    // than the handout numbers them) the node's first path.
    result.id = idAt(x, y, picker.colorBits());
    ShapeCounter counter(result.id);
    root.accept(counter);
    SgPath path = counter.foundPath();
    while (!path.empty() && path.back() != result.node) path.pop_back();
    if (path.empty()) path = findPath(std::static_pointer_cast<SgTransformNode>(root.shared_from_this()), result.node);
    result.path = std::move(path);
    if (result.path.empty()) result.node = nullptr;  // a node that is not in this graph
  });
  return result;
}

void drawIdFrame(SgTransformNode& root, const RigTForm& invEyeRbt, const ShaderState& pickSS,
                 const std::function<void(Picker&)>& readBack) {
  runIdPass(root, invEyeRbt, pickSS, nullptr, PickOptions(), readBack);
}
