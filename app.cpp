// The app's course code (see app.h): the handout's asst4.cpp as one object. Drawing through the
// Drawer (Task 1), the eye and the manipulation of any node relative to it (Task 3), the keys and
// the mouse. What this app adds around them is given code elsewhere: the ID view, triads and
// screenshots (views.cpp), undo and reset (history.cpp), the pick pass's GL state (pick/).
#include "app.h"

#include <algorithm>
#include <ostream>
#include <stdexcept>

#include "arcball.h"
#include "crowd.h"

namespace {
const double kEgoTranslateScale = 0.01;   // eye-space units per pixel where no depth applies
const Cvec3 kArcballColor(0.85, 0.85, 0.85);
}  // namespace

App::App(const AppOptions& options, std::ostream& out)
    : options_(options),
      out_(out),
      scene_(makeCrowdScene(options.robots, options.robotParts)),
      windowWidth_(options.width),
      windowHeight_(options.height),
      framebufferWidth_(options.width),
      framebufferHeight_(options.height),
      startingRobots_(collectRbts(scene_.robots)) {
  if (options.width < 1 || options.height < 1)
    throw std::invalid_argument("window size must be at least 1x1, got " + sizeText(options.width, options.height));
  eyes_.push_back(scene_.sky);
  for (const auto& robot : scene_.robots) eyes_.push_back(robot);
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
  const Cvec4 nearClip = projection() * Cvec4(0, 0, kNearZ, 1);
  nearIsMinusOne_ = nearClip[2] / nearClip[3] < 0;
  glClearDepth(nearIsMinusOne_ ? 1.0 : 0.0);
  glDepthFunc(nearIsMinusOne_ ? GL_LESS : GL_GREATER);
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
  return Matrix4::makeProjection(fovY(), aspect, kNearZ, kFarZ);
}

std::string App::helpText() { return bindingsHelpText(); }

// ---------------------------------------------------------------- drawing (Task 1)

RigTForm App::viewRbt() const {
  // TASK 1 BEGIN: the eye's inverse, what the Drawer starts from
  return inv(eyeRbt());
  // TASK 1 STARTER
//|   // TODO(Task 1): "you still need to get invEyeRbt from the current eye". eyeRbt() is the eye's
//|   // frame, C(eye) (Task 3 makes it any node's); the Drawer needs the RBT that takes world
//|   // coordinates to the eye's coordinates.
//|   return RigTForm();
  // TASK 1 END
}

// The handout's drawStuff: the lights in eye coordinates, then the scene graph.
void App::drawScene(const ShaderState& ss) {
  glUseProgram(ss.program);
  sendProjectionMatrix(ss, projection());
  const RigTForm invEye = viewRbt();
  const Cvec3 light1 = Cvec3(invEye * Cvec4(kLight1, 1.0)), light2 = Cvec3(invEye * Cvec4(kLight2, 1.0));
  glUniform3f(ss.h_uLight, static_cast<float>(light1[0]), static_cast<float>(light1[1]), static_cast<float>(light1[2]));
  glUniform3f(ss.h_uLight2, static_cast<float>(light2[0]), static_cast<float>(light2[1]), static_cast<float>(light2[2]));
  // TASK 1 BEGIN: draw the scene graph with a Drawer
  Drawer drawer(invEye, ss);
  scene_.world->accept(drawer);
  // TASK 1 STARTER
//|   // TODO(Task 1): "Replace the code for drawing the ground and the two cubes with the following":
//|   //     Drawer drawer(invEyeRbt, curSS);
//|   //     g_world->accept(drawer);
//|   // Here the eye's inverse is invEye, the shader state is ss and g_world is scene_.world.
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
  drawPickedTint(ss);
  if (showArcball_ && arcballInUse()) drawArcball(ss);
  if (showTriads_) drawTriads();
}

// ---------------------------------------------------------------- viewing from any node (Task 3)

