// Tests of the platform layer: OSMesa contexts (both profiles, both colour formats),
// framebuffer readback, and the PNG / atomic-file helpers. Relies on GoogleTest,
// offscreen.cpp and image.cpp; needs no display.
#include "app/files/fileio.h"
#include "app/files/image.h"
#include "glsupport.h"
#include "front/headless/offscreen.h"
#include "support/test_files.h"

#include <GL/glew.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace fs = std::filesystem;

// Readable parameter values in test output (found by GoogleTest through ADL, so they
// live in the enums' namespace, the global one).
static void PrintTo(GlProfile p, std::ostream* os) { *os << (p == GlProfile::Core ? "Core" : "Compatibility"); }
static void PrintTo(ColorFormat f, std::ostream* os) { *os << (f == ColorFormat::RGB565 ? "RGB565" : "RGBA8"); }

namespace {

// A PNG file built byte by byte, without libpng, so that readPng meets the formats it must convert:
// IHDR, PLTE when `palette` is given, one IDAT holding the scanlines uncompressed (a zlib stream of
// one stored deflate block) and IEND. Each of `rows` is a scanline without its filter byte.
std::string handMadePng(int width, int height, int bitDepth, int colorType, const std::vector<std::string>& rows,
                        const std::string& palette = "") {
  const auto crc32 = [](const std::string& bytes) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (unsigned char c : bytes) {
      crc ^= c;
      for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return crc ^ 0xFFFFFFFFu;
  };
  const auto bigEndian = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                       static_cast<char>(v)};
  };
  const auto chunk = [&](const std::string& type, const std::string& data) {
    return bigEndian(static_cast<std::uint32_t>(data.size())) + type + data + bigEndian(crc32(type + data));
  };
  std::string raw;
  for (const std::string& row : rows) raw += '\0' + row;  // filter type 0: none
  std::uint32_t a = 1, b = 0;                             // Adler-32 of the uncompressed data
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  const auto length = static_cast<std::uint16_t>(raw.size());
  const std::string zlib = std::string{'\x78',
                                       '\x01',
                                       '\x01',
                                       static_cast<char>(length & 0xFF),
                                       static_cast<char>(length >> 8),
                                       static_cast<char>(~length & 0xFF),
                                       static_cast<char>((~length >> 8) & 0xFF)} +
                           raw + bigEndian((b << 16) | a);
  const std::string header = bigEndian(static_cast<std::uint32_t>(width)) +
                             bigEndian(static_cast<std::uint32_t>(height)) +
                             std::string{static_cast<char>(bitDepth), static_cast<char>(colorType), 0, 0, 0};
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", header) + (palette.empty() ? "" : chunk("PLTE", palette)) +
         chunk("IDAT", zlib) + chunk("IEND", "");
}

std::vector<unsigned char> bytes(std::initializer_list<int> values) {
  std::vector<unsigned char> out;
  for (int v : values) out.push_back(static_cast<unsigned char>(v));
  return out;
}

// A deterministic image with distinct rows and columns, so flips and strides show.
Image testPattern(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgb.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i =
          (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 3;
      img.rgb[i + 0] = static_cast<unsigned char>(x * 7);
      img.rgb[i + 1] = static_cast<unsigned char>(y * 13);
      img.rgb[i + 2] = static_cast<unsigned char>((x + y) * 3 + 1);
    }
  }
  return img;
}

struct Rgb {
  int r, g, b;
};

Rgb pixel(const Image& img, int x, int y) {  // (0,0) is the top-left pixel
  const std::size_t i =
      (static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) * 3;
  return {img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]};
}

std::string describe(const Rgb& c) {
  std::ostringstream s;
  s << "(" << c.r << "," << c.g << "," << c.b << ")";
  return s.str();
}

void expectCorners(const Image& img, Rgb want) {
  const int xs[] = {0, img.width - 1};
  const int ys[] = {0, img.height - 1};
  for (int x : xs) {
    for (int y : ys) {
      const Rgb got = pixel(img, x, y);
      EXPECT_TRUE(got.r == want.r && got.g == want.g && got.b == want.b)
          << "pixel (" << x << "," << y << ") is " << describe(got) << ", want " << describe(want);
    }
  }
}

