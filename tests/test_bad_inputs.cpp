// Bad inputs to the programs, each a clear error with the right exit status and no damage: shader
// folders that are missing, empty, incomplete or hold a broken shader; unknown options and bad
// --size values (for the window program too, which checks its options before it needs a display);
// unwritable screenshot and state paths (files written earlier stay whole); and a GL that cannot
// give the version the shaders need (simulated with Mesa's MESA_GL_VERSION_OVERRIDE). The other
// malformed inputs (scripts, pose files) are tested in test_headless.cpp, test_script.cpp and
// test_pose.cpp. Relies on ASST4_HEADLESS, ASST4_WINDOW and ASST4_SHADER_DIR from tests/CMakeLists.txt.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "app/files/fileio.h"
#include "app/files/image.h"
#include "support/test_files.h"
#include "support/test_process.h"

namespace fs = std::filesystem;

namespace {

const std::string kHeadless = ASST4_HEADLESS;
const std::string kWindow = ASST4_WINDOW;
const std::string kShaderDir = ASST4_SHADER_DIR;

// The names in a folder.
std::set<std::string> entriesOf(const std::string& folder) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.insert(e.path().filename().string());
  return names;
}

using Outcome = ProcessResult;

Outcome runProgram(const std::string& program, const std::vector<std::string>& args, const std::string& cwd,
                   const std::vector<std::string>& extraEnv = {}) {
  return runProcess(program, args, cwd, "", extraEnv);
}

Outcome headless(const std::vector<std::string>& args, const std::string& cwd,
                 const std::vector<std::string>& env = {}) {
  return runProgram(kHeadless, args, cwd, env);
}

// A copy of the build's shader folder in dir/name, to break one file of.
std::string copyShaders(const TempDir& dir, const std::string& name) {
  const std::string target = dir.file(name);
  fs::create_directory(target);
  for (const auto& e : fs::directory_iterator(kShaderDir))
    fs::copy_file(e.path(), target + "/" + e.path().filename().string());
  return target;
}

}  // namespace

// ---------------------------------------------------------------- the shader folder

TEST(BadShaderDir, MissingFolderIsABadOptionNamingIt) {
  TempDir dir;
  for (const std::string& program : {kHeadless, kWindow}) {
    const Outcome r =
        runProgram(program, {"--shader-dir", "/nonexistent/shaders", "--state-out", "s.json"}, dir.path());
    EXPECT_EQ(r.status, 2) << program << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "--shader-dir")) << r.err;
    EXPECT_TRUE(contains(r.err, "/nonexistent/shaders")) << r.err;
    EXPECT_TRUE(contains(r.err, "does not exist")) << r.err;
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(BadShaderDir, AFileInsteadOfAFolderIsABadOption) {
  TempDir dir;
  writeWholeFile(dir.file("shaders"), "not a folder");
  const Outcome r = headless({"--shader-dir", "shaders"}, dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--shader-dir")) << r.err;
  EXPECT_TRUE(contains(r.err, "shaders")) << r.err;
}

TEST(BadShaderDir, EachMissingFileIsNamed) {
  TempDir dir;
  for (const std::string& shaders : std::vector<std::string>{"gl2", "gl3"}) {
    for (const std::string& file :
         std::vector<std::string>{"basic-" + shaders + ".vshader", "diffuse-" + shaders + ".fshader",
                                  "solid-" + shaders + ".fshader", "pick-" + shaders + ".fshader"}) {
      const std::string folder = copyShaders(dir, "without-" + file);
      fs::remove(folder + "/" + file);
      const Outcome r = headless({"--shaders", shaders, "--shader-dir", folder, "--state-out", "s.json"}, dir.path());
      EXPECT_EQ(r.status, 1) << file << ": " << r.err;
      EXPECT_TRUE(contains(r.err, "cannot read shader file '" + folder + "/" + file + "'")) << r.err;
    }
  }
  EXPECT_EQ(dir.entries().count("s.json"), 0u);
}

TEST(BadShaderDir, AFolderWhereAShaderShouldBeIsNamedNotCompiled) {
  TempDir dir;
  const std::string folder = copyShaders(dir, "shaders");
  fs::remove(folder + "/solid-gl3.fshader");
  fs::create_directory(folder + "/solid-gl3.fshader");
  const Outcome r = headless({"--shader-dir", folder}, dir.path());
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "'" + folder + "/solid-gl3.fshader': it is a directory")) << r.err;
  EXPECT_FALSE(contains(r.err, "compile")) << r.err;
}

TEST(BadShaderDir, AnUnreadableShaderIsNamed) {
  if (geteuid() == 0) GTEST_SKIP() << "root reads files whatever their permissions";
  TempDir dir;
  const std::string folder = copyShaders(dir, "shaders");
  chmod((folder + "/pick-gl3.fshader").c_str(), 0);
  const Outcome r = headless({"--shader-dir", folder}, dir.path());
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "cannot read shader file '" + folder + "/pick-gl3.fshader'")) << r.err;
}

