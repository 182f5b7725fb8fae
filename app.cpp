// The app's event handlers and frames (see app.h): drawing through the Drawer, picking through
// the Picker, and Task 3's manipulation of any node relative to the eye.
#include "app.h"

#include <algorithm>
#include <ostream>
#include <stdexcept>
#include <unordered_set>

#include "arcball.h"
#include "files/image.h"
#include "raypick.h"

namespace {
const double kNear = -0.1, kFar = -50.0;  // eye looks down -z
const double kEgoTranslateScale = 0.01;   // eye-space units per pixel where no depth applies
const Cvec3 kArcballColor(0.85, 0.85, 0.85);

// writePngNoOverwrite's pattern for `s` in folder dir ("" = the working directory); a '%' in the
// folder's name is doubled so that it stays a literal.
std::string screenshotPattern(const std::string& dir) {
  std::string pattern;
  for (char c : dir) pattern += c == '%' ? std::string("%%") : std::string(1, c);
  if (!pattern.empty() && pattern.back() != '/') pattern += '/';
  return pattern + "screenshot-%04d.png";
}
// Every SgRbtNode at or below root once (a shared subtree is listed once), with its RBT now.
class RbtCollector : public SgNodeVisitor {
public:
  bool visit(SgTransformNode& node) override {
    if (auto* rbtNode = dynamic_cast<SgRbtNode*>(&node); rbtNode && seen_.insert(rbtNode).second)
      rbts.emplace_back(std::static_pointer_cast<SgRbtNode>(rbtNode->shared_from_this()), rbtNode->getRbt());
    return true;
  }
  RbtAssignment rbts;

private:
  std::unordered_set<const SgRbtNode*> seen_;
};
}  // namespace

App::App(const AppOptions& options, std::ostream& out)
    : options_(options),
      out_(out),
      scene_(makeScene(options.robots)),
      windowWidth_(options.width),
      windowHeight_(options.height),
      framebufferWidth_(options.width),
      framebufferHeight_(options.height) {
  if (options.width < 1 || options.height < 1)
    throw std::invalid_argument("window size must be at least 1x1, got " + std::to_string(options.width) + "x" +
                                std::to_string(options.height));
  eyes_.push_back(scene_.sky);
  for (const auto& robot : scene_.robots) eyes_.push_back(robot);
  eyePath_ = findPath(scene_.world, eyeNode());
  RbtCollector robots;
  for (const auto& robot : scene_.robots) robot->accept(robots);
  startingRobots_ = std::move(robots.rbts);
}

App::~App() = default;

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
  const Cvec4 nearClip = projection() * Cvec4(0, 0, kNear, 1);
  const bool nearIsMinusOne = nearClip[2] / nearClip[3] < 0;
  glClearDepth(nearIsMinusOne ? 1.0 : 0.0);
  glDepthFunc(nearIsMinusOne ? GL_LESS : GL_GREATER);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  checkGlErrors("initGL");
}

// ---------------------------------------------------------------- state

std::shared_ptr<SgRbtNode> App::pickedNode() const {
  return pickedPath_.empty() ? nullptr : std::dynamic_pointer_cast<SgRbtNode>(pickedPath_.back());
}

std::shared_ptr<SgRbtNode> App::manipulatedNode() const {
  auto picked = pickedNode();
  return picked ? picked : eyeNode();
}

double App::fovY() const { return frustumFovY(std::max(1, framebufferWidth_), std::max(1, framebufferHeight_)); }

Matrix4 App::projection() const {
  const double aspect = static_cast<double>(std::max(1, framebufferWidth_)) / std::max(1, framebufferHeight_);
  return Matrix4::makeProjection(fovY(), aspect, kNear, kFar);
}

std::string App::title() const {
  std::string t = "Robots and Part Picking | eye: " + eyeNode()->getName() + " | manipulating: " +
                  manipulatedNode()->getName();
  if (!pickedNode() && eyeNode() == scene_.sky) t += worldSky_ ? " (world-sky)" : " (sky-sky)";
  if (pickingMode_) t += " | picking: click a part";
  if (idView_ != IdView::Off) t += " | ID view: " + underCursorText();
  return t;
}

