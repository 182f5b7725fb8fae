// The browser's window (make web, docs/web.md): what front/glut.cpp is on the desktop, for a WebGL2
// canvas. emscripten's GLUT makes the context and runs the frames (glutDisplayFunc,
// glutPostRedisplay); the keys and the mouse come through emscripten's html5 events, because its
// GLUT (3.1.6) hands the motion callback the previous position and never reports Ctrl+letter,
// which Ctrl-Z, Ctrl-Y, Ctrl-S and Ctrl-O need. Each event is one call on the shell (session/shell.h),
// as in front/glut.cpp. The page's
// options come from its URL (?crowd=N&size=WxH&frames=N); its messages ("picked: ...") go to the
// console, as the desktop program's go to stdout.
#include <GL/glut.h>
#include <emscripten.h>
#include <emscripten/html5.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/app.h"
#include "session/shell.h"
#include "app/keys.h"
#include "session/options.h"
#include "session/posefile.h"
#include "session/statejson.h"

namespace {

// ---- The page's options, from its URL's query string.
struct PageOptions {
  int width = 512, height = 512;  // the canvas in CSS pixels; its framebuffer is that times jsDevicePixelRatio
  int robots = 2;                 // crowd=N: N robots on a grid, as asst4-headless --crowd
  int frames = 0;                 // frames=N: after the first frame, draw N and report their mean time
};

// A whole decimal integer in lo..hi, nothing else (as the event scripts' numbers).
bool parseInt(const std::string& text, int lo, int hi, int& value) {
  if (text.empty() || text.size() > 9 ||
      !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  const long v = std::stol(text);
  if (v < lo || v > hi) return false;
  value = static_cast<int>(v);
  return true;
}

// Throws std::invalid_argument with the message the page shows.
PageOptions parseQuery(const std::string& query) {
  PageOptions options;
  std::istringstream in(query.empty() || query[0] != '?' ? query : query.substr(1));
  std::string pair;
  while (std::getline(in, pair, '&')) {
    if (pair.empty()) continue;
    const size_t eq = pair.find('=');
    const std::string key = pair.substr(0, eq), value = eq == std::string::npos ? "" : pair.substr(eq + 1);
    if (key == "crowd") {
      if (!parseInt(value, 1, 5000, options.robots))
        throw std::invalid_argument("crowd must be a number of robots, 1..5000, got '" + value + "'");
    } else if (key == "frames") {
      if (!parseInt(value, 1, 100000, options.frames))
        throw std::invalid_argument("frames must be a number of frames, 1..100000, got '" + value + "'");
    } else if (key == "size") {
      const size_t x = value.find_first_of("xX");
      if (x == std::string::npos || !parseInt(value.substr(0, x), 1, 4096, options.width) ||
          !parseInt(value.substr(x + 1), 1, 4096, options.height))
        throw std::invalid_argument("size must be WxH in CSS pixels, each 1..4096, e.g. 512x512, got '" + value + "'");
    } else {
      throw std::invalid_argument("unknown page parameter '" + key + "'; the page takes crowd=N, size=WxH, frames=N");
    }
  }
  return options;
}

// clang-format off
EM_JS(char*, jsPageQuery, (), { return stringToNewUTF8(window.location.search); });
EM_JS(double, jsDevicePixelRatio, (), { return window.devicePixelRatio || 1; });
// The page shows errors (Module.asst4Error, front/web/asst4.html) and the console gets them too.
EM_JS(void, jsShowPageError, (const char* message), {
  const text = UTF8ToString(message);
  if (typeof Module['asst4Error'] === 'function') Module['asst4Error'](text);
});
// The canvas's CSS size, as a style rule: emscripten's GLUT removes the inline width and height
// whenever it sets the framebuffer's size.
EM_JS(void, jsSetCanvasCssSize, (int width, int height), {
  let style = document.getElementById('asst4-canvas-size');
  if (!style) {
    style = document.createElement('style');
    style.id = 'asst4-canvas-size';
    document.head.appendChild(style);
  }
  style.textContent = '#canvas { width: ' + width + 'px; height: ' + height + 'px; }';
});
EM_JS(void, jsSetPageTitle, (const char* title), { document.title = UTF8ToString(title); });
// Where the canvas's top-left corner is, in the CSS pixels of mouse events' clientX and clientY.
EM_JS(double, jsCanvasLeft, (), { return Module['canvas'].getBoundingClientRect().left; });
EM_JS(double, jsCanvasTop, (), { return Module['canvas'].getBoundingClientRect().top; });
// GL_RENDERER in WebGL is "WebKit WebGL"; the debug extension names the real one (SwiftShader).
EM_JS(char*, jsWebglRenderer, (), {
  const gl = Module['ctx'];
  const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
  return stringToNewUTF8(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : (gl ? gl.getParameter(gl.RENDERER) : '?'));
});
EM_JS(void, jsReportFirstFrame, (), {
  Module['asst4FirstFrameMs'] = performance.now();  // since the navigation started
  console.log('first frame: ' + performance.now().toFixed(1) + ' ms after navigation');
  if (typeof Module['asst4Ready'] === 'function') Module['asst4Ready']();
});
EM_JS(void, jsReportFrames, (int frames, double meanMs), {
  Module['asst4Frames'] = {frames: frames, meanMs: meanMs};
});
EM_JS(void, jsReportEnded, (), { Module['asst4Ended'] = true; });
// clang-format on

std::string takeString(char* s) {
  std::string text = s ? s : "";
  free(s);
  return text;
}

// ---- The app and its window. Ctrl-S and Ctrl-O (the shell's) save into the page's memory.
Shell g_shell(std::cout, std::cerr);
PageOptions g_page;
double g_pixelRatio = 1;
bool g_firstFrameDrawn = false;
bool g_cursorInside = false;

void fail(const std::string& message) {
  std::cerr << "asst4: " << message << std::endl;
  jsShowPageError(message.c_str());
}

void refresh() {
  if (!g_shell.running()) return;
  jsSetPageTitle(g_shell.title().c_str());
  glutPostRedisplay();
}

// --frames: the desktop runner's measure (session/replay/run.cpp runFrames), each frame finished.
void runFrames(int frames) {
  glFinish();
  const double start = emscripten_get_now();
  for (int i = 0; i < frames; ++i) {
    g_shell.app().display();
    glFinish();
  }
  const double mean = (emscripten_get_now() - start) / frames;
  std::ostringstream report;
  report << "frames: " << frames << ", mean " << std::fixed << std::setprecision(3) << mean << " ms/frame ("
         << sizeText(g_shell.app().framebufferWidth(), g_shell.app().framebufferHeight()) << ", "
         << takeString(jsWebglRenderer()) << ")";
  std::cout << report.str() << std::endl;
  jsReportFrames(frames, mean);
}

void display() {
  if (!g_shell.running()) return;
  g_shell.display();
  glutSwapBuffers();  // the browser shows the frame when this callback returns
  if (!g_firstFrameDrawn) {
    g_firstFrameDrawn = true;
    glFinish();
    jsReportFirstFrame();
    if (g_page.frames > 0) {
      try {
        runFrames(g_page.frames);
      } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << std::endl;
      }
    }
  }
}

// Esc: the session ends as the window closes; the page keeps its last frame.
void endSession() {
  g_shell.end();  // its GL objects, while the context is current
  std::cout << "session ended (Esc): reload the page to start again" << std::endl;
  jsReportEnded();
}

// ---- Keys: the codes GLUT's keyboard callback reports (app/keys.h), for the keys the app binds.
int keyCode(const EmscriptenKeyboardEvent& e) {
  if (e.altKey || e.metaKey) return -1;
  const std::string key = e.key;
  int code = -1;
  if (key.size() == 1 && static_cast<unsigned char>(key[0]) >= 32 && static_cast<unsigned char>(key[0]) < 127) {
    const char c = key[0];
    if (e.ctrlKey) {
      if (!std::isalpha(static_cast<unsigned char>(c))) return -1;
      code = std::tolower(static_cast<unsigned char>(c)) - 'a' + 1;  // Ctrl-A = 1 ... Ctrl-Z = 26
    } else {
      code = c;  // the space bar's key is " "
    }
  } else if (const std::optional<unsigned char> named = keyNamed(key)) {
    code = *named;  // the page's names that the table has too: "Escape", "Enter", "Tab", ...
  }
  if (code < 0 || keyCommand(static_cast<unsigned char>(code)) == KeyCommand::None)
    return -1;  // not the app's: the browser keeps it (F5, Ctrl-R, ...)
  return code;
}

EM_BOOL onKeyDown(int, const EmscriptenKeyboardEvent* e, void*) {
  const int code = keyCode(*e);
  if (code < 0 || !g_shell.running()) return EM_FALSE;
  if (!g_shell.key(static_cast<unsigned char>(code))) endSession();  // Esc
  refresh();
  return EM_TRUE;  // Ctrl-S saves the pose, not the page
}

EM_BOOL onKeyUp(int, const EmscriptenKeyboardEvent* e, void*) {
  const int code = keyCode(*e);
  if (code < 0 || !g_shell.running()) return EM_FALSE;
  g_shell.keyUp(static_cast<unsigned char>(code));
  return EM_TRUE;
}

// ---- The mouse, in the canvas's CSS pixels from its top-left corner: the app's window
// coordinates. The app maps them to framebuffer pixels (jsDevicePixelRatio times as many).
void canvasPoint(const EmscriptenMouseEvent& e, int& x, int& y) {
  x = static_cast<int>(std::floor(static_cast<double>(e.clientX) - jsCanvasLeft()));
  y = static_cast<int>(std::floor(static_cast<double>(e.clientY) - jsCanvasTop()));
}

bool inside(int x, int y) { return x >= 0 && y >= 0 && x < g_page.width && y < g_page.height; }

bool toButton(unsigned short button, MouseButton& out) {
  switch (button) {
    case 0: out = MouseButton::Left; return true;
    case 1: out = MouseButton::Middle; return true;
    case 2: out = MouseButton::Right; return true;
    default: return false;
  }
}

// As the window grabs the pointer during a drag, the page follows a drag's motion and release
// outside the canvas too (the shell knows which buttons are down).
EM_BOOL onMouseDown(int, const EmscriptenMouseEvent* e, void*) {
  MouseButton button;
  if (!g_shell.running() || !toButton(e->button, button)) return EM_FALSE;
  int x = 0, y = 0;
  canvasPoint(*e, x, y);
  g_shell.mouse(button, true, x, y);
  refresh();
  return EM_TRUE;
}

EM_BOOL onMouseUp(int, const EmscriptenMouseEvent* e, void*) {
  MouseButton button;
  if (!g_shell.running() || !toButton(e->button, button)) return EM_FALSE;
  int x = 0, y = 0;
  canvasPoint(*e, x, y);
  if (!g_shell.mouse(button, false, x, y)) return EM_FALSE;  // not pressed on the canvas
  refresh();
  return EM_TRUE;
}

EM_BOOL onMouseMove(int, const EmscriptenMouseEvent* e, void*) {
  if (!g_shell.running()) return EM_FALSE;
  int x = 0, y = 0;
  canvasPoint(*e, x, y);
  if (g_shell.dragging()) {
    g_shell.motion(x, y);
    refresh();
    return EM_TRUE;
  }
  g_cursorInside = inside(x, y);
  if (!g_cursorInside) return EM_FALSE;
  g_shell.passiveMotion(x, y);  // only the ID view's title follows it
  jsSetPageTitle(g_shell.title().c_str());
  // With the ID view on, that motion ran a pick: an ID pass into the back buffer. A window never
  // shows it (no swap), but a WebGL canvas shows whatever its buffer holds when the event's task
  // ends, so the frame is drawn again before the browser presents it (the same frame as before).
  if (g_shell.app().idView() != IdView::Off) glutPostRedisplay();
  return EM_FALSE;
}

int start() {
  try {
    g_page = parseQuery(takeString(jsPageQuery()));
  } catch (const std::invalid_argument& e) {
    fail(e.what());
    return 2;
  }
  AppOptions options;
  options.width = g_page.width;
  options.height = g_page.height;
  options.shaders = ShaderVariant::Es3;
  options.shaderDir = "/shaders";  // preloaded from asst4.data
  options.robots = g_page.robots;
  try {
    g_shell.start(std::make_unique<App>(options, std::cout));
  } catch (const std::exception& e) {
    fail(e.what());
    return 1;
  }
  g_pixelRatio = jsDevicePixelRatio();
  const int framebufferWidth = std::max(1, static_cast<int>(std::lround(g_page.width * g_pixelRatio)));
  const int framebufferHeight = std::max(1, static_cast<int>(std::lround(g_page.height * g_pixelRatio)));

  int argc = 1;
  char name[] = "asst4";
  char* argv[] = {name, nullptr};
  glutInit(&argc, argv);
  // No GLUT_ALPHA: an opaque canvas, whose sky is the clear colour whatever the page's background.
  // No GLUT_MULTISAMPLE: the ID pass needs exact colours.
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(framebufferWidth, framebufferHeight);
  if (!glutCreateWindow("Robots and Part Picking")) {
    fail("this browser gives no WebGL2 context (the page needs WebGL2: OpenGL ES 3.0)");
    return 1;
  }
  jsSetCanvasCssSize(g_page.width, g_page.height);
  try {
    g_shell.initGl(ShaderVariant::Es3);
  } catch (const std::exception& e) {
    fail(e.what());
    g_shell.end();
    return 1;
  }
  g_shell.reshape(g_page.width, g_page.height, framebufferWidth, framebufferHeight);
  std::cout << "Robots and Part Picking " << kVersion << " (" << glGetString(GL_VERSION) << ", "
            << takeString(jsWebglRenderer()) << ", canvas " << sizeText(g_page.width, g_page.height) << " CSS pixels, "
            << sizeText(framebufferWidth, framebufferHeight) << " framebuffer)\n"
            << "Press h for help." << std::endl;

  emscripten_set_keydown_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, true, onKeyDown);
  emscripten_set_keyup_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, true, onKeyUp);
  emscripten_set_mousedown_callback("#canvas", nullptr, true, onMouseDown);
  emscripten_set_mouseup_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, true, onMouseUp);
  emscripten_set_mousemove_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, true, onMouseMove);
  glutDisplayFunc(display);
  jsSetPageTitle(g_shell.title().c_str());
  glutMainLoop();  // returns at once (emscripten): the browser runs the frames and events
  return 0;
}

std::string g_exported;  // what the last exported call returned, kept until the next

}  // namespace

// For the page and the tests (front/web/asst4.html, tests/web): the state as asst4-headless's
// --state-out writes it, "" once the session has ended; and the help text h prints.
extern "C" EMSCRIPTEN_KEEPALIVE const char* asst4_state_json() {
  g_exported = g_shell.running() ? stateToJson(g_shell.app()) : "";
  return g_exported.c_str();
}

extern "C" EMSCRIPTEN_KEEPALIVE const char* asst4_help_text() {
  g_exported = App::helpText();
  return g_exported.c_str();
}

int main() { return start(); }
