// The one shell the front ends wire up: the window (front/glut.cpp) and the page (front/web/main.cpp)
// hold a Shell and turn each of their events into one call on it; asst4-headless and the window's
// --script keep their shader programs in its ShaderCache (front/headless/offscreen_run.h). The Shell
// owns the App between events, reports a failed event the same way everywhere, keeps which mouse
// buttons are down, and runs the keys the App leaves to the program (Ctrl-S, Ctrl-O). What stays
// in each front end is only its platform's part: making the context, its event loop, its key codes.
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
  // out: the app's messages ("picked: ..."); err: the events' errors.
  Shell(std::ostream& out, std::ostream& err) : out_(out), err_(err) {}
  ~Shell() = default;
  Shell(const Shell&) = delete;
  Shell& operator=(const Shell&) = delete;

  void start(std::unique_ptr<App> app) { app_ = std::move(app); }
  bool running() const { return app_ != nullptr; }
  App& app() { return *app_; }
  const App& app() const { return *app_; }
  // GLEW, the vertex array the core profiles draw with, then the app's shaders and geometry, on
  // the current context. Throws GlSetupError (glsupport.h) or the App's ShaderError.
  void initGl(ShaderVariant variant);

  // The events. Each does nothing once the session has ended; each runs the App's handler, and a
  // handler that throws (a screenshot that cannot be written, a pick on a framebuffer with too few
  // colour bits) is one line on err, "error: WHAT", and the session goes on.
  void display();
  void reshape(int windowWidth, int windowHeight) { reshape(windowWidth, windowHeight, windowWidth, windowHeight); }
  void reshape(int windowWidth, int windowHeight, int framebufferWidth, int framebufferHeight);
  // False for what is not the app's: a release of a button that was not pressed in the window.
  bool mouse(MouseButton button, bool pressed, int x, int y);
  void motion(int x, int y);
  void passiveMotion(int x, int y);
  // False when the key ends the session (Esc): the front end then calls end() and leaves its loop.
  bool key(unsigned char code);
  void keyUp(unsigned char code);
  bool dragging() const { return buttonsDown_ != 0; }  // the pointer's motion is the drag's, inside or not
  std::string title() const;                           // "" once the session has ended

  // Frees the App's GL objects and the vertex array, while the context is still current.
  void end();
  // Lets the App go without destroying it: at exit, when no context may be current any more (macOS's
  // GLUT exits from inside its loop).
  void abandon() { static_cast<void>(app_.release()); }

private:
  template <typename Handler>
  void report(const Handler& handler);

  std::unique_ptr<App> app_;
  SavedPoses savedPoses_;  // Ctrl-S, Ctrl-O
  GLuint vao_ = 0;
  int buttonsDown_ = 0;  // a bit per MouseButton
  std::ostream& out_;
  std::ostream& err_;
};