// Compiles one shader; on failure returns 0 and puts the info log in `log`.
GLuint compile(GLenum type, const char* source, std::string& log) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char buf[2048] = {};
    glGetShaderInfoLog(shader, sizeof buf, nullptr, buf);
    log = buf;
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

// A program drawing attribute `position` in the uniform colour `color`.
GLuint solidColourProgram(GlProfile profile, std::string& log) {
  const char* vs120 =
      "#version 120\n"
      "attribute vec2 position;\n"
      "void main() { gl_Position = vec4(position, 0.0, 1.0); }\n";
  const char* fs120 =
      "#version 120\n"
      "uniform vec4 color;\n"
      "void main() { gl_FragColor = color; }\n";
  const char* vs150 =
      "#version 150\n"
      "in vec2 position;\n"
      "void main() { gl_Position = vec4(position, 0.0, 1.0); }\n";
  const char* fs150 =
      "#version 150\n"
      "uniform vec4 color;\n"
      "out vec4 fragColor;\n"
      "void main() { fragColor = color; }\n";
  const bool core = profile == GlProfile::Core;
  const GLuint vs = compile(GL_VERTEX_SHADER, core ? vs150 : vs120, log);
  if (!vs) return 0;
  const GLuint fsh = compile(GL_FRAGMENT_SHADER, core ? fs150 : fs120, log);
  if (!fsh) {
    glDeleteShader(vs);
    return 0;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fsh);
  glBindAttribLocation(program, 0, "position");
  if (core) glBindFragDataLocation(program, 0, "fragColor");
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fsh);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char buf[2048] = {};
    glGetProgramInfoLog(program, sizeof buf, nullptr, buf);
    log = buf;
    glDeleteProgram(program);
    return 0;
  }
  return program;
}

bool parseVersion(const std::string& v, int& major, int& minor) {
  std::istringstream in(v);
  char dot = 0;
  return static_cast<bool>(in >> major >> dot >> minor) && dot == '.';
}

// Colour-buffer channel sizes (red, green, blue) of the default framebuffer. The
// compatibility profile still has GL_RED_BITS; the core profile removed it, so ask the
// default framebuffer's colour attachment instead. Its name follows the draw buffer:
// OSMesa is single-buffered (GL_DRAW_BUFFER is GL_FRONT), so GL_FRONT_LEFT; a
// double-buffered GLUT window would need GL_BACK_LEFT. (Mesa also answers for the
// other names on a single-buffered framebuffer, but the spec only promises this one.)
std::vector<GLint> colourBits(GlProfile profile) {
  GLint r = -1, g = -1, b = -1;
  if (profile == GlProfile::Compatibility) {
    glGetIntegerv(GL_RED_BITS, &r);
    glGetIntegerv(GL_GREEN_BITS, &g);
    glGetIntegerv(GL_BLUE_BITS, &b);
  } else {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    GLint drawBuffer = 0;
    glGetIntegerv(GL_DRAW_BUFFER, &drawBuffer);
    EXPECT_EQ(drawBuffer, GL_FRONT) << "OSMesa is expected to be single-buffered";
    const GLenum attachment = drawBuffer == GL_BACK ? GL_BACK_LEFT : GL_FRONT_LEFT;
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE, &r);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE, &g);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE, &b);
  }
  return {r, g, b};
}

// ---------------------------------------------------------------------------
// Contexts: every profile x colour format
// ---------------------------------------------------------------------------

using Params = std::tuple<GlProfile, ColorFormat>;

class ContextTest : public ::testing::TestWithParam<Params> {
protected:
  GlProfile profile() const { return std::get<0>(GetParam()); }
  ColorFormat format() const { return std::get<1>(GetParam()); }
  bool is565() const { return format() == ColorFormat::RGB565; }
};

