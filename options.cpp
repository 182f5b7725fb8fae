// Shared command-line options (see options.h).
#include "options.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <map>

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
  static const std::map<std::string, ShaderVariant> shaderNames{{"gl2", ShaderVariant::Gl2}, {"gl3", ShaderVariant::Gl3}};
  cli.add_option("--shaders", options.app.shaders,
                 "gl2: GLSL 1.20 on a compatibility context; gl3: GLSL 1.50 on a 3.2 core context (default)")
      ->transform(CLI::CheckedTransformer(shaderNames, CLI::ignore_case));
  cli.add_option("--shader-dir", options.app.shaderDir, "folder with the shaders (default: next to the program)")
      ->check(CLI::ExistingDirectory);
  static const std::map<std::string, PickMethod> pickNames{{"id", PickMethod::IdPass}, {"ray", PickMethod::Ray}};
  cli.add_option("--pick", options.app.pickMethod,
                 "id: colour-ID pass read back with glReadPixels (default); ray: CPU ray cast")
      ->transform(CLI::CheckedTransformer(pickNames, CLI::ignore_case));
  cli.add_option("--state-out", options.stateOut, "write the scene's state as JSON here at the end");
  cli.add_option("--pose", options.pose, "start from the pose in this state file (written by --state-out)")
      ->check(CLI::ExistingFile);
  cli.set_version_flag("--version", kVersion);
}
