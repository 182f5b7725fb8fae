// OSMesa context creation and GLEW set-up for headless rendering (see offscreen.h).
// Relies on Mesa's libOSMesa and Debian's GLEW 2.2; link libOSMesa ahead of libGL
// (e.g. -Wl,--no-as-needed -lOSMesa -lGLEW -lGL) so GL calls reach OSMesa.
#include "front/headless/offscreen.h"

#include "app/files/image.h"
#include "glsupport.h"

#include <GL/glew.h>
// glxew.h is included only for the declarations of glXGetProcAddress(ARB), so the
// compiler checks that the forwarding definitions below match their prototypes.
#include <GL/glxew.h>
// osmesa.h declares its functions with GLAPI, which glew.h #undefs at its end.
#ifndef GLAPI
#define GLAPI extern
#define OFFSCREEN_DEFINED_GLAPI
#endif
#include <GL/osmesa.h>
#ifdef OFFSCREEN_DEFINED_GLAPI
#undef GLAPI
#undef OFFSCREEN_DEFINED_GLAPI
#endif

#include <algorithm>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

// Debian's GLEW resolves every entry point through glXGetProcAddressARB, which under
// OSMesa (no X display, no GLX context) would give null pointers. Defining the two
// GLX lookups here interposes on libGL's (the executable's symbols win in dynamic
// lookup) and sends GLEW to OSMesa's own resolver instead. This is why this file
// must never be linked into the GLX/GLUT window program.
// Prototypes as in GL/glx.h: `__GLXextFuncPtr f(const GLubyte*)`, where
// __GLXextFuncPtr is `void (*)(void)` (glxew.h spells the same type inline).
using GlxProc = void (*)(void);
extern "C" {
GlxProc glXGetProcAddressARB(const GLubyte* procName) {
  return OSMesaGetProcAddress(reinterpret_cast<const char*>(procName));
}
GlxProc glXGetProcAddress(const GLubyte* procName) {
  return OSMesaGetProcAddress(reinterpret_cast<const char*>(procName));
}
}

namespace {

OSMesaContext asContext(void* p) { return static_cast<OSMesaContext>(p); }

const char* profileName(GlProfile p) { return p == GlProfile::Core ? "core" : "compatibility"; }

const char* formatName(ColorFormat f) { return f == ColorFormat::RGB565 ? "RGB565" : "RGBA8"; }

std::string neededVersion(GlProfile p) { return p == GlProfile::Core ? "3.2" : "2.1"; }

std::string prefix(GlProfile p, ColorFormat f) {
  return std::string("OffscreenContext (") + profileName(p) + " profile, " + formatName(f) + "): ";
}

std::string glString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
}

// Parses the leading "major.minor" of a GL_VERSION string; false if it has none.
bool parseVersion(const std::string& v, int& major, int& minor) {
  std::size_t i = 0;
  auto number = [&](int& out) {
    std::size_t start = i;
    long value = 0;
    while (i < v.size() && v[i] >= '0' && v[i] <= '9' && value < 10000) {
      value = value * 10 + (v[i] - '0');
      ++i;
    }
    out = static_cast<int>(value);
    return i > start;
  };
  if (!number(major)) return false;
  if (i >= v.size() || v[i] != '.') return false;
  ++i;
  return number(minor);
}

// Creates a context of the profile, format and version asked for, with a 24-bit depth buffer.
OSMesaContext createContext(const std::string& who, GlProfile profile, ColorFormat format) {
  const bool core = profile == GlProfile::Core;
  const int attribs[] = {OSMESA_FORMAT,
                         format == ColorFormat::RGB565 ? OSMESA_RGB_565 : OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         core ? OSMESA_CORE_PROFILE : OSMESA_COMPAT_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         core ? 3 : 2,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         core ? 2 : 1,
                         0};
  OSMesaContext context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!context) {
    throw std::runtime_error(who + "OSMesaCreateContextAttribs failed for OpenGL " + neededVersion(profile) +
                             " with a 24-bit depth buffer. Is Mesa's OSMesa installed (Debian: libosmesa6 "
                             "libosmesa6-dev), and is the program linked with -lOSMesa ahead of -lGL?");
  }
  return context;
}

