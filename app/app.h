// The app: all mutable state (scene, eye, picked node, modes, mouse) in one object, with the event
// handlers that the GLUT window (front/glut.cpp), the headless runner and the tests all call. Mouse
// coordinates are window pixels with the origin top-left, as GLUT reports them. Drawing needs a
// current GL context (initGL first); everything else works without one. Its members are defined
// by topic: the code of Tasks 1, 3 and 4 in asst4.cpp (the course's file), the rest given, in app/events.cpp,
// app/views.cpp, app/history.cpp and app/pick/apppick.cpp.
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "glsupport.h"
#include "app/history.h"
#include "app/keys.h"
#include "app/pick/idpass.h"
#include "app/scene.h"
#include "app/views.h"

enum class MouseButton { Left, Middle, Right };
enum class PickMethod { IdPass, Ray };

struct AppOptions {
  int width = 512, height = 512;  // initial window size
  ShaderVariant shaders = ShaderVariant::Gl3;
  std::string shaderDir;  // empty: defaultShaderDir()
  PickMethod pickMethod = PickMethod::IdPass;
  int robots = 2;                                // the benchmarks' crowds use more
  RobotParts robotParts = RobotParts::Complete;  // --course-robot: the course's given parts only
  std::string screenshotDir;                     // where `s` saves screenshot-NNNN.png; empty: the working directory
};

// The three programs the app draws with: diffuse-lit, solid colour and the pick pass. They hold
// no app state (every uniform is set before each draw), so Apps used in turn on one context can
// share one set, as the headless batch does: it compiles them, and llvmpipe its draw code, once.
struct AppShaders {
  std::unique_ptr<ShaderState> diffuse, solid, pick;
};
// Loads options' variant from options' shader folder. Throws ShaderError naming the file, with
// the GL info log. Needs a current context; the programs belong to it.
std::shared_ptr<const AppShaders> loadAppShaders(const AppOptions& options);

// What the window should do after a key: the App does no file I/O, so saving and loading a pose
// file is the program's part (session/posefile.h).
enum class KeyAction { None, Quit, SavePose, LoadPose };

class App {
public:
  // Builds the scene; messages ("picked: ...", help) go to out.
  App(const AppOptions& options, std::ostream& out);
  ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  // Loads the shaders (throws ShaderError naming the file, with the GL info log), or takes a set
  // already loaded on this context, and sets the GL state the frames need. Needs a current context.
  void initGL(std::shared_ptr<const AppShaders> shaders = nullptr);

  // ---- events ----
  // framebuffer size defaults to the window size; on HiDPI displays it is larger.
  void reshape(int windowWidth, int windowHeight, int framebufferWidth = -1, int framebufferHeight = -1);
  KeyAction keyboard(unsigned char key);
  void keyboardUp(unsigned char key);
  void mouse(MouseButton button, bool pressed, int x, int y);
  void motion(int x, int y);         // with a button down
  void passiveMotion(int x, int y);  // with no button down: only the ID view's title follows it
  void display();  // draws the frame (or the ID view) into the current (back) buffer; the caller swaps

  // ---- actions also reachable from scripts and tests ----
  PickResult pickAt(int x, int y);  // as p + left click at window (x, y); outside: ignored
  // What a click at window (x, y) would pick with that method, changing no app state.
  PickResult pick(PickMethod method, int x, int y);
  std::string saveScreenshot(const std::string& path = "");  // draws a frame; "" = next free screenshot-NNNN.png
  void cycleEye();                                           // v
  bool canBeEye(const std::string& name) const;              // the sky or a robot
  void setEye(const std::string& name);                      // precondition: canBeEye(name)
  void setWorldSkyMode(bool worldSky);                       // the sky camera's frame without m: scripts' set-mode

  // ---- the pose's history: every drag that moves something is one step; picks, the eye (v) and
  // the sky camera's mode (m) are not steps. A pose change during a drag ends the drag: what it
  // moved so far is one step, and the mouse moves nothing more until every button is up.
  size_t setRbts(const RbtAssignment& rbts);  // one undoable step (a loaded pose); returns the RBTs it changed
  size_t resetRobots();                       // r: every robot and joint as in the starting scene
  const PoseStep* undo();                     // Ctrl-Z: the step undone, or nullptr
  const PoseStep* redo();                     // Ctrl-Y
  const PoseHistory& history() const { return history_; }
  void clearHistory() { history_.clear(); }  // e.g. after --pose: the loaded pose is the start