TEST_P(ContextTest, CreatesWithRequestedProperties) {
  OffscreenContext ctx(64, 48, profile(), format());
  EXPECT_EQ(ctx.width(), 64);
  EXPECT_EQ(ctx.height(), 48);
  EXPECT_EQ(ctx.profile(), profile());
  EXPECT_EQ(ctx.format(), format());
  EXPECT_FALSE(ctx.glVersion().empty());
  EXPECT_FALSE(ctx.renderer().empty());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "the constructor left a GL error pending";
  GLint depthBits = 0;
  if (profile() == GlProfile::Compatibility) {
    glGetIntegerv(GL_DEPTH_BITS, &depthBits);
  } else {
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
  }
  EXPECT_EQ(depthBits, 24);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_P(ContextTest, ModernEntryPointsAreLoaded) {
  OffscreenContext ctx(8, 8, profile(), format());
  EXPECT_NE(glCreateShader, nullptr);
  EXPECT_NE(glCreateProgram, nullptr);
  EXPECT_NE(glVertexAttribPointer, nullptr);
  EXPECT_NE(glGenBuffers, nullptr);
  if (profile() == GlProfile::Core) {
    EXPECT_NE(glBindVertexArray, nullptr);
    GLint vao = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
    EXPECT_NE(vao, 0) << "a core context must have a VAO bound";
  }
}

TEST_P(ContextTest, VersionIsHighEnough) {
  OffscreenContext ctx(8, 8, profile(), format());
  int major = 0, minor = 0;
  ASSERT_TRUE(parseVersion(ctx.glVersion(), major, minor)) << ctx.glVersion();
  const int wantMajor = profile() == GlProfile::Core ? 3 : 2;
  const int wantMinor = profile() == GlProfile::Core ? 2 : 1;
  EXPECT_TRUE(major > wantMajor || (major == wantMajor && minor >= wantMinor)) << "GL_VERSION " << ctx.glVersion();
  if (profile() == GlProfile::Core) {
    GLint mask = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT);
  }
}

TEST_P(ContextTest, ShaderForTheProfileCompilesAndDraws) {
  OffscreenContext ctx(32, 32, profile(), format());
  std::string log;
  const GLuint program = solidColourProgram(profile(), log);
  ASSERT_NE(program, 0u) << log;

  // One triangle that covers the whole viewport.
  const float corners[] = {-1.f, -1.f, 3.f, -1.f, -1.f, 3.f};
  GLuint vbo = 0;
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(program);
  glUniform4f(glGetUniformLocation(program, "color"), 0.f, 1.f, 0.f, 1.f);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  expectCorners(readFramebuffer(32, 32), {0, 255, 0});

  glDisableVertexAttribArray(0);
  glDeleteBuffers(1, &vbo);
  glDeleteProgram(program);
}

TEST_P(ContextTest, ClearToRedReadsBackRedAtAllCorners) {
  OffscreenContext ctx(40, 30, profile(), format());
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const Image img = readFramebuffer(40, 30);
  ASSERT_EQ(img.width, 40);
  ASSERT_EQ(img.height, 30);
  ASSERT_EQ(img.rgb.size(), 40u * 30u * 3u);
  expectCorners(img, {255, 0, 0});
}

TEST_P(ContextTest, ReadbackPutsTheTopRowFirst) {
  OffscreenContext ctx(16, 10, profile(), format());
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  // Paint the upper half (GL y >= 5) white.
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 5, 16, 5);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  const Image img = readFramebuffer(16, 10);
  const Rgb top = pixel(img, 3, 0), bottom = pixel(img, 3, 9);
  EXPECT_EQ(top.r, 255) << "top row " << describe(top);
  EXPECT_EQ(bottom.r, 0) << "bottom row " << describe(bottom);
  EXPECT_EQ(bottom.b, 255) << "bottom row " << describe(bottom);
}

TEST_P(ContextTest, ColourBufferHasTheRequestedBits) {
  OffscreenContext ctx(8, 8, profile(), format());
  const std::vector<GLint> bits = colourBits(profile());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  const std::vector<GLint> want = is565() ? std::vector<GLint>{5, 6, 5} : std::vector<GLint>{8, 8, 8};
  EXPECT_EQ(bits, want);
}

