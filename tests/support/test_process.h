// The one way the tests and the benchmarks start a child process: spawnProcess (posix_spawn with
// file actions for the redirections and the working directory; addchdir_np: glibc 2.29 or later).
// runProcess runs a program for the tests that check exit codes, stdout, stderr and the files it
// leaves: stdin from a string, DISPLAY removed (so the window program never reaches a real
// display), extra NAME=value environment variables. ChildProcess runs one in the background with
// its stdin a pipe left open, for the tests that signal a running program. bench/startup.cpp
// times children with spawnProcess too. (The grader's sandbox starts its children itself: it
// needs clone(2) with new namespaces, which posix_spawn cannot give.)
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>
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
  void duplicateAs(int from, int to) { check(posix_spawn_file_actions_adddup2(&actions_, from, to)); }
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

// Where a child's standard streams go and what it inherits.
struct SpawnOptions {
  std::string cwd;                                // "" = this process's
  std::string stdinPath, stdoutPath, stderrPath;  // "" = inherited (stdoutPath and stderrPath are truncated)
  int stdinFd = -1;                               // instead of stdinPath: this descriptor becomes stdin
  bool withoutDisplay = true;                     // DISPLAY removed from the environment
  std::vector<std::string> extraEnv;              // NAME=value added to the environment
};

// Starts program (argv[0] = program, then args) and returns its pid; throws if it cannot start.
inline pid_t spawnProcess(const std::string& program, const std::vector<std::string>& args,
                          const SpawnOptions& options) {
  std::vector<std::string> argStrings{program};
  argStrings.insert(argStrings.end(), args.begin(), args.end());
  std::vector<std::string> envStrings;
  for (char** e = environ; *e; ++e)
    if (!options.withoutDisplay || std::strncmp(*e, "DISPLAY=", 8) != 0) envStrings.emplace_back(*e);
  envStrings.insert(envStrings.end(), options.extraEnv.begin(), options.extraEnv.end());

  SpawnFileActions actions;  // relative paths are opened after the chdir, in the child's folder
  if (!options.cwd.empty()) actions.changeDirectory(options.cwd);
  if (options.stdinFd >= 0)
    actions.duplicateAs(options.stdinFd, 0);  // dup2 clears close-on-exec on the copy only
  else if (!options.stdinPath.empty())
    actions.openAs(0, options.stdinPath, O_RDONLY);
  if (!options.stdoutPath.empty()) actions.openAs(1, options.stdoutPath, O_WRONLY | O_CREAT | O_TRUNC);
  if (!options.stderrPath.empty()) actions.openAs(2, options.stderrPath, O_WRONLY | O_CREAT | O_TRUNC);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, program.c_str(), actions.get(), nullptr, cStrings(argStrings).data(),
                                cStrings(envStrings).data());
  if (error != 0)
    throw std::runtime_error("cannot run " + program + (options.cwd.empty() ? "" : " in " + options.cwd) + ": " +
                             std::strerror(error));
  return pid;
}

// Waits for the child to end; its exit status, or -1 if a signal ended it.
inline int waitForExit(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                                const std::string& cwd, const std::string& stdinText = "",
                                const std::vector<std::string>& extraEnv = {}) {
  TempDir io;
  SpawnOptions options;
  options.cwd = cwd;
  options.stdinPath = io.file("stdin");  // absolute paths, so the chdir does not move them
  options.stdoutPath = io.file("stdout");
  options.stderrPath = io.file("stderr");
  options.extraEnv = extraEnv;
  writeWholeFile(options.stdinPath, stdinText);
  ProcessResult result;
  result.status = waitForExit(spawnProcess(program, args, options));
  result.out = readWholeFile(options.stdoutPath);
  result.err = readWholeFile(options.stderrPath);
  return result;
}

// A program running in the background: stdin is a pipe the test writes to (and may leave open, so
// that a program reading it blocks), stdout and stderr go to files. DISPLAY is removed as above.
class ChildProcess {
public:
  ChildProcess(const std::string& program, const std::vector<std::string>& args, const std::string& cwd) {
    outPath_ = io_.file("stdout");
    errPath_ = io_.file("stderr");
    int pipeFds[2];
    if (pipe2(pipeFds, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
    stdin_ = pipeFds[1];
    SpawnOptions options;
    options.cwd = cwd;
    options.stdinFd = pipeFds[0];
    options.stdoutPath = outPath_;
    options.stderrPath = errPath_;
    try {
      pid_ = spawnProcess(program, args, options);
    } catch (...) {
      close(pipeFds[0]);
      closeStdin();
      throw;
    }
    close(pipeFds[0]);
  }
  ~ChildProcess() {
    closeStdin();
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void writeStdin(const std::string& text) {
    if (write(stdin_, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
      throw std::runtime_error("writing the child's stdin failed");
  }
  void closeStdin() {
    if (stdin_ >= 0) close(stdin_);
    stdin_ = -1;
  }
  pid_t pid() const { return pid_; }
  std::string out() const { return readWholeFile(outPath_); }

  // Waits (up to timeout) until the program has a handler for `signalNumber` (the SigCgt mask of
  // /proc/PID/status) and sleeps (state S: blocked in a read, a wait...). False on timeout.
  bool waitUntilCatchingAndAsleep(int signalNumber, std::chrono::seconds timeout = std::chrono::seconds(20)) const {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
      std::string line, state;
      unsigned long long caught = 0;
      while (std::getline(status, line)) {
        if (line.rfind("State:", 0) == 0) state = line.substr(6);
        if (line.rfind("SigCgt:", 0) == 0) caught = std::stoull(line.substr(7), nullptr, 16);
      }
      if ((caught >> (signalNumber - 1) & 1) && state.find("S (sleeping)") != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  // Waits (up to timeout) until stdout holds `text`.
  bool waitForOutput(const std::string& text, std::chrono::seconds timeout = std::chrono::seconds(30)) const {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      if (out().find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  void signal(int signalNumber) const { kill(pid_, signalNumber); }

  // Waits for the program to end; status is -1 if a signal killed it.
  ProcessResult wait() {
    ProcessResult result;
    result.status = waitForExit(pid_);
    reaped_ = true;
    result.out = readWholeFile(outPath_);
    result.err = readWholeFile(errPath_);
    return result;
  }

private:
  TempDir io_;
  std::string outPath_, errPath_;
  pid_t pid_ = -1;
  int stdin_ = -1;
  bool reaped_ = false;
};
