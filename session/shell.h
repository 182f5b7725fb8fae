// The one shell every front end wires up: the window (front/glut.cpp), the page (front/web/main.cpp)
// and the replay of a script (session/replay/replay.cpp), which asst4-headless and the window's
// --script run. Each turns its events into calls on a Shell, which runs them on the App (app/app.h):
// it keeps which mouse buttons are down (a motion with one down is a drag's, else a passive one; a
// release of a button never pressed is not the app's), runs the keys the App leaves to the program
// (Ctrl-S and Ctrl-O save and load a pose file), and handles an event that throws as its front end
// asks: the window and the page report it and go on, the replay stops there. What stays in each
// front end is only its platform's part: making the context, its event loop, its key codes.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>

#include "app/app.h"
#include "session/posefile.h"

// The app's shader programs on one context, loaded on first use and kept for the next run on it
// (a batch of scripts, the window's --script): what a RunGl's shaders() returns (session/replay/run.h).
class ShaderCache {
public:
  std::shared_ptr<const AppShaders> get(const AppOptions& options) {
    if (!shaders_) shaders_ = loadAppShaders(options);
    return shaders_;
  }
  void release() { shaders_.reset(); }  // while their context is current, or when it is replaced

private:
  std::shared_ptr<const AppShaders> shaders_;
};

class Shell {
public:
  // What an event that throws does: Report, one line on err ("error: WHAT") and the session goes
  // on (a screenshot that cannot be written, a pick on a framebuffer with too few colour bits: the
  // window and the page); Throw, the exception goes to the caller (a script's replay stops there).
  enum class Failures { Report, Throw };

  // out: the app's messages ("picked: ..."), and the pose keys'; poseFolder: where Ctrl-S saves.
  explicit Shell(std::ostream& out, std::ostream& err, Failures failures = Failures::Report,
                 std::string poseFolder = "")
      : savedPoses_(std::move(poseFolder)), out_(out), err_(err), failures_(failures) {}
  ~Shell() = default;
  Shell(const Shell&) = delete;
  Shell& operator=(const Shell&) = delete;

  void start(std::unique_ptr<App> app) {  // the shell owns the app
    owned_ = std::move(app);
    app_ = owned_.get();
  }
  void attach(App& app) { app_ = &app; }  // the app is the caller's (a replay on a given App)
  bool running() const { return app_ != nullptr; }
  App& app() { return *app_; }
  const App& app() const { return *app_; }
  // GLEW, the vertex array the core profiles draw with, then the app's shaders and geometry, on
  // the current context. Throws GlSetupError (glsupport.h) or the App's ShaderError.
  void initGl(ShaderVariant variant);

  // The events. Each does nothing once the session has ended.
  void display();
  // The framebuffer's size, where it differs from the window's (HiDPI); -1: the window's.
  void reshape(int windowWidth, int windowHeight, int framebufferWidth = -1, int framebufferHeight = -1);
  // False for what is not the app's: a release of a button that was not pressed in the window.
  bool mouse(MouseButton button, bool pressed, int x, int y);
  void motion(int x, int y);                                                    // with a button down (glutMotionFunc)
  void passiveMotion(int x, int y);                                             // with none (glutPassiveMotionFunc)
  void move(int x, int y) { dragging() ? motion(x, y) : passiveMotion(x, y); }  // either, by the buttons
  // False when the key ends the session (Esc): the front end then calls end() and leaves its loop.
  bool key(unsigned char code);
  void keyUp(unsigned char code);
  bool dragging() const { return buttonsDown_ != 0; }  // the pointer's motion is the drag's, inside or not
  std::string title() const;                           // "" once the session has ended

  // Frees the App's GL objects (an app it owns) and the vertex array, while the context is current.
  void end();
  // Lets the App go without destroying it: at exit, when no context may be current any more (macOS's
  // GLUT exits from inside its loop).
  void abandon() {
    static_cast<void>(owned_.release());
    app_ = nullptr;
  }

private:
  template <typename Handler>
  void run(const Handler& handler);

  std::unique_ptr<App> owned_;
  App* app_ = nullptr;
  SavedPoses savedPoses_;  // Ctrl-S, Ctrl-O
  GLuint vao_ = 0;
  int buttonsDown_ = 0;  // a bit per MouseButton
  std::ostream& out_;
  std::ostream& err_;
  Failures failures_;
};