TEST_P(ContextTest, MidGreyIsQuantisedToTheFormat) {
  OffscreenContext ctx(8, 8, profile(), format());
  glClearColor(0.5f, 0.5f, 0.5f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const Rgb c = pixel(readFramebuffer(8, 8), 4, 4);
  // One quantisation step of an n-bit channel, expressed in 8-bit units.
  const int redBlueStep = is565() ? 255 / 31 + 1 : 1;
  const int greenStep = is565() ? 255 / 63 + 1 : 1;
  EXPECT_LE(std::abs(c.r - 128), redBlueStep) << describe(c);
  EXPECT_LE(std::abs(c.g - 128), greenStep) << describe(c);
  EXPECT_LE(std::abs(c.b - 128), redBlueStep) << describe(c);
}

TEST_P(ContextTest, ResizeChangesTheReadbackSizeAndKeepsObjects) {
  OffscreenContext ctx(20, 20, profile(), format());
  GLuint vbo = 0;
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, 16, nullptr, GL_STATIC_DRAW);

  ctx.resize(37, 23);
  EXPECT_EQ(ctx.width(), 37);
  EXPECT_EQ(ctx.height(), 23);
  glViewport(0, 0, 37, 23);
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const Image img = readFramebuffer(37, 23);
  EXPECT_EQ(img.width, 37);
  EXPECT_EQ(img.height, 23);
  expectCorners(img, {0, 255, 0});
  EXPECT_TRUE(glIsBuffer(vbo)) << "resize must keep GL objects";
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  ctx.resize(0, -3);  // clamped: OSMesa cannot bind an empty buffer
  EXPECT_EQ(ctx.width(), 1);
  EXPECT_EQ(ctx.height(), 1);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  expectCorners(readFramebuffer(1, 1), {0, 0, 255});
  glDeleteBuffers(1, &vbo);
}

std::string paramName(const ::testing::TestParamInfo<Params>& info) {
  return std::string(std::get<0>(info.param) == GlProfile::Core ? "Core" : "Compat") +
         (std::get<1>(info.param) == ColorFormat::RGB565 ? "RGB565" : "RGBA8");
}

INSTANTIATE_TEST_SUITE_P(AllProfilesAndFormats, ContextTest,
                         ::testing::Combine(::testing::Values(GlProfile::Compatibility, GlProfile::Core),
                                            ::testing::Values(ColorFormat::RGBA8, ColorFormat::RGB565)),
                         paramName);

TEST(Context, CanBeCreatedAgainAfterDestruction) {
  for (int i = 0; i < 3; ++i) {
    OffscreenContext ctx(4, 4, i % 2 ? GlProfile::Core : GlProfile::Compatibility);
    EXPECT_NE(glCreateShader, nullptr);
  }
}

TEST(Context, ZeroSizeIsClamped) {
  OffscreenContext ctx(0, 0, GlProfile::Compatibility);
  EXPECT_EQ(ctx.width(), 1);
  EXPECT_EQ(ctx.height(), 1);
}

TEST(ReadFramebuffer, RejectsEmptyArea) {
  OffscreenContext ctx(4, 4, GlProfile::Compatibility);
  EXPECT_THROW(readFramebuffer(0, 4), std::runtime_error);
}

// ---------------------------------------------------------------------------
// PNG and atomic files
// ---------------------------------------------------------------------------

TEST(Png, RoundTripKeepsEveryByte) {
  TempDir dir;
  const Image img = testPattern(33, 17);  // odd width: rows are not 4-byte multiples
  const std::string path = dir.file("round.png");
  writePngAtomic(path, img);
  const Image back = readPng(path);
  EXPECT_EQ(back.width, img.width);
  EXPECT_EQ(back.height, img.height);
  EXPECT_EQ(back.rgb, img.rgb);
  EXPECT_EQ(dir.entries(), std::set<std::string>{"round.png"});
}

