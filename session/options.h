// Command-line options shared by asst4 (the window) and asst4-headless, parsed with CLI11.
#pragma once

#include <memory>
#include <ostream>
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

// Parses the command line into cli's options. Returns -1 to go on, or the exit status to leave with:
// 0 after --help or --version (printed), 2 after a bad command line ("program: error" and the usage
// on stderr).
int parseCommandLine(CLI::App& cli, int argc, char** argv, const std::string& program);

// Builds the app the options ask for, printing to `out`, and applies --pose: both need no GL, so a
// program checks them before it makes a context. Returns 0, or the exit status after reporting
// "program: error" on stderr: 2 for a bad --pose file (bad input, as for a bad option), 1 otherwise.
int createApp(const CommonOptions& options, std::ostream& out, const std::string& program,
              std::unique_ptr<App>& app);

extern const char* const kVersion;
