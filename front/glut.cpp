// The window program: GLUT glue only. Each callback translates a GLUT event into a call on the
// shell (session/shell.h), which runs it on the App (app/app.h): all the state is the App's, which the
// headless runner and the tests drive too. freeglut on Linux and Windows; macOS's own GLUT (the
// classic API) there, see docs/building.md.
#include <GL/glew.h>
#if defined(__APPLE__)
#define GL_SILENCE_DEPRECATION  // macOS marks OpenGL and GLUT deprecated; they are what it offers
#include <GLUT/glut.h>
#else
#include <GL/freeglut.h>
#endif

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <iostream>
#include <memory>

#include "app/app.h"
#include "app/files/fileio.h"
#include "session/shell.h"
#include "session/replay/run.h"
#include "session/replay/surface.h"
#include "session/options.h"
#include "session/posefile.h"
#include "app/platform/platform.h"
#include "session/statejson.h"

namespace {

Shell g_shell(std::cout, std::cerr);  // GLUT callbacks take no user pointer: the one global, owning the app
CommonOptions g_options;
int g_exitStatus = 0;
constexpr unsigned kStopSignalPollMs = 50;

// Writes --state-out, if given; false, with the error on stderr, if it cannot.
bool writeStateOut() {
  if (g_options.stateOut.empty()) return true;
  try {
    writeFileAtomic(g_options.stateOut, stateToJson(g_shell.app()));
    return true;
  } catch (const std::exception& e) {
    std::cerr << "asst4: " << e.what() << '\n';
    return false;
  }
}

// Writes --state-out and frees the app's GL objects while the window's context is still current.
// Runs on Esc and when the window is closed: freeglut destroys the window and its context before
// glutMainLoop returns, so afterwards would be too late for the GL objects.
void shutDown() {
  if (!g_shell.running()) return;
  if (!writeStateOut()) g_exitStatus = 1;
  g_shell.end();
}

// Ends glutMainLoop after shutDown. freeglut returns from the loop; macOS's GLUT never does, so
// the program exits here with the status it would have returned.
void leaveMainLoop() {
#if defined(__APPLE__)
  std::exit(g_exitStatus);
#else
  glutLeaveMainLoop();
#endif
}

#if defined(__APPLE__)
// macOS's GLUT has no close callback: closing the window exit()s from inside glutMainLoop. The
// state is written on the way out; the app is let go rather than destroyed, as no GL context may
// be current by then.
void writeStateAtExit() {
  if (!g_shell.running()) return;
  writeStateOut();
  g_shell.abandon();
}
#endif

// --script: the window replays the script as asst4-headless does (run.h: the same replayer, the
// same outputs and exit status), on its own framebuffer, then closes.
RunOptions g_run;

class WindowRunGl final : public RunGl, public ReplaySurface {
public:
  ReplaySurface& surface(const AppOptions& options, ColorFormat color) override {
    if (color != ColorFormat::RGBA8)
      throw std::runtime_error(
          "the window replays a script on its own framebuffer only; use asst4-headless for "
          "--color rgb565");
    resize(options.width, options.height);
    return *this;
  }
  std::shared_ptr<const AppShaders> shaders(const AppOptions& options) override { return shaders_.get(options); }
  // The window keeps the size GLUT gave it: a script replays at that size only.
  void resize(int width, int height) override {
    const int windowWidth = glutGet(GLUT_WINDOW_WIDTH), windowHeight = glutGet(GLUT_WINDOW_HEIGHT);
    if (width == windowWidth && height == windowHeight) return;
    throw std::runtime_error("cannot make the window " + std::to_string(width) + "x" + std::to_string(height) +
                             " (it is " + std::to_string(windowWidth) + "x" + std::to_string(windowHeight) +
                             "): the window replays a script at its own size; use asst4-headless for 'resize' "
                             "lines");
  }
  std::string renderer() const override { return reinterpret_cast<const char*>(glGetString(GL_RENDERER)); }
  void release() { shaders_.release(); }  // while the context is current

private:
  ShaderCache shaders_;
};
WindowRunGl g_windowGl;
GLuint g_scriptVao = 0;  // core profiles draw only with a vertex array object bound

// The display callback of --script: the first frame the window is asked for replays everything.
void replayInWindow() {
  static bool replayed = false;
  if (replayed) return;
  replayed = true;
  g_exitStatus = runHeadless(g_run, g_windowGl, std::cout, std::cerr).status;
  g_windowGl.release();
  if (g_scriptVao) glDeleteVertexArrays(1, &g_scriptVao);
  g_scriptVao = 0;
  leaveMainLoop();
}

// Each callback: the event to the shell (which reports a failed one as a line on stderr, and the
// window goes on), then the title and a redisplay. After Esc or a close the shell has ended, and
// the events freeglut still delivers in that iteration do nothing.
void refresh() {
  if (!g_shell.running()) return;
  glutSetWindowTitle(g_shell.title().c_str());
  glutPostRedisplay();
}

void display() {
  if (!g_shell.running()) return;
  g_shell.display();
  glutSwapBuffers();
}

void reshape(int w, int h) {
  g_shell.reshape(w, h);  // X11 freeglut: window and framebuffer pixels agree
  refresh();
}

MouseButton toButton(int button) {
  if (button == GLUT_MIDDLE_BUTTON) return MouseButton::Middle;
  return button == GLUT_RIGHT_BUTTON ? MouseButton::Right : MouseButton::Left;
}

void mouse(int button, int state, int x, int y) {
  if (button != GLUT_LEFT_BUTTON && button != GLUT_MIDDLE_BUTTON && button != GLUT_RIGHT_BUTTON) return;  // wheel
  if (g_shell.mouse(toButton(button), state == GLUT_DOWN, x, y)) refresh();
}

void motion(int x, int y) {
  g_shell.motion(x, y);
  refresh();
}

// No button down: nothing moves and the frame stays; only the ID view's title follows the mouse.
void passiveMotion(int x, int y) {
  if (!g_shell.running()) return;
  g_shell.passiveMotion(x, y);
  glutSetWindowTitle(g_shell.title().c_str());
}

void keyboard(unsigned char key, int, int) {
  if (!g_shell.running()) return;
  if (!g_shell.key(key)) {  // Esc
    shutDown();
    leaveMainLoop();
    return;
  }
  refresh();
}

void keyboardUp(unsigned char key, int, int) { g_shell.keyUp(key); }

// The signal handler only records the signal (app/platform/platform.h); this timer, in the main loop,
// ends the session as Esc does, writing --state-out, with the exit status 128 + the signal.
void pollStopSignal(int) {
  const int signalNumber = platform::stopSignal();
  if (signalNumber == 0 || !g_shell.running()) {
    if (g_shell.running()) glutTimerFunc(kStopSignalPollMs, pollStopSignal, 0);
    return;
  }
  std::cerr << "asst4: stopped by " << platform::stopSignalName(signalNumber) << '\n';
  shutDown();
  if (g_exitStatus == 0) g_exitStatus = 128 + signalNumber;
  leaveMainLoop();
}

// When the driver cannot make the context asked for (e.g. no OpenGL 3.2 core profile), Mesa raises
// an X error (GLXBadFBConfig) inside glutCreateWindow and Xlib's default handler exits the program
// there, naming only the X request: say what was missing on the way out.
bool g_windowCreated = false;
void explainFailedWindow() {
  if (g_windowCreated) return;
  std::cerr << "asst4: could not create the window's OpenGL "
            << (g_options.app.shaders == ShaderVariant::Gl3 ? "3.2 core profile context: the driver may not offer "
                                                              "OpenGL 3.2; try --shaders gl2 (OpenGL 2.1)"
                                                            : "2.1 context: the driver may not offer OpenGL 2.1")
            << ".\n";
}

// On X11 (Linux), a display must be named; Windows and macOS always have their desktop.
bool haveDisplay() {
#if defined(_WIN32) || defined(__APPLE__)
  return true;
#else
  const char* xDisplay = std::getenv("DISPLAY");
  if (xDisplay && *xDisplay) return true;
  std::cerr << "asst4: no X display (DISPLAY is not set). Run it on a desktop, under Xvfb, or use "
               "build/asst4-headless to render offscreen.\n";
  return false;
#endif
}

// Opens the window with the context the shaders need (a 3.2 core profile for gl3) and makes it current.
void createWindow(char** argv) {
  int glutArgc = 1;
  glutInit(&glutArgc, argv);
#if defined(__APPLE__)
  // macOS gives a 3.2 core profile when asked in the display mode, and 2.1 otherwise.
  const unsigned coreProfile = g_options.app.shaders == ShaderVariant::Gl3 ? GLUT_3_2_CORE_PROFILE : 0;
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | coreProfile);
  std::atexit(writeStateAtExit);
#else
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  if (g_options.app.shaders == ShaderVariant::Gl3) {
    glutInitContextVersion(3, 2);
    glutInitContextProfile(GLUT_CORE_PROFILE);
  }
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
#endif
  glutInitWindowSize(g_options.app.width, g_options.app.height);
  std::atexit(explainFailedWindow);
  glutCreateWindow("Robots and Part Picking");
  g_windowCreated = true;
}