TEST(BadShaderDir, ACompileErrorNamesTheFileAndShowsTheInfoLog) {
  TempDir dir;
  for (const std::string& shaders : std::vector<std::string>{"gl2", "gl3"}) {
    const std::string folder = copyShaders(dir, "broken-" + shaders);
    const std::string file = folder + "/pick-" + shaders + ".fshader";
    writeWholeFile(file, std::string(shaders == "gl3" ? "#version 150\n" : "#version 120\n") +
                             "void main() {\n  gl_FragColor = undeclaredThing;\n}\n");
    const Outcome r = headless({"--shaders", shaders, "--shader-dir", folder, "--screenshot", "x.png"}, dir.path());
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "shader '" + file + "' failed to compile:")) << r.err;
    EXPECT_TRUE(contains(r.err, "undeclaredThing")) << "the info log should name the problem: " << r.err;
    EXPECT_TRUE(contains(r.err, "3(")) << "the info log should give the line: " << r.err;  // Mesa: "0:3(17): error"
  }
  EXPECT_EQ(dir.entries().count("x.png"), 0u);
}

TEST(BadShaderDir, ALinkErrorNamesBothFilesAndShowsTheInfoLog) {
  TempDir dir;
  const std::string folder = copyShaders(dir, "shaders");
  // Compiles (a shader may lack main), but a program cannot link without one.
  writeWholeFile(folder + "/solid-gl3.fshader",
                 "#version 150\nout vec4 fragColor;\nvoid notMain() { fragColor = vec4(1.0); }\n");
  const Outcome r = headless({"--shader-dir", folder}, dir.path());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "'" + folder + "/basic-gl3.vshader' + '" + folder + "/solid-gl3.fshader' failed to link"))
      << r.err;
  EXPECT_TRUE(contains(r.err, "main")) << "the info log should say what is missing: " << r.err;
}

// ---------------------------------------------------------------- the command line

TEST(BadOptions, UnknownOptionsAndArgumentsPrintUsageAndExitTwo) {
  TempDir dir;
  for (const std::string& program : {kHeadless, kWindow}) {
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"--bogus"}, {"-z"}, {"--size"}, {"--shaders", "gl9"}, {"--pick", "nose"}, {"stray"}, {"--state-out"}}) {
      const Outcome r = runProgram(program, args, dir.path());
      EXPECT_EQ(r.status, 2) << program << " " << args[0] << ": " << r.err;
      EXPECT_TRUE(contains(r.err, "Usage:") || contains(r.err, "usage")) << program << " " << args[0] << ": " << r.err;
    }
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(BadOptions, BadSizesAreNamedAndExitTwo) {
  TempDir dir;
  const std::vector<std::string> bad{"0x0",     "-5x10", "10",    "10x",          "axb",
                                     "99999x1", "x10",   "5x0",   "10x10x10",     "5x5 ",
                                     " 5x5",    "+5x5",  "1e3x5", "4294967301x5", "99999999999999999999x5",
                                     "5,5",     ""};
  for (const std::string& program : {kHeadless, kWindow}) {
    for (const std::string& size : bad) {
      const Outcome r = runProgram(program, {"--size", size, "--state-out", "s.json"}, dir.path());
      EXPECT_EQ(r.status, 2) << program << " --size '" << size << "': " << r.err;
      EXPECT_TRUE(contains(r.err, "--size")) << r.err;
      EXPECT_TRUE(contains(r.err, "'" + size + "'")) << "the message should quote the value: " << r.err;
    }
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(BadOptions, TheSizeLimitsThemselvesAreAccepted) {
  TempDir dir;
  for (const std::string& size : std::vector<std::string>{"1x1", "1X7", "300x1"}) {
    const Outcome r = headless({"--size", size, "--state-out", "s.json"}, dir.path());
    ASSERT_EQ(r.status, 0) << size << ": " << r.err;
    const auto state = nlohmann::json::parse(readWholeFile(dir.file("s.json")));
    const size_t x = size.find_first_of("xX");
    EXPECT_EQ(state["window"]["width"], std::stoi(size.substr(0, x))) << size;
    EXPECT_EQ(state["window"]["height"], std::stoi(size.substr(x + 1))) << size;
  }
}

// ---------------------------------------------------------------- unwritable outputs

TEST(BadOutputs, AScreenshotUnderAFileFailsAndEarlierFilesStayWhole) {
  TempDir dir;
  writeWholeFile(dir.file("s.txt"), "screenshot first.png\nstate first.json\nkey f\nscreenshot first.png/second.png\n");
  const Outcome r = headless({"--size", "64x48", "--script", "s.txt", "--state-out", "end.json"}, dir.path());
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "s.txt:4: ")) << r.err;
  EXPECT_TRUE(contains(r.err, "cannot write screenshot 'first.png/second.png': Not a directory")) << r.err;
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"s.txt", "first.png", "first.json"}));  // no temporary left
  const Image first = readPng(dir.file("first.png"));
  EXPECT_EQ(first.width, 64);
  EXPECT_EQ(first.height, 48);
  EXPECT_EQ(nlohmann::json::parse(readWholeFile(dir.file("first.json")))["format"], 1);
}

