// asst4-headless: the same App as the window, on an OSMesa context with no display: renders the
// scene offscreen, writes PNG screenshots and the state as JSON.
#include <CLI/CLI.hpp>

#include <iostream>

#include "app.h"
#include "image.h"
#include "offscreen.h"
#include "options.h"
#include "statejson.h"

int main(int argc, char** argv) {
  CommonOptions options;
  std::string screenshot;
  CLI::App cli{"Robots and Part Picking, headless: renders offscreen with OSMesa (no display needed)"};
  addCommonOptions(cli, options);
  cli.add_option("--screenshot", screenshot, "write the final frame as PNG");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  try {
    OffscreenContext context(options.app.width, options.app.height,
                             options.app.shaders == ShaderVariant::Gl3 ? GlProfile::Core : GlProfile::Compatibility);
    App app(options.app, std::cout);
    app.initGL();
    if (!screenshot.empty()) std::cout << "screenshot: " << app.saveScreenshot(screenshot) << '\n';
    if (!options.stateOut.empty()) writeFileAtomic(options.stateOut, stateToJson(app));
  } catch (const std::exception& e) {
    std::cerr << "asst4-headless: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