TEST(Png, FramebufferRoundTrip) {
  OffscreenContext ctx(24, 12, GlProfile::Core);
  glClearColor(0.25f, 0.5f, 0.75f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const Image img = readFramebuffer(24, 12);
  TempDir dir;
  writePngAtomic(dir.file("fb.png"), img);
  EXPECT_EQ(readPng(dir.file("fb.png")).rgb, img.rgb);
}

TEST(Png, AtomicWriteReplacesAnExistingFile) {
  TempDir dir;
  const std::string path = dir.file("shot.png");
  writeWholeFile(path, "old contents");
  const Image img = testPattern(5, 4);
  writePngAtomic(path, img);
  EXPECT_EQ(readPng(path).rgb, img.rgb);
  EXPECT_EQ(dir.entries(), std::set<std::string>{"shot.png"});
}

TEST(Png, WriteIntoMissingDirectoryThrowsNamingThePath) {
  TempDir dir;
  const std::string path = dir.file("no-such-dir/shot.png");
  try {
    writePngAtomic(path, testPattern(4, 4));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'" + path + "'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("No such file or directory"), std::string::npos) << msg;
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Png, FailedRenameLeavesNoTemporaryFile) {
  TempDir dir;
  const std::string path = dir.file("occupied");
  fs::create_directory(path);
  fs::create_directory(dir.file("occupied/inside"));  // a non-empty directory cannot be replaced
  EXPECT_THROW(writePngAtomic(path, testPattern(4, 4)), std::runtime_error);
  EXPECT_EQ(dir.entries(), std::set<std::string>{"occupied"});
  EXPECT_TRUE(fs::is_directory(path));
}

TEST(Png, InvalidImageIsRejected) {
  TempDir dir;
  Image bad = testPattern(4, 4);
  bad.rgb.pop_back();
  EXPECT_THROW(writePngAtomic(dir.file("bad.png"), bad), std::runtime_error);
  EXPECT_THROW(writePngAtomic(dir.file("empty.png"), Image{}), std::runtime_error);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Png, NoOverwriteNeverReplacesAnExistingFile) {
  TempDir dir;
  const std::string pattern = dir.file("screenshot-%04d.png");
  const std::string taken = dir.file("screenshot-0000.png");
  writeWholeFile(taken, "already here");

  const Image a = testPattern(6, 3), b = testPattern(3, 6);
  const std::string first = writePngNoOverwrite(pattern, a);
  const std::string second = writePngNoOverwrite(pattern, b);
  EXPECT_EQ(first, dir.file("screenshot-0001.png"));
  EXPECT_EQ(second, dir.file("screenshot-0002.png"));
  EXPECT_EQ(readWholeFile(taken), "already here");
  EXPECT_EQ(readPng(first).rgb, a.rgb);
  EXPECT_EQ(readPng(second).rgb, b.rgb);
  const std::set<std::string> want = {"screenshot-0000.png", "screenshot-0001.png", "screenshot-0002.png"};
  EXPECT_EQ(dir.entries(), want) << "temporary files must be removed";
}

TEST(Png, NoOverwritePatternIsValidated) {
  TempDir dir;
  const Image img = testPattern(2, 2);
  EXPECT_THROW(writePngNoOverwrite(dir.file("plain.png"), img), std::runtime_error);
  EXPECT_THROW(writePngNoOverwrite(dir.file("%d-%d.png"), img), std::runtime_error);
  EXPECT_THROW(writePngNoOverwrite(dir.file("%s.png"), img), std::runtime_error);
  EXPECT_THROW(writePngNoOverwrite(dir.file("%d/x.png"), img), std::runtime_error);
  EXPECT_EQ(writePngNoOverwrite(dir.file("100%%-%d.png"), img), dir.file("100%-0.png"));
}

TEST(Png, ReadErrorsNameThePath) {
  TempDir dir;
  const std::string missing = dir.file("missing.png");
  const std::string text = dir.file("text.png");
  const std::string truncated = dir.file("truncated.png");
  writeWholeFile(text, "this is not a PNG file at all");
  writePngAtomic(truncated, testPattern(20, 20));
  const std::string full = readWholeFile(truncated);
  writeWholeFile(truncated, full.substr(0, full.size() / 2));
  for (const std::string& path : {missing, text, truncated}) {
    try {
      readPng(path);
      ADD_FAILURE() << "expected an exception for " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("'" + path + "'"), std::string::npos) << e.what();
    }
  }
}

