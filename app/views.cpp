// The teaching views (see app/views.h): the brightened ID frame through a texture and a framebuffer
// blit, and triads as thin boxes of the unit cube drawn with the solid shader (core profiles have
// no wide lines). Then the App's side of them, given code beyond the course: the keys c and t, the
// title, the picked part's tint, and the screenshot (s). Last, the frame itself (given code of the
// course's asst4.cpp): the projection, the shaders, initGL, display and the arcball.
#include "app/views.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <stdexcept>

#include "app/app.h"
#include "arcball.h"
#include "app/files/image.h"

namespace {
const Cvec3 kArcballColor(0.85, 0.85, 0.85);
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
      id = decodeIdColor(PackedPixel{pixel[0], pixel[1], pixel[2]}, picker.colorBits());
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

// ---------------------------------------------------------------- the App's views

namespace {
// writePngNoOverwrite's pattern for `s` in folder dir ("" = the working directory); a '%' in the
// folder's name is doubled so that it stays a literal.
std::string screenshotPattern(const std::string& dir) {
  std::string pattern;
  for (char c : dir) pattern += c == '%' ? std::string("%%") : std::string(1, c);
  if (!pattern.empty() && pattern.back() != '/') pattern += '/';
  return pattern + "screenshot-%04d.png";
}
}  // namespace

// t
void App::toggleTriads() {
  showTriads_ = !showTriads_;
  if (showTriads_)
    out_ << "triads: shown (" << keyName(keyFor(KeyCommand::Help)) << " tells which is which)\n";
  else
    out_ << "triads: hidden\n";
}

std::string App::title() const {
  std::string t =
      "Robots and Part Picking | eye: " + eyeNode()->getName() + " | manipulating: " + manipulatedNode()->getName();
  if (!pickedNode() && eyeNode() == scene_.sky) t += worldSky_ ? " (world-sky)" : " (sky-sky)";
  if (pickingMode_) t += " | picking: click a part";
  if (idView_ != IdView::Off) t += " | ID view: " + underCursorText();
  return t;
}

std::string App::underCursorText() const {
  if (!cursorKnown_) return "move the mouse over the frame";
  const Cvec2 p = toFramebuffer(cursorX_, cursorY_);
  if (!insideFramebuffer(p)) return "the mouse is outside the window";
  const long id = underCursor_.id;
  if (id == 0) return "ID 0: nothing (the background)";
  // The colour the pass writes: channel levels k of 2^bits - 1 (on 8 bits, the bytes read back).
  const Cvec3 c = encodeIdColor(id, idBits_);
  const int bits[3] = {idBits_.r, idBits_.g, idBits_.b};
  std::string levels, maxima;
  for (int i = 0; i < 3; ++i) {
    const long top = (1L << bits[i]) - 1;
    levels += (i ? ", " : "") + std::to_string(std::lround(c[i] * static_cast<double>(top)));
    maxima += (i ? ", " : "") + std::to_string(top);
  }
  const bool sameBits = bits[0] == bits[1] && bits[1] == bits[2];
  return "ID " + std::to_string(id) + " = RGB (" + levels + ")/" +
         (sameBits ? std::to_string((1L << bits[0]) - 1) : "(" + maxima + ")") + " -> " +
         (underCursor_.node ? underCursor_.node->getName() : std::string("nothing (no robot's part: the eye)"));
}

// The ID pass over the whole frame, through the picker's own code (drawIdFrame): what a click at
// any pixel reads. Brightened reads it back, decodes each pixel and shows its ID's bright colour.
void App::drawIdView() {
  usePickShader();
  const bool brighten = idView_ == IdView::Brightened && canShowBrightenedIds();
  std::vector<long> ids;
  drawIdFrame(*scene_.world, invEyeRbt(), *shaders_->pick, [&](const Picker& picker) {
    if (brighten) ids = readIdFrame(picker, framebufferWidth_, framebufferHeight_);
  });
  if (brighten) showBrightenedIds(ids, framebufferWidth_, framebufferHeight_);
}

// Over the scene (depth cleared: joints sit inside the parts they move), outlines first. C(e)'s
// origin is the viewpoint, where nothing can be seen: its axes are drawn at a point one unit in
// front of the eye, in the lower-left corner. Frames at or behind the near plane are not drawn.
void App::drawTriads() {
  const ShaderState& ss = *shaders_->solid;
  glUseProgram(ss.program);
  sendProjectionMatrix(ss, projection());
  glClear(GL_DEPTH_BUFFER_BIT);
  const ManipulationFrames f = manipulationFrames();
  const RigTForm invEye = invEyeRbt();
  const double cornerPixel = getScreenToEyeScale(-1.0, fovY(), framebufferHeight_);
  const Cvec3 corner((kEyeTriadInset - (framebufferWidth_ - 1) / 2.0) * cornerPixel,
                     (kEyeTriadInset - (framebufferHeight_ - 1) / 2.0) * cornerPixel, -1.0);
  const std::pair<RigTForm, const TriadLook*> triads[] = {{invEye * f.s, &kParentTriad},
                                                          {invEye * f.l, &kPartTriad},
                                                          {invEye * f.a, &kAuxiliaryTriad},
                                                          {RigTForm(corner), &kEyeTriad}};
  for (const bool outline : {true, false})
    for (const auto& [frameInEye, look] : triads) {
      const double z = frameInEye.getTranslation()[2];
      if (z >= kNearZ) continue;
      drawTriad(ss, *scene_.cube, frameInEye, getScreenToEyeScale(z, fovY(), framebufferHeight_), *look, outline);
    }
}

// The picked part drawn again over the frame with the highlight tint: the shapes directly under the
// picked node, at the depth the scene was drawn with (the same programs and vertices give the same
// depths, which pass an "or equal" test).
void App::drawPickedTint(const ShaderState& ss) {
  if (pickedPath_.empty()) return;
  glDepthFunc(nearIsMinusOne_ ? GL_LEQUAL : GL_GEQUAL);
  Drawer tint(invEyeRbt(), ss, &pickedPath_);
  scene_.world->accept(tint);
  glDepthFunc(nearIsMinusOne_ ? GL_LESS : GL_GREATER);
}

std::string App::saveScreenshot(const std::string& path) {
  if (!shaders_) throw std::runtime_error("screenshot: no GL context (initGL was not called)");
  if (framebufferWidth_ < 1 || framebufferHeight_ < 1)
    throw std::runtime_error("screenshot: the window is " + sizeText(windowWidth_, windowHeight_) +
                             ", nothing to save");
  display();
  const Image image = readFramebuffer(framebufferWidth_, framebufferHeight_);
  if (path.empty()) return writePngNoOverwrite(screenshotPattern(options_.screenshotDir), image);
  writePngAtomic(path, image);
  return path;
}

void App::setCursor(int x, int y) {
  cursorKnown_ = true;
  cursorX_ = x;
  cursorY_ = y;
}

void App::updateUnderCursor() {
  underCursor_ = {};
  if (idView_ == IdView::Off || !shaders_ || !cursorKnown_) return;
  idBits_ = queryColorBits();
  underCursor_ = pick(PickMethod::IdPass, cursorX_, cursorY_);  // exactly what a click there picks
}

void App::cycleIdView() {
  if (idView_ == IdView::Off) {
    idView_ = IdView::Raw;
    out_ << "ID view: raw, the colours the picker reads (small IDs are dark reds, nearly black); c again "
            "brightens them\n";
  } else if (idView_ == IdView::Raw && canShowBrightenedIds()) {
    idView_ = IdView::Brightened;
    out_ << "ID view: brightened, each ID in a colour of its own (the title keeps the raw colour)\n";
  } else {
    idView_ = IdView::Off;
    out_ << "ID view: off\n";
  }
}

void App::passiveMotion(int x, int y) {
  setCursor(x, y);
  updateUnderCursor();
}

// ---------------------------------------------------------------- the frame (the handout's display)

double App::fovY() const { return frustumFovY(std::max(1, framebufferWidth_), std::max(1, framebufferHeight_)); }

Matrix4 App::projection() const {
  const double aspect = static_cast<double>(std::max(1, framebufferWidth_)) / std::max(1, framebufferHeight_);
  return Matrix4::makeProjection(fovY(), aspect, kNearZ, kFarZ);
}

std::shared_ptr<const AppShaders> loadAppShaders(const AppOptions& options) {
  const std::string dir = options.shaderDir.empty() ? defaultShaderDir() : options.shaderDir;
  const std::string suffix = shaderSuffix(options.shaders);
  const std::string vertex = dir + "/basic-" + suffix + ".vshader";
  auto shaders = std::make_shared<AppShaders>();
  shaders->diffuse = std::make_unique<ShaderState>(vertex, dir + "/diffuse-" + suffix + ".fshader");
  shaders->solid = std::make_unique<ShaderState>(vertex, dir + "/solid-" + suffix + ".fshader");
  shaders->pick = std::make_unique<ShaderState>(vertex, dir + "/pick-" + suffix + ".fshader");
  return shaders;
}

void App::initGL(std::shared_ptr<const AppShaders> shaders) {
  shaders_ = shaders ? std::move(shaders) : loadAppShaders(options_);

  glEnable(GL_DEPTH_TEST);
  // The depth test keeps the fragment nearest the eye: find which end of NDC z the near plane
  // maps to under our projection instead of assuming it.
  const Cvec4 nearClip = projection() * Cvec4(0, 0, kNearZ, 1);
  nearIsMinusOne_ = nearClip[2] / nearClip[3] < 0;
  glClearDepth(nearIsMinusOne_ ? 1.0 : 0.0);
  glDepthFunc(nearIsMinusOne_ ? GL_LESS : GL_GREATER);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  checkGlErrors("initGL");
}

void App::display() {
  if (framebufferWidth_ < 1 || framebufferHeight_ < 1 || !shaders_) return;  // minimised, or no GL yet
  if (idView_ != IdView::Off) {
    drawIdView();  // the ID frame instead of the scene; the pass clears and sets the viewport itself
    return;
  }
  glViewport(0, 0, framebufferWidth_, framebufferHeight_);
  glClearColor(static_cast<float>(kClearColor[0]), static_cast<float>(kClearColor[1]),
               static_cast<float>(kClearColor[2]), 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const ShaderState& ss = activeShader_ == 0 ? *shaders_->diffuse : *shaders_->solid;
  drawStuff(ss);
  drawPickedTint(ss);
  if (showArcball_ && arcballInUse()) drawArcball(ss);
  if (showTriads_) drawTriads();
}

void App::drawArcball(const ShaderState& ss) {
  const Cvec3 center = arcballCenterEye();
  if (center[2] > -kEpsilon) return;  // behind the eye: nothing to draw
  // Sized in world units so that it keeps its screen radius at the centre's depth, except during a
  // z translation: then it keeps the size it had at the press and moves away or nearer with what
  // it is centred on, as the course's arcball does.
  const double screenRadius = arcballScreenRadius(framebufferWidth_, framebufferHeight_);
  const double scale = dragScale_ && translatingZ() ? *dragScale_ : translateScale();
  const double radius = scale * screenRadius;
  const Matrix4 mvm = Matrix4::makeTranslation(center) * Matrix4::makeScale(Cvec3(radius, radius, radius));
  sendModelViewNormalMatrix(ss, mvm, normalMatrix(mvm));
  sendColor(ss, kArcballColor);
  glUniform1f(ss.h_uHighlight, 0.0f);
  scene_.sphere->drawWireframe(ss);
}