RigTForm App::eyeRbt() const {
  // TASK 3 BEGIN: viewing from any node: C(eye) from the accumulator
  return getPathAccumRbt(scene_.world, eyeNode());
  // TASK 3 STARTER
//|   // TODO(Task 3): "suppose you want to view from the sky camera, which is g_skyNode in the scene
//|   // graph. You can simply use RigTForm eyeRbt = getPathAccumRbt(g_world, g_skyNode); ... In fact,
//|   // you can use the frame associated with any transform node as the eye frame." The eye is
//|   // eyeNode() and g_world is scene_.world. Until then the eye's own RBT stands in.
//|   return eyeNode()->getRbt();
  // TASK 3 END
}

void App::cycleEye() {
  // TASK 3 BEGIN: viewing from any node: v cycles the eye
  eyeIndex_ = (eyeIndex_ + 1) % eyes_.size();
  // TASK 3 STARTER
//|   // TODO(Task 3): "when 'v' is pressed, you alternate between g_skyNode, g_robot1Node, and
//|   // g_robot2Node as the eye frame." eyes_ holds them in that order and eyeIndex_ says which one
//|   // is the eye (eyeNode()).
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
    retakeDragScale();
    return;
  }
  throw std::invalid_argument("setEye: '" + name + "' is not the sky or a robot");
}

// ---------------------------------------------------------------- manipulating any node (Task 3)

// The course's conventions (docs/course.md): a picked part other than the eye moves about A; with
// nothing picked the sky camera orbits the world origin in world-sky mode; everything else (a robot
// eye with nothing picked, the picked node being the eye itself, sky-sky mode) is ego motion.
App::Frame App::manipulationFrame() const {
  if (const auto picked = pickedNode()) return picked == eyeNode() ? Frame::Ego : Frame::Object;
  if (eyeNode() == scene_.sky && worldSky_) return Frame::WorldSky;
  return Frame::Ego;
}

bool App::arcballInUse() const { return manipulationFrame() != Frame::Ego; }

