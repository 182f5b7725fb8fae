// Shader loading and uniform helpers (see glsupport.h).
#include "glsupport.h"

#include "scenegraph.h"

#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <vector>

const char* shaderSuffix(ShaderVariant v) { return v == ShaderVariant::Gl2 ? "gl2" : "gl3"; }

std::string readTextFile(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))  // would open, then read as an empty file
    throw ShaderError("cannot read shader file '" + path + "': it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ShaderError("cannot read shader file '" + path + "' (use --shader-dir to point at the shaders folder)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ShaderError("error while reading shader file '" + path + "'");
  return text.str();
}

namespace {

std::string infoLog(GLuint object, bool isProgram) {
  GLint length = 0;
  if (isProgram) glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  if (length <= 1) return "(empty info log)";
  std::vector<char> log(static_cast<size_t>(length));
  if (isProgram) glGetProgramInfoLog(object, length, nullptr, log.data());
  else glGetShaderInfoLog(object, length, nullptr, log.data());
  return std::string(log.data());
}

GLuint compileShader(GLenum type, const std::string& path) {
  const std::string source = readTextFile(path);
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

bool isDirectory(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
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
  std::vector<char> buffer(4096);
  const ssize_t n = readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (n > 0) {
    std::string exe(buffer.data(), static_cast<size_t>(n));
    const std::string dir = exe.substr(0, exe.find_last_of('/'));
    for (const std::string& candidate : {dir + "/shaders", dir + "/../shaders", dir + "/../share/asst4/shaders"})
      if (isDirectory(candidate)) return candidate;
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

void keepFreedMemoryForMesa() { mallopt(M_TRIM_THRESHOLD, 64 * 1024 * 1024); }

void checkGlErrors(const char* where) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    char code[32];
    std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(error));
    throw std::runtime_error(std::string(where) + ": GL error " + code);
  }
}
