// Runs one of the programs as a child process for the tests that check exit codes, stdout,
// stderr and the files it leaves: stdin from a string, DISPLAY removed (so the window program
// never reaches a real display), extra NAME=value environment variables. posix_spawn with file
// actions for the redirections and the working directory (addchdir_np: glibc 2.29 or later).
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/test_files.h"

extern char** environ;

struct ProcessResult {
  int status = -1;  // the exit status; -1 if a signal ended it
  std::string out, err;
};

// NULL-terminated pointers into `strings`, for argv and envp.
inline std::vector<char*> cStrings(std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (std::string& s : strings) pointers.push_back(s.data());
  pointers.push_back(nullptr);
  return pointers;
}

class SpawnFileActions {
public:
  SpawnFileActions() { posix_spawn_file_actions_init(&actions_); }
  ~SpawnFileActions() { posix_spawn_file_actions_destroy(&actions_); }
  SpawnFileActions(const SpawnFileActions&) = delete;
  SpawnFileActions& operator=(const SpawnFileActions&) = delete;

  void openAs(int fd, const std::string& path, int flags) {
    check(posix_spawn_file_actions_addopen(&actions_, fd, path.c_str(), flags, 0644));
  }
  void changeDirectory(const std::string& path) {
    check(posix_spawn_file_actions_addchdir_np(&actions_, path.c_str()));
  }
  const posix_spawn_file_actions_t* get() const { return &actions_; }

private:
  static void check(int error) {
    if (error != 0) throw std::runtime_error(std::string("posix_spawn_file_actions: ") + std::strerror(error));
  }
  posix_spawn_file_actions_t actions_;
};

inline ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                                const std::string& cwd, const std::string& stdinText = "",
                                const std::vector<std::string>& extraEnv = {}) {
  TempDir io;
  const std::string inPath = io.file("stdin"), outPath = io.file("stdout"), errPath = io.file("stderr");
  writeWholeFile(inPath, stdinText);
  std::vector<std::string> argStrings{program};
  argStrings.insert(argStrings.end(), args.begin(), args.end());
  std::vector<std::string> envStrings;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "DISPLAY=", 8) != 0) envStrings.emplace_back(*e);
  envStrings.insert(envStrings.end(), extraEnv.begin(), extraEnv.end());

  SpawnFileActions actions;  // the paths are absolute, so their order against chdir does not matter
  actions.openAs(0, inPath, O_RDONLY);
  actions.openAs(1, outPath, O_WRONLY | O_CREAT | O_TRUNC);
  actions.openAs(2, errPath, O_WRONLY | O_CREAT | O_TRUNC);
  actions.changeDirectory(cwd);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, program.c_str(), actions.get(), nullptr, cStrings(argStrings).data(),
                                cStrings(envStrings).data());
  if (error != 0) throw std::runtime_error("cannot run " + program + " in " + cwd + ": " + std::strerror(error));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ProcessResult result;
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = readWholeFile(outPath);
  result.err = readWholeFile(errPath);
  return result;
}