// The current context's GL_VERSION is at least the one asked for, and a core profile has the core
// bit. glGetString and glGetIntegerv are OpenGL 1.0, so this needs no GLEW: a GL_VERSION that
// cannot be read means GL calls go to libGL instead of OSMesa.
void checkContextVersion(const std::string& who, GlProfile profile) {
  const bool core = profile == GlProfile::Core;
  const std::string version = glString(GL_VERSION);
  int major = 0, minor = 0;
  if (!parseVersion(version, major, minor)) {
    throw std::runtime_error(who + "cannot read the OpenGL version: GL_VERSION is '" + version +
                             "'. GL calls are probably not reaching OSMesa: link -lOSMesa ahead of -lGL.");
  }
  const int neededMajor = core ? 3 : 2, neededMinor = core ? 2 : 1;
  if (major < neededMajor || (major == neededMajor && minor < neededMinor)) {
    throw std::runtime_error(who + "OpenGL " + neededVersion(profile) + " is needed but the context is " + version +
                             " (renderer '" + glString(GL_RENDERER) +
                             "'). Update Mesa (Debian 12's Mesa 22.3 gives 4.5).");
  }
  if (core) {
    GLint mask = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    if (!(mask & GL_CONTEXT_CORE_PROFILE_BIT))
      throw std::runtime_error(who + "asked for a core profile but got " + version +
                               " without the core profile bit set.");
  }
}

// The entry points the program relies on. A null here means GLEW's lookups did not reach
// OSMesaGetProcAddress.
void checkEntryPoints(const std::string& who, GlProfile profile) {
  struct Entry {
    const char* name;
    const void* fn;
  };
  std::vector<Entry> needed = {
      {"glCreateShader", reinterpret_cast<const void*>(glCreateShader)},
      {"glShaderSource", reinterpret_cast<const void*>(glShaderSource)},
      {"glCompileShader", reinterpret_cast<const void*>(glCompileShader)},
      {"glCreateProgram", reinterpret_cast<const void*>(glCreateProgram)},
      {"glAttachShader", reinterpret_cast<const void*>(glAttachShader)},
      {"glLinkProgram", reinterpret_cast<const void*>(glLinkProgram)},
      {"glUseProgram", reinterpret_cast<const void*>(glUseProgram)},
      {"glGetUniformLocation", reinterpret_cast<const void*>(glGetUniformLocation)},
      {"glUniformMatrix4fv", reinterpret_cast<const void*>(glUniformMatrix4fv)},
      {"glGenBuffers", reinterpret_cast<const void*>(glGenBuffers)},
      {"glBindBuffer", reinterpret_cast<const void*>(glBindBuffer)},
      {"glBufferData", reinterpret_cast<const void*>(glBufferData)},
      {"glVertexAttribPointer", reinterpret_cast<const void*>(glVertexAttribPointer)},
      {"glEnableVertexAttribArray", reinterpret_cast<const void*>(glEnableVertexAttribArray)},
  };
  if (profile == GlProfile::Core)  // the picker reads the colour buffer's bit depths with it
    needed.push_back({"glGetFramebufferAttachmentParameteriv",
                      reinterpret_cast<const void*>(glGetFramebufferAttachmentParameteriv)});
  std::string missing;
  for (const Entry& e : needed) {
    if (!e.fn) missing += std::string(missing.empty() ? "" : ", ") + e.name;
  }
  if (!missing.empty()) {
    throw std::runtime_error(who + "GLEW left these entry points null: " + missing +
                             ". glXGetProcAddressARB is not reaching OSMesaGetProcAddress: "
                             "link offscreen.cpp into the executable and -lOSMesa ahead of -lGL.");
  }
}

}  // namespace