App::ManipulationFrames App::manipulationFrames() const {
  const Frame frame = manipulationFrame();
  const std::shared_ptr<SgRbtNode> l = manipulatedNode();
  const RigTForm eye = eyeRbt();  // C(e)
  ManipulationFrames f;
  // TASK 3 BEGIN: C(l), C(s) and the auxiliary frame A
  f.l = getPathAccumRbt(scene_.world, l);
  f.s = getPathAccumRbt(scene_.world, l, 1);
  switch (frame) {
    case Frame::Object: f.a = transFact(f.l) * linFact(eye); break;
    case Frame::WorldSky: f.a = linFact(eye); break;
    case Frame::Ego: f.a = eye; break;
  }
  // TASK 3 STARTER
//|   // TODO(Task 3): f.l is C(l), the world frame of the node l that moves, and f.s is C(s), that of
//|   // its parent s. "getPathAccumRbt(w, l) = OSL = C(l)" and "Recall that you can get C(s) by
//|   // calling getPathAccumRbt(g_world, l, 1)" (g_world is scene_.world).
//|   // f.a is the auxiliary frame the motion is applied about. For a picked part (Frame::Object):
//|   // "You will need to compute A = (C(l))_T (C(e))_R, where l is the elbow frame and e is the eye
//|   // frame" (C(e) is eye; rigtform.h has transFact and linFact). With nothing picked, as in the
//|   // quaternion assignment: the world-sky orbit (Frame::WorldSky) turns about the world's origin
//|   // with the eye's axes, and ego motion (Frame::Ego) happens in the eye's own frame.
//|   (void)frame;
//|   (void)l;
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

void App::applyMotion(const Cvec2& from, const Cvec2& to) {
  const double dx = to[0] - from[0], dy = to[1] - from[1];
  if (dx == 0 && dy == 0) return;
  const bool translateZ = translatingZ();
  const bool rotate = leftDown_ && !translateZ;
  const bool translateXY = rightDown_ && !translateZ;

  const Frame frame = manipulationFrame();
  const RigTForm eye = eyeRbt();
  const Cvec3 center = Cvec3(inv(eye) * Cvec4(arcballCenterWorld(), 1.0));  // eye space
  const bool centerInFront = frame != Frame::Ego && center[2] < -kEpsilon;
  // Translation follows the mouse at the depth of what moves when the drag began.
  const double scale = dragScale_.value_or(translateScale());

  RigTForm m;  // M, the motion, expressed in the eye's axes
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

  history_.noteBeforeChange(manipulatedNode());  // so that Ctrl-Z can undo what the region does
  // TASK 3 BEGIN: manipulating any node: A_s and doMtoOwrtA
  if (frame == Frame::WorldSky || (frame == Frame::Ego && rotate)) m = inv(m);
  const ManipulationFrames f = manipulationFrames();
  const auto node = manipulatedNode();
  node->setRbt(doMtoOwrtA(m, node->getRbt(), inv(f.s) * f.a));
  // TASK 3 STARTER
//|   // TODO(Task 3): "We would like to do M to the elbow, with respect to a, but in our
//|   // representation, we store (and wish to update) the relationship between the elbow and the
//|   // shoulder ... So you will need to calculate a matrix A_s from A, such that a = s A_s. Then you
//|   // can call L = doMtoOwrtA(M, L, A_s)." The node that moves is manipulatedNode(), L its RBT
//|   // (getRbt / setRbt); manipulationFrames() gives C(s) and A. As in the quaternion assignment,
//|   // the world-sky orbit (Frame::WorldSky) and an ego rotation (Frame::Ego with rotate) use the
//|   // inverse motion, so that the scene follows the mouse and dragging right turns the head right.
//|   (void)m;
  // TASK 3 END
}

// ---------------------------------------------------------------- picking (the handout's picker())

PickResult App::pickAt(int x, int y) {
  const Cvec2 p = toFramebuffer(x, y);
  if (p[0] < 0 || p[1] < 0 || p[0] >= framebufferWidth_ || p[1] >= framebufferHeight_) return {};  // ignored
  const PickResult result = pick(options_.pickMethod, x, y);
  setPicked(result);
  return result;
}

// "If the mouse click was not over any robot, then the eye's transform node is activated."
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

// The course's keys; the keys this app adds are addedKey's (views.cpp). Which key gives which
// command, and the help's line for it: keys.h's table.
KeyAction App::keyboard(unsigned char key) {
  const KeyCommand command = keyCommand(key);
  KeyAction action = KeyAction::None;
  switch (command) {
    case KeyCommand::Quit:
      return KeyAction::Quit;
    case KeyCommand::Help:
      out_ << helpText();
      break;
    case KeyCommand::Screenshot: {
      const std::string path = saveScreenshot();  // first: a failure prints no half line
      out_ << "screenshot: " << path << '\n';
      break;
    }
    case KeyCommand::ToggleShader:
      activeShader_ = 1 - activeShader_;
      out_ << "fragment shader: " << (activeShader_ == 0 ? "diffuse" : "solid") << '\n';
      break;
    case KeyCommand::CycleEye:
      cycleEye();
      retakeDragScale();
      out_ << "eye: " << eyeNode()->getName() << '\n';
      break;
    case KeyCommand::ToggleSkyFrame:
      if (eyeNode() == scene_.sky && manipulatedNode() == scene_.sky) {
        worldSky_ = !worldSky_;
        retakeDragScale();
        out_ << "sky camera frame: " << (worldSky_ ? "world-sky (orbit about the world origin)" : "sky-sky (ego motion)")
             << '\n';
      } else {
        out_ << keyName(key) << ": only while the sky camera is the eye and is being manipulated (press "
             << keyName(keyFor(KeyCommand::Pick)) << " and click the background)\n";
      }
      break;
    case KeyCommand::Pick:
      pickingMode_ = true;
      out_ << "picking: left-click a part\n";
      break;
    case KeyCommand::ToggleArcball:
      showArcball_ = !showArcball_;
      out_ << "arcball: " << (showArcball_ ? "shown" : "hidden") << '\n';
      break;
    case KeyCommand::MiddleButton:
      spaceDown_ = true;
      break;
    default:
      action = addedKey(command);
      break;
  }
  updateUnderCursor();  // the key may have changed what is under the cursor (v, c)
  out_.flush();
  return action;
}

void App::keyboardUp(unsigned char key) {
  if (keyCommand(key) == KeyCommand::MiddleButton) spaceDown_ = false;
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