// Each PNG colour type is read as 8-bit RGB: grey replicated, palette indices looked up, 16-bit
// samples scaled to 8 (no gamma chunk: taken as sRGB), alpha dropped rather than composited.
TEST(Png, EveryColourTypeIsReadAsEightBitRgb) {
  struct Case {
    const char* name;
    int width, bitDepth, colorType;
    std::string row, palette;
    std::vector<unsigned char> rgb;
  };
  const std::vector<Case> cases = {
      {"grey 8", 2, 8, 0, std::string("\x00\xc8", 2), "", bytes({0, 0, 0, 200, 200, 200})},
      {"grey 1", 3, 1, 0, "\xa0", "", bytes({255, 255, 255, 0, 0, 0, 255, 255, 255})},
      {"grey+alpha 8", 2, 8, 4, std::string("\x32\x00\x3c\xff", 4), "", bytes({50, 50, 50, 60, 60, 60})},
      {"palette 8", 2, 8, 3, std::string("\x01\x00", 2), "\x0a\x14\x1e\x28\x32\x3c", bytes({40, 50, 60, 10, 20, 30})},
      {"rgb 16", 2, 16, 2, std::string("\x12\x12\x80\x80\xff\xff\x00\x00\x00\x00\x00\x00", 12), "",
       bytes({0x12, 0x80, 0xff, 0, 0, 0})},
      {"rgba 8", 2, 8, 6, std::string("\xc8\x64\x32\x00\x01\x02\x03\x80", 8), "", bytes({200, 100, 50, 1, 2, 3})},
  };
  TempDir dir;
  for (const Case& c : cases) {
    const std::string path = dir.file("in.png");
    writeWholeFile(path, handMadePng(c.width, 1, c.bitDepth, c.colorType, {c.row}, c.palette));
    try {
      const Image img = readPng(path);
      EXPECT_EQ(img.width, c.width) << c.name;
      EXPECT_EQ(img.height, 1) << c.name;
      EXPECT_EQ(img.rgb, c.rgb) << c.name;
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.name << ": " << e.what();
    }
  }
}

// The temporary file comes from mkstemp (mode 0600); what is left under the final name has the
// mode of any new file, 0666 minus the umask.
TEST(AtomicFile, TheFileGetsTheUsualPermissions) {
  TempDir dir;
  const mode_t saved = umask(022);
  writeFileAtomic(dir.file("state.json"), "{}");
  writePngAtomic(dir.file("shot.png"), testPattern(2, 2));
  const std::string numbered = writePngNoOverwrite(dir.file("shot-%d.png"), testPattern(2, 2));
  umask(saved);
  for (const std::string& path : {dir.file("state.json"), dir.file("shot.png"), numbered})
    EXPECT_EQ(fs::status(path).permissions(), fs::perms(0644)) << path;
}

TEST(AtomicFile, WritesAndReplaces) {
  TempDir dir;
  const std::string path = dir.file("state.json");
  writeFileAtomic(path, "{\"a\": 1}\n");
  EXPECT_EQ(readWholeFile(path), "{\"a\": 1}\n");
  writeFileAtomic(path, std::string("bin\0ary", 7));
  EXPECT_EQ(readWholeFile(path), std::string("bin\0ary", 7));
  writeFileAtomic(path, "");
  EXPECT_EQ(readWholeFile(path), "");
  EXPECT_EQ(dir.entries(), std::set<std::string>{"state.json"});
}

// A batch's writes do not wait for the disk (fileio.h): still whole, still no temporary left, and
// the setting comes back as it was.
TEST(AtomicFile, WritesThatDoNotWaitForTheDiskAreStillWhole) {
  TempDir dir;
  EXPECT_TRUE(setOutputsWaitForDisk(false));  // the default: wait
  const std::string path = dir.file("state.json");
  const std::string big(1 << 20, 'x');
  writeFileAtomic(path, big);
  EXPECT_EQ(readWholeFile(path), big);
  writePngAtomic(dir.file("shot.png"), testPattern(3, 2));
  EXPECT_EQ(readPng(dir.file("shot.png")).width, 3);
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"shot.png", "state.json"}));
  EXPECT_FALSE(setOutputsWaitForDisk(true));
  EXPECT_TRUE(setOutputsWaitForDisk(true));
}

TEST(AtomicFile, MissingDirectoryThrowsNamingThePath) {
  TempDir dir;
  const std::string path = dir.file("nope/state.json");
  try {
    writeFileAtomic(path, "x");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'" + path + "'"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
