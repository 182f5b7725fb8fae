// The ID-pass picker and the ray-cast picker (see picker.h).
#include "picker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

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

bool Picker::visit(SgTransformNode& node) {
  nodeStack_.push_back(node.shared_from_this());
  return drawer_.visit(node);
}

bool Picker::postVisit(SgTransformNode& node) {
  nodeStack_.pop_back();
  return drawer_.postVisit(node);
}

bool Picker::visit(SgShapeNode& node) {
  const auto* geometryShape = dynamic_cast<const MyShapeNode*>(&node);
  const bool pickable = geometryShape == nullptr || geometryShape->isPickable();
  Cvec3 idColor;  // ID 0: drawn (it still hides what is behind it) but picks nothing
  if (pickable) {
    const long id = ++idCounter_;
    if (id > bits_.maxId())
      throw std::runtime_error("picking: the scene has more than " + std::to_string(bits_.maxId()) +
                               " pickable shapes, more than this framebuffer's " + std::to_string(bits_.r) + "/" +
                               std::to_string(bits_.g) + "/" + std::to_string(bits_.b) + " colour bits can number");
    // The shape's parent is the nearest transform node on the stack: remember the whole path to it.
    SgPath path;
    path.reserve(nodeStack_.size());
    for (const auto& n : nodeStack_) path.push_back(std::static_pointer_cast<SgTransformNode>(n));
    addToMap(id, path);
    idColor = idToColor(id, bits_);
  }
  const ShaderState& ss = drawer_.getCurSS();
  glUniform3f(ss.h_uIdColor, static_cast<float>(idColor[0]), static_cast<float>(idColor[1]),
              static_cast<float>(idColor[2]));
  return drawer_.visit(node);  // draws once; postVisit below draws nothing
}

bool Picker::postVisit(SgShapeNode& node) { return drawer_.postVisit(node); }

void Picker::addToMap(long id, const SgPath& path) {
  if (static_cast<long>(idToPath_.size()) < id) idToPath_.resize(static_cast<size_t>(id));
  idToPath_[static_cast<size_t>(id - 1)] = path;
}

const SgPath* Picker::find(long id) const {
  if (id < 1 || id > static_cast<long>(idToPath_.size())) return nullptr;
  return &idToPath_[static_cast<size_t>(id - 1)];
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
  const SgPath* path = find(colorToId(pixel, bits_));
  if (!path || path->empty()) return {};
  PickResult result;
  result.node = std::dynamic_pointer_cast<SgRbtNode>(path->back());
  if (result.node) result.path = *path;  // a shape under the root itself activates nothing
  return result;
}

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

}  // namespace

PickResult pickWithIdPass(SgTransformNode& root, const RigTForm& invEyeRbt, const ShaderState& pickSS, int x,
                          int y, int framebufferWidth, int framebufferHeight, const PickOptions& options) {
  if (x < 0 || y < 0 || x >= framebufferWidth || y >= framebufferHeight) return {};
  const ColorBits bits = queryColorBits();
  PickStateGuard guard;
  guard.prepare();
  if (options.scissor) {
    glEnable(GL_SCISSOR_TEST);  // glClear and the draws below touch only the clicked pixel
    glScissor(x, y, 1, 1);
  } else {
    glDisable(GL_SCISSOR_TEST);
  }
  glClearColor(0, 0, 0, 0);  // ID 0: nothing
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  Picker picker(invEyeRbt, pickSS, bits);
  root.accept(picker);
  glFlush();  // no swap: the ID image is never shown
  return picker.getRbtNodeAtXY(x, y);
}

namespace {

struct Ray {
  Cvec3 origin, direction;
};

// Möller–Trumbore; returns the distance along the ray, or a negative number for a miss or a
// back-facing triangle (GL culls those, so they cannot be clicked).
double intersectFrontFace(const Ray& ray, const Cvec3& a, const Cvec3& b, const Cvec3& c) {
  const Cvec3 e1 = b - a, e2 = c - a;
  if (dot(cross(e1, e2), ray.direction) >= 0) return -1;  // back-facing or edge-on
  const Cvec3 p = cross(ray.direction, e2);
  const double det = dot(e1, p);
  const Cvec3 s = ray.origin - a;
  const double u = dot(s, p) / det;
  if (u < 0 || u > 1) return -1;
  const Cvec3 q = cross(s, e1);
  const double v = dot(ray.direction, q) / det;
  if (v < 0 || u + v > 1) return -1;
  return dot(e2, q) / det;
}

}  // namespace

PickResult pickWithRay(const std::shared_ptr<SgTransformNode>& root, const RigTForm& eyeRbt,
                       const Matrix4& projection, int x, int y, int framebufferWidth, int framebufferHeight) {
  if (x < 0 || y < 0 || x >= framebufferWidth || y >= framebufferHeight) return {};
  // Eye space: the ray starts at the eye and passes through the pixel's centre on the near plane.
  const Cvec4 ndc(2.0 * (x + 0.5) / framebufferWidth - 1.0, 2.0 * (y + 0.5) / framebufferHeight - 1.0, -1.0, 1.0);
  // (Which of NDC z = -1 / +1 is the near plane depends on the projection; only the depth range matters.)
  const Cvec4 nearPoint = inv(projection) * ndc;
  const Cvec3 throughNear = Cvec3(nearPoint) / nearPoint[3];
  const Ray ray{Cvec3(), throughNear / -throughNear[2]};  // direction scaled so that t = -z (depth)
  // What the projection keeps: depths between the near and far planes.
  const Cvec4 farPoint = inv(projection) * Cvec4(ndc[0], ndc[1], 1.0, 1.0);
  const double depthA = -throughNear[2], depthB = -farPoint[2] / farPoint[3];
  const double nearDepth = std::min(depthA, depthB), farDepth = std::max(depthA, depthB);

  const RigTForm invEye = inv(eyeRbt);
  double best = std::numeric_limits<double>::infinity();
  const SgPath* bestPath = nullptr;
  bool bestPickable = false;
  const auto visits = listPaths(root);
  for (const auto& visit : visits) {
    const auto* shape = dynamic_cast<const MyShapeNode*>(visit.shape.get());
    if (!shape) continue;
    const Matrix4 toEye = rigTFormToMatrix(invEye * accumRbt(visit.path)) * shape->getAffineMatrix();
    const Mesh& mesh = shape->getGeometry()->mesh();
    std::vector<Cvec3> eyePositions;
    eyePositions.reserve(mesh.vertices.size());
    for (const auto& v : mesh.vertices) eyePositions.push_back(Cvec3(toEye * Cvec4(v.p[0], v.p[1], v.p[2], 1.0)));
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
      const double t = intersectFrontFace(ray, eyePositions[mesh.indices[i]], eyePositions[mesh.indices[i + 1]],
                                          eyePositions[mesh.indices[i + 2]]);
      if (t >= nearDepth && t <= farDepth && t < best) {
        best = t;
        bestPath = &visit.path;
        bestPickable = shape->isPickable();
      }
    }
  }
  if (!bestPath || !bestPickable) return {};
  PickResult result;
  result.node = std::dynamic_pointer_cast<SgRbtNode>(bestPath->back());
  if (result.node) result.path = *bestPath;
  return result;
}