std::string App::underCursorText() const {
  if (!cursorKnown_) return "move the mouse over the frame";
  const Cvec2 p = toFramebuffer(cursorX_, cursorY_);
  if (p[0] < 0 || p[1] < 0 || p[0] >= framebufferWidth_ || p[1] >= framebufferHeight_)
    return "the mouse is outside the window";
  const long id = underCursor_.id;
  if (id == 0) return "ID 0: nothing (background or ground)";
  // The colour the pass writes: channel levels k of 2^bits - 1 (on 8 bits, the bytes read back).
  const Cvec3 c = Picker::idToColor(id, idBits_);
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
         (underCursor_.node ? underCursor_.node->getName() : std::string("no node"));
}

std::string App::helpText() {
  return "Keys:\n"
         "  Esc    quit\n"
         "  h      this help\n"
         "  s      screenshot of the current frame (screenshot-NNNN.png, never overwrites)\n"
         "  f      toggle the fragment shader: diffuse-lit / solid colour\n"
         "  v      cycle the eye: sky camera -> robot1 -> robot2 -> sky camera\n"
         "  m      with the sky camera as eye and nothing picked: world-sky (orbit) / sky-sky (ego)\n"
         "  p      picking: the next left click picks a part (background or ground: the eye)\n"
         "  a      show / hide the arcball\n"
         "  c      ID view: the picker's ID frame (raw, then brightened, then off); the title names the ID\n"
         "         and the part under the mouse\n"
         "  t      axis triads, x red, y green, z blue: C(l) of the part that moves (thick), its parent's C(s)\n"
         "         (thin), A = (C(l))_T (C(e))_R (long, dashed), the eye's C(e) (lower-left corner)\n"
         "  r      reset every robot to the starting scene (undoable)\n"
         "  Ctrl-Z undo the last change to the pose (a drag, r, Ctrl-O); Ctrl-Y redo it\n"
         "  Ctrl-S save the pose as pose-NNNN.json (never overwrites); Ctrl-O load the last saved\n"
         "Mouse (moves the picked part, or the eye when nothing is picked):\n"
         "  left drag                           rotate (arcball about the part's joint: twice the\n"
         "                                      angle between the two points on the ball)\n"
         "  right drag                          translate in the eye's x/y\n"
         "  middle, left+right or space+left    translate along the eye's z\n"
         "A robot's eye looks along its -z, away from the sky camera: the first view from a robot\n"
         "shows sky and ground only (turn it with a left drag to see the other robot).\n";
}

// The course's conventions (docs/course.md): a picked part other than the eye moves about A; with nothing picked the sky
// camera orbits the world origin in world-sky mode; everything else (a robot eye with nothing
// picked, the picked node being the eye itself, sky-sky mode) is ego motion.
App::Frame App::manipulationFrame() const {
  if (const auto picked = pickedNode()) return picked == eyeNode() ? Frame::Ego : Frame::Object;
  if (eyeNode() == scene_.sky && worldSky_) return Frame::WorldSky;
  return Frame::Ego;
}

bool App::arcballInUse() const { return manipulationFrame() != Frame::Ego; }

