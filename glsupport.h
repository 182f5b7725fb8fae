// OpenGL support shared by the window and the headless programs: the shader programs the course
// uses (ShaderState: a program and its uniform handles), loading them from files with errors that
// name the file and show the GL info log, and reading the frame back. Needs a current GL context
// with GLEW initialised.
#pragma once

#include <GL/glew.h>

#include <stdexcept>
#include <string>

#include "cvec.h"
#include "app/files/image.h"
#include "matrix4.h"

// The shader families, like the course's -gl2 / -gl3 files: GLSL 1.20 for a compatibility
// context, GLSL 1.50 for a 3.2+ core profile context, and GLSL ES 3.00 for WebGL2 (the browser
// build, docs/web.md; a desktop context with ARB_ES3_compatibility compiles them too).
enum class ShaderVariant { Gl2, Gl3, Es3 };
const char* shaderSuffix(ShaderVariant v);  // "gl2" / "gl3" / "es3""

// Attribute locations are bound before linking, so one vertex layout serves every program.
constexpr GLuint kPositionAttrib = 0;
constexpr GLuint kNormalAttrib = 1;

// A linked program and the handles of its uniforms (-1 where the program does not use one; GL
// ignores uniform calls on -1). Owns the program.
struct ShaderState {
  GLuint program = 0;
  GLint h_uLight = -1, h_uLight2 = -1;
  GLint h_uProjMatrix = -1, h_uModelViewMatrix = -1, h_uNormalMatrix = -1;
  GLint h_uColor = -1, h_uIdColor = -1, h_uHighlight = -1;

  ShaderState(const std::string& vertexPath, const std::string& fragmentPath);  // throws ShaderError
  ~ShaderState();
  ShaderState(const ShaderState&) = delete;
  ShaderState& operator=(const ShaderState&) = delete;
};

struct ShaderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads a whole shader file; throws ShaderError naming the path if it cannot be read.
std::string readShaderFile(const std::string& path);

// The shader directory next to the running executable (build tree: <exe dir>/shaders; installed:
// <exe dir>/../share/asst4/shaders), whichever exists; "shaders" if neither does.
std::string defaultShaderDir();

void sendProjectionMatrix(const ShaderState& ss, const Matrix4& projection);
void sendModelViewNormalMatrix(const ShaderState& ss, const Matrix4& mvm, const Matrix4& nmvm);
void sendColor(const ShaderState& ss, const Cvec3& color);  // sets uColor

struct GlSetupError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Sets up the context just made current, for either program: loads the GL entry points with GLEW
// (glewExperimental, which a core profile needs), clears the errors glewInit leaves behind, and on
// OpenGL 3.0 and later creates and binds the one vertex array object everything draws with (a core
// profile draws only with one bound; see docs/platform.md). Returns that VAO (0 below 3.0), which
// the caller deletes while the context is still current. Throws GlSetupError when the entry points
// of `variant`'s OpenGL (3.2 core for Gl3, 2.1 for Gl2) were not loaded, naming the version needed,
// the context's and GLEW's status. GLEW's GLX part failing alone (as under OSMesa, which has no X
// display) is not an error.
GLuint setUpGlewAndVertexArray(ShaderVariant variant);

// Mesa's llvmpipe allocates and frees blocks of ~64 KB on every draw. With glibc's default trim
// threshold, a free at the top of the heap hands the memory back to the kernel and the next draw
// faults it in again, which makes the frames of a large crowd several times slower (see
// docs/platform.md). Raises the threshold to 64 MB (platform::keepFreedMemory); call once at
// start-up, before GL exists.
void keepFreedMemoryForMesa();

// The frame drawn so far, as an Image (app/files/image.h).
// Reads width x height pixels from the lower-left corner of the current read buffer
// (as GL_RGBA, GL_UNSIGNED_BYTE, which OpenGL ES reads too; alpha dropped) and flips them so the top row comes first.
// GL_PACK_ALIGNMENT is set to 1 for the read and restored afterwards. Expects no
// pixel-pack buffer bound and default pack row length/skips. In a double-buffered
// window, call it before swapping buffers (the read buffer is GL_BACK).
// Throws if width or height is < 1, or if GL reports an error after the read
// (which may also be an error an earlier GL call left pending).
Image readFramebuffer(int width, int height);

// Throws std::runtime_error("<where>: GL error 0x...") if GL has recorded an error.
void checkGlErrors(const char* where);
