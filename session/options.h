// Command-line options shared by asst4 (the window) and asst4-headless, parsed with CLI11.
#pragma once

#include <memory>
#include <ostream>
#include <string>

#include "app/app.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

struct CommonOptions {
  AppOptions app;
  std::string stateOut;  // --state-out: the scene's state as JSON, written at the end
  std::string pose;      // --pose: a state file to start from (posefile.h)
};

// Adds --size, --shaders, --shader-dir, --pick, --course-robot, --stand-in, --state-out, --pose to cli,
// writing into options (--stand-in straight into app/oracle/standin.h's set).
// --pose must be a file that can be read: a bad path is a bad command line (exit 2).
void addCommonOptions(CLI::App& cli, CommonOptions& options);

// Parses the command line into cli's options. Returns -1 to go on, or the exit status to leave with:
// 0 after --help or --version (printed), 2 after a bad command line ("program: error" and the usage
// on stderr).
int parseCommandLine(CLI::App& cli, int argc, char** argv, const std::string& program);

// Checks that --state-out can be written (its folder exists and takes new files), builds the app
// the options ask for, printing to `out`, and applies --pose: none needs GL, so a program does
// this before it makes a context, and a session is never lost at its end. Returns 0, or the exit
// status after reporting "program: error" on stderr: 2 for a --state-out that cannot be written or
// a bad --pose file (bad input, as for a bad option), 1 otherwise. The history starts after the
// pose: undo goes back to it, not before it.
int createApp(const CommonOptions& options, std::ostream& out, const std::string& program, std::unique_ptr<App>& app);
// Makes option's value a file name ending in .png (any case), checked at parse time.
void requirePngName(CLI::Option* option);

extern const char* const kVersion;  // the project's version, as CMakeLists.txt sets it
