// The ID-pass picker and the ray-cast picker (see picker.h).
#include "picker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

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
  if (culling_ && geometryShape && missesRay(*geometryShape))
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

void Picker::setCullRay(const PixelRay& ray) {
  culling_ = true;
  ray_ = ray;
}

// A point p of the shape drawn at the pixel has depth s in the sphere's depth range [d - r, d + r]
// and lies within footprint(s) of the centre ray, so the sphere's centre is within r +
// footprint(|d| + r) of the ray's line. Farther than that (with a factor 2 of slack for the
// rasteriser's float and sub-pixel snapping), the shape cannot reach the pixel.
bool Picker::missesRay(const MyShapeNode& shape) {
  const Geometry* geometry = shape.getGeometry().get();
  if (geometry->mesh().vertices.empty()) return true;  // nothing to draw
  auto found = meshBounds_.find(geometry);
  if (found == meshBounds_.end()) {
    // Object-space sphere: centred on the vertices' bounding box, through the farthest vertex.
    const auto& vertices = geometry->mesh().vertices;
    Cvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const auto& v : vertices)
      for (int i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], static_cast<double>(v.p[i]));
        hi[i] = std::max(hi[i], static_cast<double>(v.p[i]));
      }
    Sphere sphere;
    sphere.center = (lo + hi) * 0.5;
    for (const auto& v : vertices)
      sphere.radius = std::max(sphere.radius, norm(Cvec3(v.p[0], v.p[1], v.p[2]) - sphere.center));
    found = meshBounds_.emplace(geometry, sphere).first;
  }
  const Sphere& objectSphere = found->second;
  // To eye space: the affine matrix A may scale, the accumulated RBT does not. |A v| <= |A|_F |v|
  // (Frobenius norm of A's linear part) bounds how far A stretches any radius.
  const Matrix4 affine = shape.getAffineMatrix();
  double frobenius2 = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) frobenius2 += affine(i, j) * affine(i, j);
  const double radius = objectSphere.radius * std::sqrt(frobenius2);
  const Cvec3 center = Cvec3(drawer_.getAccumRbt() * (affine * Cvec4(objectSphere.center, 1.0)));

  const Cvec3 w = center - ray_.origin;
  const double along = dot(w, ray_.direction) / norm2(ray_.direction);
  const double distance = norm(w - ray_.direction * along);
  const double depth = std::fabs(center[2]) + radius;  // |s| <= |d| + r for every point of the sphere
  const double footprint = ray_.footprintAtEye + depth * ray_.footprintPerDepth;
  return distance > radius + 2.0 * footprint;
}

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

// The eye-space point that framebuffer position (px, py) and NDC depth ndcZ unproject to.
Cvec3 unproject(const Matrix4& invProjection, const GLint viewport[4], double px, double py, double ndcZ) {
  const Cvec4 ndc(2.0 * (px - viewport[0]) / viewport[2] - 1.0, 2.0 * (py - viewport[1]) / viewport[3] - 1.0, ndcZ,
                  1.0);
  const Cvec4 eye = invProjection * ndc;
  return Cvec3(eye) / eye[3];
}

// The rays through pixel (x, y)'s centre and corners, written as origin (z = 0) + depth * direction.
PixelRay pixelRay(const ShaderState& pickSS, int x, int y) {
  GLfloat m[16];
  glGetUniformfv(pickSS.program, pickSS.h_uProjMatrix, m);  // exactly what the pass projects with
  const Matrix4 invProjection = inv(Matrix4().readFromColumnMajorMatrix(m));
  GLint viewport[4] = {0, 0, 1, 1};
  glGetIntegerv(GL_VIEWPORT, viewport);
  auto rayThrough = [&](double px, double py) {
    const Cvec3 a = unproject(invProjection, viewport, px, py, -1.0);
    const Cvec3 b = unproject(invProjection, viewport, px, py, 1.0);
    PixelRay ray;
    ray.direction = (b - a) / (a[2] - b[2]);  // z component -1: one unit of depth per unit of s
    ray.origin = a + ray.direction * a[2];    // back (or forward) along the ray to z = 0
    return ray;
  };
  PixelRay ray = rayThrough(x + 0.5, y + 0.5);
  // A pixel's rays at one depth form a parallelogram; its farthest points from the centre are corners,
  // and opposite corners are equally far, so two corners suffice.
  for (const PixelRay& corner : {rayThrough(x, y), rayThrough(x + 1.0, y)}) {
    ray.footprintAtEye = std::max(ray.footprintAtEye, norm(corner.origin - ray.origin));
    ray.footprintPerDepth = std::max(ray.footprintPerDepth, norm(corner.direction - ray.direction));
  }
  return ray;
}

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
  if (pixel && options.cullToRay && pickSS.h_uProjMatrix >= 0) picker.setCullRay(pixelRay(pickSS, pixel[0], pixel[1]));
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
  long id = 0, bestId = 0;  // numbered as the Picker numbers them: pickable shapes in traversal order
  const auto visits = listPaths(root);
  for (const auto& visit : visits) {
    if (!visit.shape) continue;
    const auto* shape = dynamic_cast<const MyShapeNode*>(visit.shape.get());
    if (!shape || shape->isPickable()) ++id;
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
        bestId = bestPickable ? id : 0;
      }
    }
  }
  if (!bestPath || !bestPickable) return {};
  PickResult result;
  result.id = bestId;
  result.node = std::dynamic_pointer_cast<SgRbtNode>(bestPath->back());
  if (result.node) result.path = *bestPath;
  return result;
}
