// Shared command-line options (see options.h).
#include <cstdint>
#include "session/options.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <iostream>

#include "app/files/image.h"
#include "app/oracle/standin.h"

const char* const kVersion = ASST4_VERSION;  // CMakeLists.txt's project(... VERSION)

namespace {
// A whole decimal integer, optionally negative (so "-5" is out of range rather than malformed); no
// '+', spaces or junk. std::from_chars, because it reports overflow (sscanf's "%d" leaves it
// undefined). A number too large for an int is reported as out of range (`huge`).
bool parseInteger(const std::string& text, int& value, bool& huge) {
  if (text.empty() || (text[0] != '-' && !std::isdigit(static_cast<unsigned char>(text[0])))) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range) {
    const bool digitsOnly = std::all_of(text.begin() + (text[0] == '-'), text.end(),
                                        [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
    huge = digitsOnly;
    return huge;
  }
  return error == std::errc() && end == text.data() + text.size();
}

// "WxH" with 1 <= W, H <= 16384.
std::string parseSize(const std::string& text, AppOptions& app) {
  int w = 0, h = 0;
  bool huge = false;
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos || !parseInteger(text.substr(0, x), w, huge) || !parseInteger(text.substr(x + 1), h, huge))
    return "expected WxH, e.g. 512x512, got '" + text + "'";
  if (huge || w < 1 || h < 1 || w > 16384 || h > 16384) return "width and height must be 1..16384, got '" + text + "'";
  app.width = w;
  app.height = h;
  return "";
}

// "" when path is a file that can be opened for reading, else why not.
std::string checkReadableFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char first = 0;
  if (!in || (!in.get(first) && !in.eof())) return "cannot read '" + path + "'";
  return "";
}
}  // namespace

void requirePngName(CLI::Option* option) {
  option->check(CLI::Validator(
      [](std::string& path) -> std::string {
        return hasPngExtension(path) ? "" : "'" + path + "' does not end in .png: screenshots are PNG files";
      },
      ""));
}

void addCommonOptions(CLI::App& cli, CommonOptions& options) {
  cli.add_option_function<std::string>(
         "--size",
         [&options](const std::string& text) {
           const std::string error = parseSize(text, options.app);
           if (!error.empty()) throw CLI::ValidationError("--size", error);
         },
         "window size WxH (default 512x512)")
      ->type_name("WxH");
  cli.add_option_function<std::string>(
         "--shaders",
         [&options](const std::string& name) {
           options.app.shaders = name == "gl2"   ? ShaderVariant::Gl2
                                 : name == "es3" ? ShaderVariant::Es3
                                                 : ShaderVariant::Gl3;
         },
         "gl2: GLSL 1.20 on a compatibility context; gl3: GLSL 1.50 on a 3.2 core context (default); es3: the "
         "browser's GLSL ES 3.00, on a compatibility context with ARB_ES3_compatibility")
      ->check(CLI::IsMember({"gl2", "gl3", "es3"}).description(""))
      ->type_name("gl2|gl3|es3");
  cli.add_option("--shader-dir", options.app.shaderDir, "folder with the shaders (default: next to the program)")
      ->check(CLI::Validator(CLI::ExistingDirectory).description(""))
      ->type_name("DIR");
  cli.add_option_function<std::string>(
         "--pick",
         [&options](const std::string& name) {
           options.app.pickMethod = name == "ray" ? PickMethod::Ray : PickMethod::IdPass;
         },
         "id: colour-ID pass read back with glReadPixels (default); ray: CPU ray cast")
      ->check(CLI::IsMember({"id", "ray"}).description(""))
      ->type_name("id|ray");
  cli.add_flag_function(
      "--course-robot", [&options](std::int64_t) { options.app.robotParts = RobotParts::CourseOnly; },
      "robots of the course's given parts only (torso, right arm): Task 4's rows left out");
  cli.add_option_function<std::string>(
         "--stand-in",
         [](const std::string& list) {
           try {
             setStandIns(list);
           } catch (const std::invalid_argument& e) {
             throw CLI::ValidationError("--stand-in", e.what());
           }
         },
         "for the grader's checks: the parts of the assignment whose work the harness's own code does, "
         "comma-separated (eye, view, draw, accumulator; app/oracle/standin.h)")
      ->type_name("PART,...");
  cli.add_option("--state-out", options.stateOut, "write the scene's state as JSON here at the end")
      ->type_name("FILE.json");
  cli.add_option("--pose", options.pose, "start from the pose in this state file (written by --state-out)")
      ->check(CLI::Validator(CLI::ExistingFile).description(""))
      ->check(CLI::Validator(checkReadableFile, ""))
      ->type_name("FILE.json");
  cli.set_version_flag("--version", kVersion);
}

int parseCommandLine(CLI::App& cli, int argc, char** argv, const std::string& program) {
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return cli.exit(e);  // --help, --version
    std::cerr << program << ": " << e.what() << "\n\n" << cli.help();
    return 2;
  }
  return -1;
}
