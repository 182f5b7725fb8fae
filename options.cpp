// Shared command-line options (see options.h).
#include "options.h"

#include <CLI/CLI.hpp>

#include <cstdio>

const char* const kVersion = "1.0.0";

namespace {
// "WxH" with 1 <= W, H <= 16384.
std::string parseSize(const std::string& text, AppOptions& app) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
    return "expected WxH, e.g. 512x512, got '" + text + "'";
  if (w < 1 || h < 1 || w > 16384 || h > 16384) return "width and height must be 1..16384, got '" + text + "'";
  app.width = w;
  app.height = h;
  return "";
}
}  // namespace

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
           options.app.shaders = name == "gl2" ? ShaderVariant::Gl2 : ShaderVariant::Gl3;
         },
         "gl2: GLSL 1.20 on a compatibility context; gl3: GLSL 1.50 on a 3.2 core context (default)")
      ->check(CLI::IsMember({"gl2", "gl3"}).description(""))
      ->type_name("gl2|gl3");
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
  cli.add_option("--state-out", options.stateOut, "write the scene's state as JSON here at the end")
      ->type_name("FILE.json");
  cli.add_option("--pose", options.pose, "start from the pose in this state file (written by --state-out)")
      ->check(CLI::Validator(CLI::ExistingFile).description(""))
      ->type_name("FILE.json");
  cli.set_version_flag("--version", kVersion);
}
