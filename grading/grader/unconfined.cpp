// run.h without the sandbox: the build of a tree that has no grading/sandbox/ (a student's starter,
// or -DASST4_SANDBOX=OFF). It runs a program at level none only, as the sandbox's none level does:
// the same limits, a process group of its own that is killed at the end of the run, stdout.txt and
// stderr.txt in the work folder, the same reasons. No level above none can be had, so asst4-grade
// grades with --unconfined only here (make check) and refuses to grade confined, saying why.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "grading/grader/run.h"
#include "grading/grader/runchild.h"

namespace fs = std::filesystem;

namespace {

const char* const kNoSandbox =
    "this asst4-grade was built without the sandbox (its source tree has no grading/sandbox/, or it was "
    "configured with -DASST4_SANDBOX=OFF), so it runs the programs under test with limits only";

// The child's failure before exec goes to the grader through `errorFd` (closed by a successful
// exec), so that it is reported as the run's set-up, not as the program's. Async-signal-safe calls
// only from here on: the grader may have other threads (asst4-grade --jobs).
[[noreturn]] void failChild(int errorFd, const char* step) {
  const char* why = std::strerror(errno);
  (void)!write(errorFd, step, std::strlen(step));
  (void)!write(errorFd, ": ", 2);
  (void)!write(errorFd, why, std::strlen(why));
  _exit(127);
}

[[noreturn]] void execChild(char* const* argv, char* const* envp, const char* workFolder, const SandboxLimits& limits,
                            int errorFd) {
  setpgid(0, 0);
#ifdef __linux__
  prctl(PR_SET_PDEATHSIG, SIGKILL);
#endif
  if (chdir(workFolder) != 0) failChild(errorFd, "chdir to the work folder");
  if (!redirectForRun(errorFd)) failChild(errorFd, "opening stdin, stdout.txt or stderr.txt");
  applyLimits(limits, static_cast<rlim_t>(limits.processes));
  execve(argv[0], argv, envp);
  failChild(errorFd, "exec");
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> list;
  for (std::string& s : strings) list.push_back(s.data());
  list.push_back(nullptr);
  return list;
}

}  // namespace

SandboxResult runSandboxed(const std::vector<std::string>& argv, const SandboxView& view,
                           const SandboxOptions& options) {
  if (argv.empty() || argv[0].empty() || argv[0][0] != '/')
    throw std::runtime_error("sandbox: the program must be an absolute path");
  const fs::path work = fs::absolute(view.workFolder).lexically_normal();
  if (!fs::is_directory(work)) throw std::runtime_error("sandbox: no work folder " + work.string());
  SandboxResult result;
  result.limits = options.limits;
  result.confinement = Confinement::None;
  if (options.confined && options.confinement != Confinement::None) {
    result.end = SandboxResult::End::SetupFailed;
    result.detail = kNoSandbox;
    return result;
  }
  std::vector<std::string> args = argv;
  std::vector<std::string> env = {"PATH=/usr/bin:/bin", "HOME=" + work.string(), "LANG=C.UTF-8", "TMPDIR=/tmp"};
  env.insert(env.end(), options.environment.begin(), options.environment.end());
  std::string folder = work.string();
  const std::vector<char*> argvPointers = pointers(args), envPointers = pointers(env);

  int errorPipe[2];
  if (pipe2(errorPipe, O_CLOEXEC | O_NONBLOCK) != 0)
    throw std::runtime_error(std::string("sandbox: pipe: ") + std::strerror(errno));
  const auto start = std::chrono::steady_clock::now();
  const pid_t child = fork();
  if (child == 0) {
    close(errorPipe[0]);
    execChild(argvPointers.data(), envPointers.data(), folder.c_str(), options.limits, errorPipe[1]);
  }
  close(errorPipe[1]);
  if (child < 0) {
    close(errorPipe[0]);
    throw std::runtime_error(std::string("sandbox: cannot start the child: ") + std::strerror(errno));
  }
  setpgid(child, child);

  int status = 0;
  rusage usage{};
  bool timedOut = false;
  for (;;) {
    const pid_t reaped = wait4(child, &status, WNOHANG, &usage);
    if (reaped == child || (reaped < 0 && errno != EINTR)) break;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!timedOut && result.seconds >= options.limits.wallSeconds) {
      timedOut = true;
      kill(-child, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  kill(-child, SIGKILL);  // whatever the program left running in its group
  char setupError[256] = {};
  const ssize_t n = read(errorPipe[0], setupError, sizeof setupError - 1);
  close(errorPipe[0]);
  reclaimWorkFolder(work.string());
  if (n > 0) {
    result.end = SandboxResult::End::SetupFailed;
    result.detail = std::string(setupError, static_cast<size_t>(n));
  } else if (timedOut) {
    result.end = SandboxResult::End::TimedOut;
  } else {
    const double cpuSeconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                              static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
    classifyWaitStatus(result, status, usage.ru_maxrss, cpuSeconds, work.string());
  }
  return result;
}

const ConfinementReport& confinementLevels() {
  static const ConfinementReport report{Confinement::None, {}};
  return report;
}

std::string confinementProblem() { return kNoSandbox; }

bool sandboxBuilt() { return false; }
