// Shader loading and uniform helpers (see glsupport.h).
#include "glsupport.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "app/files/fileio.h"
#include "app/platform/platform.h"

const char* shaderSuffix(ShaderVariant v) {
  switch (v) {
    case ShaderVariant::Gl2: return "gl2";
    case ShaderVariant::Es3: return "es3";
    case ShaderVariant::Gl3: break;
  }
  return "gl3";
}

std::string readShaderFile(const std::string& path) {
  try {
    return readWholeFile(path, "shader file");
  } catch (const std::runtime_error& e) {
    throw ShaderError(std::string(e.what()) + " (use --shader-dir to point at the shaders folder)");
  }
}

namespace {

std::string infoLog(GLuint object, bool isProgram) {
  GLint length = 0;
  if (isProgram)
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  if (length <= 1) return "(empty info log)";
  std::vector<char> log(static_cast<size_t>(length));
  if (isProgram)
    glGetProgramInfoLog(object, length, nullptr, log.data());
  else
    glGetShaderInfoLog(object, length, nullptr, log.data());
  return std::string(log.data());
}

GLuint compileShader(GLenum type, const std::string& path) {
  const std::string source = readShaderFile(path);
  const GLuint shader = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = infoLog(shader, false);
    glDeleteShader(shader);
    throw ShaderError("shader '" + path + "' failed to compile:\n" + log);
  }
  return shader;
}

}  // namespace

ShaderState::ShaderState(const std::string& vertexPath, const std::string& fragmentPath) {
  const GLuint vs = compileShader(GL_VERTEX_SHADER, vertexPath);
  GLuint fs = 0;
  try {
    fs = compileShader(GL_FRAGMENT_SHADER, fragmentPath);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glBindAttribLocation(program, kPositionAttrib, "aPosition");
  glBindAttribLocation(program, kNormalAttrib, "aNormal");
  glLinkProgram(program);
  glDeleteShader(vs);  // flagged; freed with the program
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    const std::string log = infoLog(program, true);
    glDeleteProgram(program);
    throw ShaderError("shaders '" + vertexPath + "' + '" + fragmentPath + "' failed to link:\n" + log);
  }
  h_uLight = glGetUniformLocation(program, "uLight");
  h_uLight2 = glGetUniformLocation(program, "uLight2");
  h_uProjMatrix = glGetUniformLocation(program, "uProjMatrix");
  h_uModelViewMatrix = glGetUniformLocation(program, "uModelViewMatrix");
  h_uNormalMatrix = glGetUniformLocation(program, "uNormalMatrix");
  h_uColor = glGetUniformLocation(program, "uColor");
  h_uIdColor = glGetUniformLocation(program, "uIdColor");
  h_uHighlight = glGetUniformLocation(program, "uHighlight");
}

ShaderState::~ShaderState() {
  if (program) glDeleteProgram(program);
}

std::string defaultShaderDir() {
  const std::string exe = platform::executablePath();
  if (!exe.empty()) {
    const std::string dir = exe.substr(0, exe.find_last_of(platform::kPathSeparators));
    for (const std::string& candidate : {dir + "/shaders", dir + "/../shaders", dir + "/../share/asst4/shaders"}) {
      std::error_code ignored;
      if (std::filesystem::is_directory(std::filesystem::u8path(candidate), ignored)) return candidate;
    }
  }
  return "shaders";
}

void sendProjectionMatrix(const ShaderState& ss, const Matrix4& projection) {
  GLfloat m[16];
  projection.writeToColumnMajorMatrix(m);
  glUniformMatrix4fv(ss.h_uProjMatrix, 1, GL_FALSE, m);
}

void sendModelViewNormalMatrix(const ShaderState& ss, const Matrix4& mvm, const Matrix4& nmvm) {
  GLfloat m[16];
  mvm.writeToColumnMajorMatrix(m);
  glUniformMatrix4fv(ss.h_uModelViewMatrix, 1, GL_FALSE, m);
  nmvm.writeToColumnMajorMatrix(m);
  glUniformMatrix4fv(ss.h_uNormalMatrix, 1, GL_FALSE, m);
}

void sendColor(const ShaderState& ss, const Cvec3& color) {
  glUniform3f(ss.h_uColor, static_cast<float>(color[0]), static_cast<float>(color[1]), static_cast<float>(color[2]));
}

