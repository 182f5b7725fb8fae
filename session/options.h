// Command-line options shared by asst4 (the window) and asst4-headless, parsed with CLI11.
#pragma once

#include <string>

#include "app.h"

namespace CLI {
class App;
}

struct CommonOptions {
  AppOptions app;
  std::string stateOut;  // --state-out: the scene's state as JSON, written at the end
  std::string pose;      // --pose: a state file to start from (posefile.h)
};

// Adds --size, --shaders, --shader-dir, --pick, --state-out to cli, writing into options.
void addCommonOptions(CLI::App& cli, CommonOptions& options);

extern const char* const kVersion;