App::ManipulationFrames App::manipulationFrames() const {
  const Frame frame = manipulationFrame();
  const SgPath& path = frame == Frame::Object ? pickedPath_ : eyePath_;  // world .. l
  const RigTForm eye = eyeRbt();
  ManipulationFrames f;
  // TASK 3 BEGIN: C(l), C(s) and the auxiliary frame A
  f.l = getPathAccumRbt(path);     // getPathAccumRbt(world, l), along the path that was picked
  f.s = getPathAccumRbt(path, 1);  // getPathAccumRbt(world, l, 1)
  switch (frame) {
    case Frame::Object: f.a = transFact(f.l) * linFact(eye); break;  // A = (C(l))_T (C(e))_R
    case Frame::WorldSky: f.a = linFact(eye); break;                // the world's origin, the eye's axes
    case Frame::Ego: f.a = eye; break;
  }
  // TASK 3 STARTER
//|   // TODO(Task 3): "you can get C(s) by calling getPathAccumRbt(g_world, l, 1)", and C(l) with
//|   // getPathAccumRbt(g_world, l). Here `path` runs from the world to l (a pick keeps its path), so
//|   // write f.l = getPathAccumRbt(path) and f.s = getPathAccumRbt(path, 1): the same accumulator,
//|   // along the path that was clicked (scenegraph.h). Then "compute A = (C(l))_T (C(e))_R, where l
//|   // is the [picked] frame and e is the eye frame" (C(e) is eye). With nothing picked, the sky
//|   // camera's world-sky orbit is about the world origin with the eye's axes, A = (C(e))_R, and ego
//|   // motion (sky-sky, or a robot's eye) is in the eye's own frame, A = C(e).
//|   (void)path;
//|   (void)eye;
  // TASK 3 END
  return f;
}

bool App::translatingZ() const { return middleDown_ || (leftDown_ && rightDown_) || (leftDown_ && spaceDown_); }

double App::translateScale() const {
  const Cvec3 center = Cvec3(viewRbt() * Cvec4(arcballCenterWorld(), 1.0));
  if (manipulationFrame() == Frame::Ego || center[2] > -kEpsilon) return kEgoTranslateScale;
  return getScreenToEyeScale(center[2], fovY(), framebufferHeight_);
}

void App::retakeDragScale() {
  if (dragScale_ && framebufferHeight_ > 0) dragScale_ = translateScale();
}

Cvec3 App::arcballCenterWorld() const {
  return manipulationFrame() == Frame::Object ? manipulationFrames().l.getTranslation() : Cvec3();  // C(l)'s origin
}

// ---------------------------------------------------------------- drawing

RigTForm App::eyeRbt() const {
  // TASK 3 BEGIN: viewing from any node: C(eye) from the accumulator
  return getPathAccumRbt(eyePath_);  // getPathAccumRbt(world, eye): eyePath_ is findPath's path to it
  // TASK 3 STARTER
//|   // TODO(Task 3): "RigTForm eyeRbt = getPathAccumRbt(g_world, g_skyNode) ... you can use the
//|   // frame associated with any transform node as the eye frame". eyePath_ is the path from the
//|   // world to the eye (cycleEye keeps it), so write getPathAccumRbt(eyePath_), the same accumulator
//|   // along that path (scenegraph.h). Until then the eye's own RBT stands in (right for an eye
//|   // whose parent is the world).
//|   return eyeNode()->getRbt();
  // TASK 3 END
}

RigTForm App::viewRbt() const {
  // TASK 1 BEGIN: the eye's inverse, what the Drawer starts from
  return inv(eyeRbt());
  // TASK 1 STARTER
//|   // TODO(Task 1): "you still need to get invEyeRbt from the current eye": inv(C(eye)).
//|   return RigTForm();
  // TASK 1 END
}

void App::drawScene(const ShaderState& ss) {
  glUseProgram(ss.program);
  sendProjectionMatrix(ss, projection());
  const RigTForm invEye = viewRbt();
  const Cvec3 light1 = Cvec3(invEye * Cvec4(kLight1, 1.0)), light2 = Cvec3(invEye * Cvec4(kLight2, 1.0));
  glUniform3f(ss.h_uLight, static_cast<float>(light1[0]), static_cast<float>(light1[1]), static_cast<float>(light1[2]));
  glUniform3f(ss.h_uLight2, static_cast<float>(light2[0]), static_cast<float>(light2[1]), static_cast<float>(light2[2]));
  // TASK 1 BEGIN: draw the scene graph with a Drawer
  Drawer drawer(invEye, ss, &pickedPath_);
  scene_.world->accept(drawer);
  // TASK 1 STARTER
//|   // TODO(Task 1): "Replace the code for drawing the ground and the two cubes with
//|   //   Drawer drawer(invEyeRbt, curSS); g_world->accept(drawer);"
//|   // (here the eye is invEye, curSS is ss and g_world is scene_.world; pass &pickedPath_ as the
//|   // Drawer's third argument to draw the picked part brighter).
  // TASK 1 END
}

