// asst4-sandbox: runs one program confined (sandbox.h), for scripts such as grade.sh that build a
// submission: asst4-sandbox --work DIR [--ro PATH]... [--limit NAME=VALUE]... [--confinement LEVEL]
// [--result FILE] [--stdout FILE] [--stderr FILE] -- PROGRAM ARGS... (grading/instructor/grading.md).
// Exit status: the program's, if it exited; otherwise 125 (the reason is in FILE and on stderr).
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/files/fileio.h"
#include "grading/sandbox/sandbox.h"

namespace fs = std::filesystem;

namespace {

const char* endName(SandboxResult::End end) {
  using E = SandboxResult::End;
  switch (end) {
    case E::Exited: return "exited";
    case E::Crashed: return "crashed";
    case E::TimedOut: return "timed-out";
    case E::CpuLimit: return "cpu-limit";
    case E::MemoryLimit: return "memory-limit";
    case E::TooManyProcesses: return "too-many-processes";
    case E::FileSizeLimit: return "file-size-limit";
    case E::SetupFailed: return "setup-failed";
  }
  return "?";
}

// Moves the child's stdout.txt or stderr.txt out of the work folder to `to` (a copy where a
// rename cannot cross file systems).
void moveOutput(const fs::path& from, const std::string& to) {
  if (to.empty()) return;
  std::error_code error;
  if (!fs::exists(from, error)) {  // the program never ran: an empty output
    writeFileAtomic(to, "", FileSync::NoWait);
    return;
  }
  fs::rename(from, to, error);
  if (!error) return;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  fs::remove(from);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli("asst4-sandbox: run PROGRAM confined, with DIR as its only writable folder");
  std::string work, result, out, err, level = "auto";
  std::vector<std::string> readOnly, limits, devices, environment, program, lockDown;
  bool levels = false;
  cli.add_option("--work", work, "the program's working folder and its only writable place");
  cli.add_option("--ro", readOnly, "a file or folder the program sees read-only at the same path; repeatable");
  cli.add_option("--limit", limits, "NAME=VALUE: wall, cpu (seconds), memory, file (bytes, K/M/G), processes, files");
  cli.add_option("--confinement", level, "auto, namespaces, rootless, uid or none (none only when asked)");
  cli.add_option("--dev", devices, "a device of /dev the program may use (default: null zero full random urandom)");
  cli.add_option("--env", environment, "NAME=VALUE for the program's environment (beside PATH, HOME, TMPDIR, LANG)");
  cli.add_option("--result", result, "write the outcome as JSON here (after the program is gone)");
  cli.add_option("--stdout", out, "move the program's standard output here (default: DIR/stdout.txt)");
  cli.add_option("--stderr", err, "move the program's standard error here (default: DIR/stderr.txt)");
  cli.add_flag("--levels", levels,
               "print the strongest confinement level available here, and why not the stronger ones");
  cli.add_option("--lock-down", lockDown,
                 "take others' permissions from PATH and everything in it (uid level), then exit");
  cli.add_option("program", program, "PROGRAM (an absolute path) and its arguments, after --");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 125;
  }
  try {
    if (levels) {
      std::cout << confinementLevels().describe() << "\n";
      return 0;
    }
    if (!lockDown.empty()) {
      for (const std::string& path : lockDown) lockDownForSandbox(path);
      return 0;
    }
    if (work.empty() || program.empty()) throw std::invalid_argument("needs --work DIR and -- PROGRAM");
    SandboxView view{readOnly, work};
    if (!devices.empty()) view.devices = devices;
    SandboxOptions options;
    for (const std::string& limit : limits) setSandboxLimit(options.limits, limit);
    options.confinement = parseConfinement(level);
    options.environment = environment;
    const SandboxResult r = runSandboxed(program, view, options);
    moveOutput(fs::path(work) / "stdout.txt", out);
    moveOutput(fs::path(work) / "stderr.txt", err);
    if (!result.empty()) {
      const nlohmann::ordered_json j = {{"end", endName(r.end)},
                                        {"status", r.status},
                                        {"signal", r.signal},
                                        {"reason", r.describe()},
                                        {"confinement", confinementName(r.confinement)},
                                        {"seconds", r.seconds}};
      writeFileAtomic(result, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n", FileSync::NoWait);
    }
    if (r.end == SandboxResult::End::Exited) return r.status;
    std::cerr << "asst4-sandbox: " << r.describe() << "\n";
    return 125;
  } catch (const std::exception& e) {
    std::cerr << "asst4-sandbox: " << e.what() << "\n";
    return 125;
  }
}