OffscreenContext::OffscreenContext(int width, int height, GlProfile profile, ColorFormat format)
    : width_(std::max(width, 1)), height_(std::max(height, 1)), profile_(profile), format_(format) {
  keepFreedMemoryForMesa();
  const std::string who = prefix(profile, format);
  ctx_ = createContext(who, profile, format);
  // Everything after context creation can fail; release the context before rethrowing, since the
  // destructor does not run for a half-constructed object.
  try {
    bind(width_, height_, "making the new context current");
    checkContextVersion(who, profile);
    try {
      vao_ = setUpGlewAndVertexArray(profile == GlProfile::Core ? ShaderVariant::Gl3 : ShaderVariant::Gl2);
    } catch (const GlSetupError& e) {
      throw std::runtime_error(who + e.what() +
                               ". Check that libOSMesa is linked ahead of libGL (-Wl,--no-as-needed -lOSMesa "
                               "-lGLEW -lGL) and that offscreen.cpp's glXGetProcAddress forwarding is linked in.");
    }
    checkEntryPoints(who, profile);
  } catch (...) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(asContext(ctx_));
    ctx_ = nullptr;
    throw;
  }
}

OffscreenContext::~OffscreenContext() {
  if (!ctx_) return;
  // The VAO belongs to this context: make it current (if another one is) to delete it.
  bool current = OSMesaGetCurrentContext() == asContext(ctx_);
  if (!current && !buffer_.empty()) {
    const GLenum type = format_ == ColorFormat::RGB565 ? GL_UNSIGNED_SHORT_5_6_5 : GL_UNSIGNED_BYTE;
    current = OSMesaMakeCurrent(asContext(ctx_), buffer_.data(), type, bufferWidth_, bufferHeight_) == GL_TRUE;
  }
  if (current && vao_ != 0 && glDeleteVertexArrays) {
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vao_);
  }
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(asContext(ctx_));
}

void OffscreenContext::resize(int width, int height) {
  width = std::max(width, 1);
  height = std::max(height, 1);
  if (width > bufferWidth_ || height > bufferHeight_) {  // grow; see offscreen.h for why never shrink
    GLint maxSize = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &maxSize);
    const auto grown = [maxSize](int wanted, int had) {
      return wanted <= had ? had : std::max(wanted, std::min(had + had / 2, static_cast<int>(maxSize)));
    };
    bind(grown(width, bufferWidth_), grown(height, bufferHeight_), "resize");
  } else if (OSMesaGetCurrentContext() != asContext(ctx_)) {
    bind(bufferWidth_, bufferHeight_, "resize");  // the same size again: Mesa keeps nothing extra
  }
  width_ = width;
  height_ = height;
}

void OffscreenContext::bind(int width, int height, const char* step) {
  const std::size_t bytesPerPixel = format_ == ColorFormat::RGB565 ? 2 : 4;
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const std::string size = sizeText(width, height);
  if (pixels > std::numeric_limits<std::size_t>::max() / bytesPerPixel) {
    throw std::runtime_error(prefix(profile_, format_) + step + ": a " + size + " buffer is too large.");
  }
  // Allocate the new buffer before letting go of the old one: if binding fails, the
  // context stays bound to the old buffer, which must then still exist.
  std::vector<unsigned char> fresh(pixels * bytesPerPixel, 0);
  // The buffer type must match the context's format: OSMesa rejects other pairs.
  const GLenum type = format_ == ColorFormat::RGB565 ? GL_UNSIGNED_SHORT_5_6_5 : GL_UNSIGNED_BYTE;
  if (!OSMesaMakeCurrent(asContext(ctx_), fresh.data(), type, width, height)) {
    throw std::runtime_error(prefix(profile_, format_) + step + ": OSMesaMakeCurrent failed for a " + size +
                             " buffer (too large for OSMesa or for memory?): "
                             "use a smaller size.");
  }
  buffer_.swap(fresh);
  bufferWidth_ = width;
  bufferHeight_ = height;
  // Row 0 of the buffer is the bottom row, matching glReadPixels (the default; set
  // explicitly because readFramebuffer's flip relies on it).
  OSMesaPixelStore(OSMESA_Y_UP, 1);
}

std::string OffscreenContext::glVersion() const { return glString(GL_VERSION); }

std::string OffscreenContext::renderer() const { return glString(GL_RENDERER); }