// GLEW, the VAO, then the app's shaders and geometry on the window's context. Returns 0 or 1.
int initGl() {
  try {
    g_shell.initGl(g_options.app.shaders);
  } catch (const GlSetupError& e) {
    std::cerr << "asst4: " << e.what() << ". Try --shaders gl2 (or gl3).\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "asst4: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

void registerCallbacks() {
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMouseFunc(mouse);
  glutMotionFunc(motion);
  glutPassiveMotionFunc(passiveMotion);
  glutKeyboardFunc(keyboard);
  glutKeyboardUpFunc(keyboardUp);
#if !defined(__APPLE__)
  glutCloseFunc(shutDown);  // macOS: writeStateAtExit
#endif
  glutTimerFunc(kStopSignalPollMs, pollStopSignal, 0);
}

// asst4 --script: a window of the asked size, GLEW and the VAO, and the replay in its first frame.
int replayScriptInWindow(char** argv) {
  g_run.common = g_options;
  g_run.program = "asst4";
  if (!haveDisplay()) return 1;
  platform::catchStopSignals(/*restartCalls=*/true);
  keepFreedMemoryForMesa();
  createWindow(argv);
  try {
    g_scriptVao = setUpGlewAndVertexArray(g_options.app.shaders);
  } catch (const GlSetupError& e) {
    std::cerr << "asst4: " << e.what() << ". Try --shaders gl2 (or gl3).\n";
    return 1;
  }
  glutDisplayFunc(replayInWindow);
  glutMainLoop();
  return g_exitStatus;
}

}  // namespace

int main(int argc, char** argv) {
  // Our options and the app first, so that --help, bad options and a bad --pose need no display.
  CLI::App cli{"Robots and Part Picking: two articulated robots, part picking and posing (window)"};
  addCommonOptions(cli, g_options);
  cli.add_option("--script", g_run.script,
                 "replay this event script (as asst4-headless does) in the window, write --screenshot and "
                 "--state-out, and close; exit status as asst4-headless's")
      ->type_name("FILE");
  requirePngName(cli.add_option("--screenshot", g_run.screenshot, "with --script: write the final frame as PNG")
                     ->type_name("FILE.png"));
  cli.add_flag("--strict", g_run.strict, "with --script: as asst4-headless --strict");
  if (const int status = parseCommandLine(cli, argc, argv, "asst4"); status >= 0) return status;
  if (!g_run.script.empty()) return replayScriptInWindow(argv);
  std::unique_ptr<App> app;
  if (const int status = createApp(g_options, std::cout, "asst4", app); status != 0) return status;
  g_shell.start(std::move(app));
  if (!haveDisplay()) return 1;
  platform::catchStopSignals(/*restartCalls=*/true);
  keepFreedMemoryForMesa();
  createWindow(argv);
  if (const int status = initGl(); status != 0) return status;
  std::cout << "Robots and Part Picking " << kVersion << " (OpenGL " << glGetString(GL_VERSION) << ")\n"
            << "Press h for help." << std::endl;  // flushed: a pipe or log reader sees it now
  registerCallbacks();
  glutSetWindowTitle(g_shell.title().c_str());
  glutMainLoop();
  shutDown();  // if the loop ended some other way; a no-op after Esc or a close
  return g_exitStatus;
}