namespace {

// glGetError can hold several flags; drain them all. Bounded, so that a broken context that reports
// errors forever cannot hang us.
void drainGlErrors() {
  for (int i = 0; i < 64 && glGetError() != GL_NO_ERROR; ++i) {}
}

// glewGetErrorString has no text for the GLX codes ("Unknown error"), so name them.
std::string glewStatusText(GLenum status) {
  switch (status) {
    case GLEW_OK: return "GLEW_OK";
    case GLEW_ERROR_NO_GL_VERSION: return "GLEW_ERROR_NO_GL_VERSION (glGetString(GL_VERSION) gave nothing)";
    case GLEW_ERROR_GL_VERSION_10_ONLY: return "GLEW_ERROR_GL_VERSION_10_ONLY (OpenGL 1.1 or later needed)";
    case GLEW_ERROR_GLX_VERSION_11_ONLY: return "GLEW_ERROR_GLX_VERSION_11_ONLY";
    case GLEW_ERROR_NO_GLX_DISPLAY: return "GLEW_ERROR_NO_GLX_DISPLAY";
    default:
      return "GLEW error " + std::to_string(status) + " (" + reinterpret_cast<const char*>(glewGetErrorString(status)) +
             ")";
  }
}

std::string glVersionString() {
  const GLubyte* s = glGetString(GL_VERSION);
  return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("(none)");
}

}  // namespace

GLuint setUpGlewAndVertexArray(ShaderVariant variant) {
  const bool core = variant == ShaderVariant::Gl3;
  glewExperimental = GL_TRUE;
  const GLenum status = glewInit();
  drainGlErrors();
  const bool glxOnly = status == GLEW_ERROR_NO_GLX_DISPLAY || status == GLEW_ERROR_GLX_VERSION_11_ONLY;
  const bool versionLoaded = core ? GLEW_VERSION_3_2 : GLEW_VERSION_2_1;
  if (!versionLoaded || (status != GLEW_OK && !glxOnly)) {
    throw GlSetupError(std::string("OpenGL ") + (core ? "3.2 core profile" : "2.1") +
                       " is needed, the context gives '" + glVersionString() +
                       "' (glewInit: " + glewStatusText(status) + ")");
  }
  if (!GLEW_VERSION_3_0) return 0;
#if !defined(__EMSCRIPTEN__)  // in a browser the entry points are functions, always there
  if (!glGenVertexArrays || !glBindVertexArray)
    throw GlSetupError("OpenGL " + glVersionString() + " but GLEW did not load glGenVertexArrays/glBindVertexArray");
#endif
  GLuint vao = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  if (vao == 0 || glGetError() != GL_NO_ERROR)
    throw GlSetupError("creating and binding the vertex array object failed");
  return vao;
}

void keepFreedMemoryForMesa() { platform::keepFreedMemory(64 * 1024 * 1024); }

Image readFramebuffer(int width, int height) {
  if (width < 1 || height < 1) {
    throw std::runtime_error("readFramebuffer: cannot read a " + sizeText(width, height) +
                             " area; width and height must be >= 1");
  }
  Image img;
  img.width = width;
  img.height = height;
  const std::size_t stride = static_cast<std::size_t>(width) * 3;
  std::vector<unsigned char> bottomUp(stride * static_cast<std::size_t>(height));

  GLint savedAlignment = 4;
  glGetIntegerv(GL_PACK_ALIGNMENT, &savedAlignment);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);  // rows of 3*width bytes, no padding
  // GL_RGBA, which every GL reads (OpenGL ES and WebGL2 read GL_RGB only where the implementation
  // chooses it), then the alpha dropped below.
  std::vector<unsigned char> rgba(static_cast<std::size_t>(width) * 4 * static_cast<std::size_t>(height));
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  const GLenum error = glGetError();
  glPixelStorei(GL_PACK_ALIGNMENT, savedAlignment);
  for (std::size_t i = 0, n = rgba.size() / 4; i < n; ++i) std::memcpy(bottomUp.data() + i * 3, rgba.data() + i * 4, 3);
  if (error != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(error));
    throw std::runtime_error("readFramebuffer: glReadPixels of " + sizeText(width, height) + " failed with GL error " +
                             code +
                             " (or an earlier GL call left it pending); is a GL context current "
                             "and the area inside the framebuffer?");
  }

  // GL returns the bottom row first; Image wants the top row first.
  img.rgb.resize(bottomUp.size());
  for (std::size_t y = 0; y < static_cast<std::size_t>(height); ++y) {
    const std::size_t src = (static_cast<std::size_t>(height) - 1 - y) * stride;
    std::memcpy(img.rgb.data() + y * stride, bottomUp.data() + src, stride);
  }
  return img;
}

void checkGlErrors(const char* where) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    char code[32];
    std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(error));
    throw std::runtime_error(std::string(where) + ": GL error " + code);
  }
}