TEST(BadOutputs, AStatePathThatIsAFolderIsABadOptionAndTheFolderIsUntouched) {
  TempDir dir;
  fs::create_directories(dir.file("taken/inside"));
  writeWholeFile(dir.file("taken/inside/keep.txt"), "keep me");
  writeWholeFile(dir.file("old.png"), "an older file of the user's");
  for (const std::string& program : {kHeadless, kWindow}) {
    const std::vector<std::string> args =
        program == kHeadless ? std::vector<std::string>{"--screenshot", "old.png", "--state-out", "taken"}
                             : std::vector<std::string>{"--state-out", "taken"};
    const Outcome r = runProgram(program, args, dir.path());
    EXPECT_EQ(r.status, 2) << program;
    EXPECT_TRUE(contains(r.err, "--state-out: cannot write 'taken': it is a folder")) << r.err;
  }
  EXPECT_EQ(readWholeFile(dir.file("taken/inside/keep.txt")), "keep me");
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"taken", "old.png"}));
  EXPECT_EQ(entriesOf(dir.file("taken")), std::set<std::string>{"inside"});
  EXPECT_EQ(readWholeFile(dir.file("old.png")), "an older file of the user's");  // the run never started
}

// The window checks --state-out before it looks for a display, so a session is never lost at exit.
TEST(BadOutputs, TheWindowRefusesAStateOutInAMissingFolderBeforeItNeedsADisplay) {
  TempDir dir;
  const Outcome r = runProgram(kWindow, {"--state-out", "gone/state.json"}, dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "--state-out: cannot write 'gone/state.json': the folder 'gone' does not exist"))
      << r.err;
  EXPECT_FALSE(contains(r.err, "display")) << r.err;  // refused before the display was asked for
  EXPECT_TRUE(dir.entries().empty());
}

TEST(BadOutputs, AMissingPoseIsABadOptionOfBothPrograms) {
  TempDir dir;
  for (const std::string& program : {kHeadless, kWindow}) {
    const Outcome missing = runProgram(program, {"--pose", "none.json"}, dir.path());
    EXPECT_EQ(missing.status, 2) << program;
    EXPECT_TRUE(contains(missing.err, "none.json")) << missing.err;
  }
}

TEST(BadOutputs, AnUnreadablePoseIsABadOptionOfBothPrograms) {
  if (geteuid() == 0) GTEST_SKIP() << "root reads files whatever their permissions";
  TempDir dir;
  writeWholeFile(dir.file("locked.json"), "{}");
  fs::permissions(dir.file("locked.json"), fs::perms::none);
  for (const std::string& program : {kHeadless, kWindow}) {
    const Outcome r = runProgram(program, {"--pose", "locked.json"}, dir.path());
    EXPECT_EQ(r.status, 2) << program;
    EXPECT_TRUE(contains(r.err, "--pose: cannot read 'locked.json'")) << r.err;
  }
}

TEST(BadOutputs, AnEmptyOrDirectoryScreenshotNameIsRefused) {
  TempDir dir;
  for (const std::string& path : std::vector<std::string>{"out/", ".", "..", "x.png/"}) {
    const Outcome r = headless({"--screenshot", path}, dir.path());
    EXPECT_EQ(r.status, 2) << path;
    EXPECT_TRUE(contains(r.err, "'" + path + "'")) << r.err;
  }
  EXPECT_TRUE(dir.entries().empty());
}

// ---------------------------------------------------------------- a GL without the version needed

TEST(BadGl, ACoreContextBelowThreePointTwoIsNamed) {
  TempDir dir;
  const Outcome r = headless({"--state-out", "s.json"}, dir.path(), {"MESA_GL_VERSION_OVERRIDE=3.1"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "core profile")) << r.err;
  EXPECT_TRUE(contains(r.err, "OpenGL 3.2")) << r.err;
  EXPECT_TRUE(dir.entries().empty());
}

TEST(BadGl, ACompatibilityContextBelowTwoPointOneIsNamed) {
  TempDir dir;
  const Outcome r =
      headless({"--shaders", "gl2", "--state-out", "s.json"}, dir.path(), {"MESA_GL_VERSION_OVERRIDE=2.0"});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "compatibility profile")) << r.err;
  EXPECT_TRUE(contains(r.err, "OpenGL 2.1")) << r.err;
  EXPECT_TRUE(dir.entries().empty());
}

TEST(BadGl, TheOtherShadersStillRunWhenOnlyOneVersionIsMissing) {
  TempDir dir;  // 3.1 rules out the gl3 shaders only
  const Outcome r =
      headless({"--shaders", "gl2", "--state-out", "s.json"}, dir.path(), {"MESA_GL_VERSION_OVERRIDE=3.1"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(dir.entries(), std::set<std::string>{"s.json"});
}