void App::drawArcball(const ShaderState& ss) {
  const Cvec3 center = Cvec3(viewRbt() * Cvec4(arcballCenterWorld(), 1.0));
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
  drawScene(ss);
  if (showArcball_ && arcballInUse()) drawArcball(ss);
  if (showTriads_) drawTriads();
}

// The ID pass over the whole frame, through the picker's own code (drawIdFrame): what a click at
// any pixel reads. Brightened reads it back, decodes each pixel and shows its ID's bright colour.
void App::drawIdView() {
  usePickShader();
  const bool brighten = idView_ == IdView::Brightened && canShowBrightenedIds();
  std::vector<long> ids;
  drawIdFrame(*scene_.world, viewRbt(), *shaders_->pick, [&](const Picker& picker) {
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
  const RigTForm invEye = viewRbt();
  const double cornerPixel = getScreenToEyeScale(-1.0, fovY(), framebufferHeight_);
  const Cvec3 corner((kEyeTriadInset - (framebufferWidth_ - 1) / 2.0) * cornerPixel,
                     (kEyeTriadInset - (framebufferHeight_ - 1) / 2.0) * cornerPixel, -1.0);
  const std::pair<RigTForm, const TriadLook*> triads[] = {
      {invEye * f.s, &kParentTriad}, {invEye * f.l, &kPartTriad}, {invEye * f.a, &kAuxiliaryTriad},
      {RigTForm(corner), &kEyeTriad}};
  for (const bool outline : {true, false})
    for (const auto& [frameInEye, look] : triads) {
      const double z = frameInEye.getTranslation()[2];
      if (z >= kNear) continue;
      drawTriad(ss, *scene_.cube, frameInEye, getScreenToEyeScale(z, fovY(), framebufferHeight_), *look, outline);
    }
}

std::string App::saveScreenshot(const std::string& path) {
  if (!shaders_) throw std::runtime_error("screenshot: no GL context (initGL was not called)");
  if (framebufferWidth_ < 1 || framebufferHeight_ < 1)
    throw std::runtime_error("screenshot: the window is " + std::to_string(windowWidth_) + "x" +
                             std::to_string(windowHeight_) + ", nothing to save");
  display();
  const Image image = readFramebuffer(framebufferWidth_, framebufferHeight_);
  if (path.empty()) return writePngNoOverwrite(screenshotPattern(options_.screenshotDir), image);
  writePngAtomic(path, image);
  return path;
}

// ---------------------------------------------------------------- picking

PickResult App::pick(PickMethod method, int x, int y) {
  const Cvec2 p = toFramebuffer(x, y);
  const int px = static_cast<int>(p[0]), py = static_cast<int>(p[1]);
  if (px < 0 || py < 0 || px >= framebufferWidth_ || py >= framebufferHeight_) return {};
  if (method == PickMethod::Ray || !shaders_)
    return pickWithRay(scene_.world, eyeRbt(), projection(), px, py, framebufferWidth_, framebufferHeight_);
  usePickShader();
  PickOptions options;
  options.cullToRay = true;  // same answer (tests/test_pick_cull.cpp), a fraction of the vertex work
  return pickWithIdPass(*scene_.world, viewRbt(), *shaders_->pick, px, py, framebufferWidth_, framebufferHeight_,
                        options);
}

void App::usePickShader() {
  glViewport(0, 0, framebufferWidth_, framebufferHeight_);
  glUseProgram(shaders_->pick->program);
  sendProjectionMatrix(*shaders_->pick, projection());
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

PickResult App::pickAt(int x, int y) {
  const Cvec2 p = toFramebuffer(x, y);
  if (p[0] < 0 || p[1] < 0 || p[0] >= framebufferWidth_ || p[1] >= framebufferHeight_) return {};  // ignored
  const PickResult result = pick(options_.pickMethod, x, y);
  setPicked(result);
  return result;
}

void App::setPicked(const PickResult& result) {
  pickedPath_ = result.path;
  pickingMode_ = false;
  if (result) out_ << "picked: " << result.node->getName() << '\n';
  else out_ << "picked: none (eye: " << eyeNode()->getName() << ")\n";
  out_.flush();
}

// ---------------------------------------------------------------- events

void App::reshape(int windowWidth, int windowHeight, int framebufferWidth, int framebufferHeight) {
  windowWidth_ = std::max(0, windowWidth);
  windowHeight_ = std::max(0, windowHeight);
  framebufferWidth_ = framebufferWidth < 0 ? windowWidth_ : framebufferWidth;
  framebufferHeight_ = framebufferHeight < 0 ? windowHeight_ : framebufferHeight;
  updateUnderCursor();
  retakeDragScale();
}

Cvec2 App::toFramebuffer(int x, int y) const {
  if (windowWidth_ < 1 || windowHeight_ < 1) return Cvec2(-1, -1);
  // Clamp far-off coordinates (a drag that left the window) so one event cannot fling a node away.
  const long cx = std::clamp<long>(x, -4L * windowWidth_, 5L * windowWidth_);
  const long cy = std::clamp<long>(y, -4L * windowHeight_, 5L * windowHeight_);
  const double sx = static_cast<double>(framebufferWidth_) / windowWidth_;
  const double sy = static_cast<double>(framebufferHeight_) / windowHeight_;
  const double fx = std::floor((static_cast<double>(cx) + 0.5) * sx);
  const double fyTop = std::floor((static_cast<double>(cy) + 0.5) * sy);
  return Cvec2(fx, framebufferHeight_ - 1 - fyTop);  // y_gl = height - y - 1
}

KeyAction App::keyboard(unsigned char key) {
  KeyAction action = KeyAction::None;
  switch (key) {
    case 27:
      return KeyAction::Quit;
    case 'h':
      out_ << helpText();
      break;
    case 's': {
      const std::string path = saveScreenshot();  // first: a failure prints no half line
      out_ << "screenshot: " << path << '\n';
      break;
    }
    case 'f':
      activeShader_ = 1 - activeShader_;
      out_ << "fragment shader: " << (activeShader_ == 0 ? "diffuse" : "solid") << '\n';
      break;
    case 'v':
      cycleEye();
      retakeDragScale();
      out_ << "eye: " << eyeNode()->getName() << '\n';
      break;
    case 'm':
      if (eyeNode() == scene_.sky && manipulatedNode() == scene_.sky) {
        worldSky_ = !worldSky_;
        retakeDragScale();
        out_ << "sky camera frame: " << (worldSky_ ? "world-sky (orbit about the world origin)" : "sky-sky (ego motion)")
             << '\n';
      } else {
        out_ << "m: only while the sky camera is the eye and is being manipulated (press p and click the "
                "background)\n";
      }
      break;
    case 'p':
      pickingMode_ = true;
      out_ << "picking: left-click a part\n";
      break;
    case 'a':
      showArcball_ = !showArcball_;
      out_ << "arcball: " << (showArcball_ ? "shown" : "hidden") << '\n';
      break;
    case 'c':
      cycleIdView();
      break;
    case 't':
      showTriads_ = !showTriads_;
      out_ << "triads: " << (showTriads_ ? "shown (h tells which is which)" : "hidden") << '\n';
      break;
    case ' ':
      spaceDown_ = true;
      break;
    default:
      action = poseKey(key);
      break;
  }
  updateUnderCursor();  // the key may have changed what is under the cursor (v, c)
  out_.flush();
  return action;
}

KeyAction App::poseKey(unsigned char key) {
  switch (key) {
    case kKeyReset:
      if (resetRobots() > 0) out_ << "reset: every robot as in the starting scene\n";
      else out_ << "reset: every robot is already as in the starting scene\n";
      break;
    case kKeyUndo:
      printStep("undo", undo());
      break;
    case kKeyRedo:
      printStep("redo", redo());
      break;
    case kKeySavePose:
      return KeyAction::SavePose;
    case kKeyLoadPose:
      return KeyAction::LoadPose;
    default:
      break;
  }
  return KeyAction::None;
}

void App::keyboardUp(unsigned char key) {
  if (key == ' ') spaceDown_ = false;
}

void App::cycleEye() {
  // TASK 3 BEGIN: viewing from any node: v cycles the eye
  eyeIndex_ = (eyeIndex_ + 1) % eyes_.size();
  eyePath_ = findPath(scene_.world, eyeNode());
  // TASK 3 STARTER
//|   // TODO(Task 3): "when 'v' is pressed, alternate between g_skyNode, g_robot1Node, and
//|   // g_robot2Node as the eye frame": eyes_ holds them in that order, eyeIndex_ is the current
//|   // one, and eyePath_ must be the path to it, findPath(scene_.world, eyeNode()).
  // TASK 3 END
}

bool App::canBeEye(const std::string& name) const {
  for (const auto& eye : eyes_)
    if (eye->getName() == name) return true;
  return false;
}

void App::setEye(const std::string& name) {
  for (size_t i = 0; i < eyes_.size(); ++i) {
    if (eyes_[i]->getName() != name) continue;
    eyeIndex_ = i;
    eyePath_ = findPath(scene_.world, eyeNode());
    retakeDragScale();
    return;
  }
  throw std::invalid_argument("setEye: '" + name + "' is not the sky or a robot");
}

void App::mouse(MouseButton button, bool pressed, int x, int y) {
  // An empty (minimised) window has no pixel to press on: such a press starts no drag, which would
  // otherwise begin at a made-up point and jump when the window comes back. Releases still count.
  if (pressed && (framebufferWidth_ < 1 || framebufferHeight_ < 1)) return;
  const Cvec2 p = toFramebuffer(x, y);
  const bool inside = p[0] >= 0 && p[1] >= 0 && p[0] < framebufferWidth_ && p[1] < framebufferHeight_;
  if (pressed && button == MouseButton::Left && pickingMode_) {
    if (!inside) return;  // a click outside the window picks nothing and keeps picking mode
    pickAt(x, y);
    dragIgnored_ = true;  // this click only picks; the next drag manipulates what it picked
  }
  switch (button) {
    case MouseButton::Left: leftDown_ = pressed; break;
    case MouseButton::Middle: middleDown_ = pressed; break;
    case MouseButton::Right: rightDown_ = pressed; break;
  }
  const int down = leftDown_ + middleDown_ + rightDown_;
  if (pressed && down == 1) dragScale_ = translateScale();  // the drag starts
  if (down == 0) {  // the drag ends: what it moved is one step
    dragIgnored_ = false;
    dragScale_.reset();
    history_.commit();
  }
  lastMouse_ = p;
  setCursor(x, y);
  updateUnderCursor();
}

void App::motion(int x, int y) {
  const Cvec2 p = toFramebuffer(x, y);
  if (windowWidth_ < 1 || windowHeight_ < 1 || framebufferWidth_ < 1 || framebufferHeight_ < 1) return;
  if ((leftDown_ || middleDown_ || rightDown_) && !dragIgnored_) applyMotion(lastMouse_, p);
  lastMouse_ = p;
  setCursor(x, y);
  updateUnderCursor();
}

void App::passiveMotion(int x, int y) {
  setCursor(x, y);
  updateUnderCursor();
}

void App::applyMotion(const Cvec2& from, const Cvec2& to) {
  const double dx = to[0] - from[0], dy = to[1] - from[1];
  if (dx == 0 && dy == 0) return;
  const bool translateZ = middleDown_ || (leftDown_ && rightDown_) || (leftDown_ && spaceDown_);
  const bool rotate = leftDown_ && !translateZ;
  const bool translateXY = rightDown_ && !translateZ;

  const Frame frame = manipulationFrame();
  const RigTForm eye = eyeRbt();
  const Cvec3 center = Cvec3(inv(eye) * Cvec4(arcballCenterWorld(), 1.0));  // eye space
  const bool centerInFront = frame != Frame::Ego && center[2] < -kEpsilon;
  // Translation follows the mouse at the depth of what moves when the drag began.
  const double scale = dragScale_.value_or(translateScale());

  RigTForm m;  // the motion, expressed in the eye's axes
  if (rotate) {
    if (frame == Frame::Ego) {
      m = RigTForm(Quat::makeXRotation(-dy) * Quat::makeYRotation(dx));
    } else {
      if (!centerInFront) return;  // an arcball behind the eye turns nothing
      const Cvec2 c = getScreenSpaceCoord(center, projection(), framebufferWidth_, framebufferHeight_);
      const double radius = arcballScreenRadius(framebufferWidth_, framebufferHeight_);
      m = RigTForm(arcballRotation(arcballSpherePoint(from, c, radius), arcballSpherePoint(to, c, radius)));
    }
  } else if (translateXY) {
    m = RigTForm(Cvec3(dx, dy, 0) * scale);
  } else if (translateZ) {
    m = RigTForm(Cvec3(0, 0, -dy) * scale);
  } else {
    return;
  }

  // Task 3: M is applied about the auxiliary frame A, expressed in the parent's frame s, to the RBT
  // L that the node stores relative to s: A_s = inv(C(s)) A, L <- A_s M inv(A_s) L. The world-sky
  // orbit is inverted so that the scene follows the mouse, an ego rotation so that dragging right
  // turns the head right.
  // TASK 3 BEGIN: manipulating any node: A_s and doMtoOwrtA
  if (frame == Frame::WorldSky || (frame == Frame::Ego && rotate)) m = inv(m);
  const ManipulationFrames f = manipulationFrames();
  const auto node = manipulatedNode();
  history_.noteBeforeChange(node);
  node->setRbt(doMtoOwrtA(m, node->getRbt(), inv(f.s) * f.a));
  // TASK 3 STARTER
//|   // TODO(Task 3): "calculate a matrix A_s from A, such that a = s A_s. Then you can call
//|   // L = doMtoOwrtA(M, L, A_s)": the node is manipulatedNode(), whose RBT is L; manipulationFrames()
//|   // gives C(s) (f.s) and A (f.a). The world-sky orbit applies inv(M), so that the scene follows
//|   // the mouse, and so does an ego rotation (you turn your head). Call
//|   // history_.noteBeforeChange(node) before setting the RBT, so that Ctrl-Z can undo it.
//|   (void)m;
  // TASK 3 END
}

// ---------------------------------------------------------------- the pose's history

void App::endDragForPoseChange() {
  history_.commit();
  if (leftDown_ || middleDown_ || rightDown_) dragIgnored_ = true;
}

size_t App::setRbts(const RbtAssignment& rbts) {
  endDragForPoseChange();
  size_t changed = 0;
  for (const auto& [node, rbt] : rbts) {
    if (identicalRbt(node->getRbt(), rbt)) continue;
    history_.noteBeforeChange(node);
    node->setRbt(rbt);
    ++changed;
  }
  history_.commit();
  if (changed > 0) updateUnderCursor();
  return changed;
}

size_t App::resetRobots() { return setRbts(startingRobots_); }

const PoseStep* App::undo() {
  endDragForPoseChange();
  return history_.undo();
}

const PoseStep* App::redo() {
  endDragForPoseChange();
  return history_.redo();
}

// "undo: robot1/left-elbow", "undo: 12 nodes", "undo: nothing to undo".
void App::printStep(const char* what, const PoseStep* step) {
  out_ << what << ": ";
  if (!step) out_ << "nothing to " << what;
  else if (step->size() == 1) out_ << step->front().node->getName();
  else out_ << step->size() << " nodes";
  out_ << '\n';
}
