// App's given code beside the course's (asst4.cpp holds Tasks 1, 3 and 4): its construction, the state
// the tasks read (the picked and the manipulated node, the eyes), the click that picks (the
// handout's picker(), through app/pick/) and the event handlers: reshape, the keys and the mouse.
#include "app/app.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <stdexcept>

#include "app/crowd.h"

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

// ---------------------------------------------------------------- state

std::shared_ptr<SgRbtNode> App::pickedNode() const {
  return pickedPath_.empty() ? nullptr : std::dynamic_pointer_cast<SgRbtNode>(pickedPath_.back());
}

std::shared_ptr<SgRbtNode> App::manipulatedNode() const {
  auto picked = pickedNode();
  return picked ? picked : eyeNode();
}

std::string App::helpText() { return bindingsHelpText(); }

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

// m toggles the mode only while the sky is the eye and is manipulated, which is the case a script's
// set-up skips: it sets the mode whatever the eye and the pick are (worldSkyMode() reads it).
void App::setWorldSkyMode(bool worldSky) {
  worldSky_ = worldSky;
  retakeDragScale();
}

void App::retakeDragScale() {
  if (dragScale_ && framebufferHeight_ > 0) dragScale_ = translateScale();
}

// ---------------------------------------------------------------- picking (the handout's picker())

PickResult App::pickAt(int x, int y) {
  const Cvec2 p = toFramebuffer(x, y);
  if (!insideFramebuffer(p)) return {};  // ignored
  const PickResult result = pick(options_.pickMethod, x, y);
  setPicked(result);
  return result;
}

// "If the mouse click was not over any robot, then the eye's transform node is activated."
void App::setPicked(const PickResult& result) {
  pickedPath_ = result.path;
  pickingMode_ = false;
  if (result)
    out_ << "picked: " << result.node->getName() << '\n';
  else
    out_ << "picked: none (eye: " << eyeNode()->getName() << ")\n";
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

// Every key, in one dispatch: app/keys.h's table says which key gives which command (and the help's
// line for it); each case calls the job's own code (the frame's views in app/views.cpp, the pose's
// history in app/history.cpp). No default: the compiler names a command of the table left out here.
KeyAction App::keyboard(unsigned char key) {
  const KeyCommand command = keyCommand(key);
  KeyAction action = KeyAction::None;
  switch (command) {
    case KeyCommand::Quit: return KeyAction::Quit;
    case KeyCommand::Help: out_ << helpText(); break;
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
        out_ << "sky camera frame: "
             << (worldSky_ ? "world-sky (orbit about the world origin)" : "sky-sky (ego motion)") << '\n';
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
    case KeyCommand::MiddleButton: spaceDown_ = true; break;
    case KeyCommand::IdView: cycleIdView(); break;
    case KeyCommand::Triads: toggleTriads(); break;
    case KeyCommand::Reset: resetKey(); break;
    case KeyCommand::Undo: printStep("undo", undo()); break;
    case KeyCommand::Redo: printStep("redo", redo()); break;
    case KeyCommand::SavePose:  // the program's: the App does no file I/O
      action = KeyAction::SavePose;
      break;
    case KeyCommand::LoadPose: action = KeyAction::LoadPose; break;
    case KeyCommand::None: break;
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
  if (down == 0) {                                          // the drag ends: what it moved is one step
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