  // ---- state ----
  std::string title() const;  // with the ID view on, it names the ID and the part under the cursor
  const Scene& scene() const { return scene_; }
  const std::shared_ptr<SgRbtNode>& eyeNode() const { return eyes_[eyeIndex_]; }
  const SgPath& pickedPath() const { return pickedPath_; }  // empty: nothing picked
  std::shared_ptr<SgRbtNode> pickedNode() const;
  std::shared_ptr<SgRbtNode> manipulatedNode() const;  // the picked node, else the eye
  RigTForm eyeRbt() const;                             // C(eye), the eye's frame (Task 3)
  RigTForm invEyeRbt() const;                          // world to eye coordinates, what the Drawer starts from (Task 1)
  Matrix4 projection() const;
  double fovY() const;
  int windowWidth() const { return windowWidth_; }
  int windowHeight() const { return windowHeight_; }
  int framebufferWidth() const { return framebufferWidth_; }
  int framebufferHeight() const { return framebufferHeight_; }
  // The framebuffer pixel (GL origin bottom-left) that a click at window pixel (x, y) lands on;
  // (-1, -1) for a minimised window. click-part (session/replay/partpixel.h) aims with it.
  Cvec2 toFramebuffer(int x, int y) const;
  // Whether framebuffer pixel p (as toFramebuffer gives it) lies inside the framebuffer: the one
  // test of a click, a pick and the ID view's cursor.
  bool insideFramebuffer(const Cvec2& p) const {
    return p[0] >= 0 && p[1] >= 0 && p[0] < framebufferWidth_ && p[1] < framebufferHeight_;
  }
  bool pickingMode() const { return pickingMode_; }
  bool worldSkyMode() const { return worldSky_; }
  bool solidShading() const { return activeShader_ == 1; }
  bool arcballVisible() const { return showArcball_; }
  IdView idView() const { return idView_; }                       // c
  bool triadsVisible() const { return showTriads_; }              // t
  const PickResult& underCursor() const { return underCursor_; }  // ID view: the pick at the cursor
  // Task 3's frames for the next drag: l the manipulated node (with nothing picked, the eye), s its
  // parent, A the auxiliary frame its motion is applied about (Task 3 computes them).
  struct ManipulationFrames {
    RigTForm l, s, a;
  };
  ManipulationFrames manipulationFrames() const;
  const AppOptions& options() const { return options_; }
  std::ostream& messages() const { return out_; }  // where the app prints; the program's keys print there too
  static std::string helpText();

private:
  enum class Frame { Object, WorldSky, Ego };
  Frame manipulationFrame() const;
  bool arcballInUse() const;
  bool translatingZ() const;      // the buttons (and space) down ask for a z translation
  double translateScale() const;  // eye units per pixel at the depth of what moves, now
  void retakeDragScale();         // the eye, its mode or the window changed during a drag
  void toggleTriads();            // t (app/views.cpp)
  void resetKey();  // r (app/history.cpp); Ctrl-Z and Ctrl-Y print their step, Ctrl-S and Ctrl-O are the program's
  void endDragForPoseChange();
  void printStep(const char* what, const PoseStep* step);
  Cvec3 arcballCenterWorld() const;
  Cvec3 arcballCenterEye() const;  // the same point in the eye's coordinates
  void drawStuff(const ShaderState& ss);
  void drawPickedTint(const ShaderState& ss);
  void drawArcball(const ShaderState& ss);
  void usePickShader();  // the ID pass's program, projection and viewport
  void drawIdView();
  void drawTriads();
  void cycleIdView();
  void updateUnderCursor();  // the ID view's pick at the last cursor position
  void setCursor(int x, int y);
  std::string underCursorText() const;
  void applyMotion(const Cvec2& from, const Cvec2& to);
  void setPicked(const PickResult& result);

  AppOptions options_;
  std::ostream& out_;
  Scene scene_;
  std::vector<std::shared_ptr<SgRbtNode>> eyes_;  // sky, robot1, robot2, ...
  size_t eyeIndex_ = 0;
  SgPath pickedPath_;

  int windowWidth_, windowHeight_, framebufferWidth_, framebufferHeight_;
  bool pickingMode_ = false, worldSky_ = true, showArcball_ = true, spaceDown_ = false;
  int activeShader_ = 0;        // 0 diffuse, 1 solid
  bool nearIsMinusOne_ = true;  // the near plane maps to NDC z = -1: the depth test keeps the smaller z
  bool leftDown_ = false, middleDown_ = false, rightDown_ = false;
  bool dragIgnored_ = false;  // the press that picked: its drag manipulates nothing
  Cvec2 lastMouse_;           // framebuffer coordinates of the last press / motion
  IdView idView_ = IdView::Off;
  bool showTriads_ = false;
  bool cursorKnown_ = false;  // a mouse event has told where the cursor is: (cursorX_, cursorY_)
  int cursorX_ = 0, cursorY_ = 0;
  PickResult underCursor_;
  ColorBits idBits_;  // of the framebuffer underCursor_ was read from
  // Eye units per pixel for the translations of the drag in progress, taken at the press (as the
  // course keeps its arcball scale fixed): a gesture moves a part the same whatever the number of
  // motion events it arrives in.
  std::optional<double> dragScale_;

  PoseHistory history_;
  RbtAssignment startingRobots_;  // the robots' and joints' RBTs as makeScene built them

  std::shared_ptr<const AppShaders> shaders_;  // null until initGL
};
