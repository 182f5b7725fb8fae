// The confinement layer (see sandbox.h). Confined runs: clone(2) into new mount, PID, network, IPC
// and UTS namespaces; the clone is PID 1 there (it builds the view, then supervises); its child
// drops to the unprivileged user, sets the limits and execs. Killing PID 1 kills the namespace.
#include "grading/sandbox.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "grading/sandbox_internal.h"

namespace fs = std::filesystem;

// ---- limits

namespace {

std::uint64_t parseBytes(const std::string& text) {
  size_t used = 0;
  const double number = std::stod(text, &used);
  std::string suffix = text.substr(used);
  std::uint64_t unit = 1;
  if (suffix == "K" || suffix == "KiB") unit = 1ull << 10;
  else if (suffix == "M" || suffix == "MiB") unit = 1ull << 20;
  else if (suffix == "G" || suffix == "GiB") unit = 1ull << 30;
  else if (!suffix.empty() && suffix != "B") throw std::invalid_argument("unknown unit '" + suffix + "'");
  if (number < 0) throw std::invalid_argument("negative");
  return static_cast<std::uint64_t>(number * static_cast<double>(unit));
}

double parseSeconds(const std::string& text) {
  size_t used = 0;
  const double seconds = std::stod(text, &used);
  if (used != text.size() && text.substr(used) != "s") throw std::invalid_argument("not a number of seconds");
  if (!(seconds >= 0)) throw std::invalid_argument("negative");
  return seconds;
}

int parseCount(const std::string& text) {
  size_t used = 0;
  const int count = std::stoi(text, &used);
  if (used != text.size() || count < 0) throw std::invalid_argument("not a count");
  return count;
}

std::string formatSeconds(double seconds) {
  std::ostringstream out;
  out << seconds;
  return out.str();
}

}  // namespace

void setSandboxLimit(SandboxLimits& limits, const std::string& assignment) {
  const size_t equals = assignment.find('=');
  if (equals == std::string::npos)
    throw std::invalid_argument("limit '" + assignment + "': expected NAME=VALUE (wall, cpu, memory, processes, file, files)");
  const std::string name = assignment.substr(0, equals), value = assignment.substr(equals + 1);
  try {
    if (name == "wall") limits.wallSeconds = parseSeconds(value);
    else if (name == "cpu") limits.cpuSeconds = parseSeconds(value);
    else if (name == "memory") limits.memoryBytes = parseBytes(value);
    else if (name == "processes") limits.processes = parseCount(value);
    else if (name == "file") limits.fileBytes = parseBytes(value);
    else if (name == "files") limits.openFiles = parseCount(value);
    else throw std::invalid_argument("unknown limit (wall, cpu, memory, processes, file, files)");
  } catch (const std::logic_error& e) {  // std::stod's own exceptions too
    throw std::invalid_argument("limit '" + assignment + "': " + e.what());
  }
  if (name == "wall" && limits.wallSeconds <= 0) throw std::invalid_argument("limit '" + assignment + "': wall must be > 0");
}

std::string describeBytes(std::uint64_t bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int unit = 0;
  double value = static_cast<double>(bytes);
  while (value >= 1024 && unit < 4) {
    value /= 1024;
    ++unit;
  }
  std::ostringstream out;
  out << std::round(value * 10) / 10 << " " << units[unit];
  return out.str();
}

std::string SandboxResult::describe() const {
  switch (end) {
    case End::Exited: return "exit status " + std::to_string(status);
    case End::Crashed: {
      const char* name = sigabbrev_np(signal);
      return std::string("crashed: SIG") + (name ? name : std::to_string(signal).c_str());
    }
    case End::TimedOut: return "timed out after " + formatSeconds(limits.wallSeconds) + " s";
    case End::CpuLimit: return "killed: CPU time limit (" + formatSeconds(limits.cpuSeconds) + " s)";
    case End::MemoryLimit: return "killed: memory limit (" + describeBytes(limits.memoryBytes) + ")";
    case End::TooManyProcesses: return "too many processes (limit " + std::to_string(limits.processes) + ")";
    case End::FileSizeLimit: return "file size limit (" + describeBytes(limits.fileBytes) + ")";
    case End::SetupFailed: return "sandbox failed: " + detail;
  }
  return "?";
}

// ---- the child's side, shared by confined and unconfined runs (async-signal-safe calls only)

namespace {

void setLimit(int resource, rlim_t value) {
  const rlimit limit{value == 0 ? RLIM_INFINITY : value, value == 0 ? RLIM_INFINITY : value};
  setrlimit(resource, &limit);
}

[[noreturn]] void failChild(const char* step) {
  const char* reason = std::strerror(errno);  // not async-signal-safe in theory; glibc's is a table lookup
  const char prefix[] = "sandbox: ";
  (void)!write(2, prefix, sizeof prefix - 1);
  (void)!write(2, step, std::strlen(step));
  (void)!write(2, ": ", 2);
  (void)!write(2, reason, std::strlen(reason));
  (void)!write(2, "\n", 1);
  _exit(127);
}

}  // namespace

void applyLimits(const SandboxLimits& limits) {
  const rlim_t cpu = static_cast<rlim_t>(std::ceil(limits.cpuSeconds));
  const rlimit cpuLimit{cpu == 0 ? RLIM_INFINITY : cpu, cpu == 0 ? RLIM_INFINITY : cpu + 1};  // SIGXCPU, then SIGKILL
  setrlimit(RLIMIT_CPU, &cpuLimit);
  setLimit(RLIMIT_AS, limits.memoryBytes);
  setLimit(RLIMIT_FSIZE, limits.fileBytes);
  setLimit(RLIMIT_NOFILE, static_cast<rlim_t>(limits.openFiles));
  setLimit(RLIMIT_NPROC, static_cast<rlim_t>(limits.processes));
  const rlimit noCore{0, 0};
  setrlimit(RLIMIT_CORE, &noCore);
}

[[noreturn]] void execChild(const ChildPlan& plan) {
  if (chdir(plan.workFolder) != 0) failChild("chdir to the work folder");
  const int in = open("/dev/null", O_RDONLY);
  const int out = open("stdout.txt", O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0644);
  const int err = open("stderr.txt", O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0644);
  if (in < 0 || out < 0 || err < 0) failChild("open stdin, stdout.txt or stderr.txt");
  dup2(in, 0);
  dup2(out, 1);
  dup2(err, 2);
  closeFrom(3);  // nothing of the grader's: report files, the status pipe
  for (int s = 1; s < NSIG; ++s) signal(s, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  applyLimits(*plan.limits);
  execve(plan.argv[0], plan.argv, plan.envp);
  failChild(plan.argv[0]);
}

// ---- the harness's side

namespace {

std::string readTail(const fs::path& path, size_t maxBytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff start = std::max<std::streamoff>(0, size - static_cast<std::streamoff>(maxBytes));
  in.seekg(start);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool ranOutOfMemory(const SandboxLimits& limits, const InitReport& report, const fs::path& workFolder) {
  if (limits.memoryBytes == 0) return false;
  if (static_cast<double>(report.maxRssKiB) * 1024 >= 0.8 * static_cast<double>(limits.memoryBytes)) return true;
  const std::string err = readTail(workFolder / "stderr.txt", 4096);
  return err.find("std::bad_alloc") != std::string::npos || err.find("Cannot allocate memory") != std::string::npos ||
         err.find("out of memory") != std::string::npos;
}

void classify(SandboxResult& result, const InitReport& report, const fs::path& workFolder) {
  const SandboxLimits& limits = result.limits;
  if (report.setupError[0] != '\0') {
    result.end = SandboxResult::End::SetupFailed;
    result.detail = report.setupError;
    return;
  }
  if (report.tooManyProcesses) {
    result.end = SandboxResult::End::TooManyProcesses;
    return;
  }
  const int status = report.waitStatus;
  if (WIFSIGNALED(status)) {
    result.signal = WTERMSIG(status);
    const bool cpuSpent = limits.cpuSeconds > 0 && report.cpuSeconds >= std::ceil(limits.cpuSeconds);
    if (result.signal == SIGXCPU || (result.signal == SIGKILL && cpuSpent)) result.end = SandboxResult::End::CpuLimit;
    else if (result.signal == SIGXFSZ) result.end = SandboxResult::End::FileSizeLimit;
    else if (ranOutOfMemory(limits, report, workFolder)) result.end = SandboxResult::End::MemoryLimit;
    else result.end = SandboxResult::End::Crashed;
    return;
  }
  result.status = WEXITSTATUS(status);
  result.end = result.status != 0 && ranOutOfMemory(limits, report, workFolder) ? SandboxResult::End::MemoryLimit
                                                                                 : SandboxResult::End::Exited;
}

// The child's files become the caller's plain files: links, FIFOs, sockets and devices removed,
// so a later read cannot be sent elsewhere or block.
void reclaimWorkFolder(const fs::path& folder) {
  std::vector<fs::path> strays;
  std::error_code error;
  for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const fs::file_status status = it->symlink_status();
    const bool plain = fs::is_regular_file(status) || fs::is_directory(status);
    if (!plain) strays.push_back(it->path());
    else {
      if (lchown(it->path().c_str(), getuid(), getgid()) != 0) {}
      fs::permissions(it->path(), fs::is_directory(status) ? fs::perms(0755) : fs::perms(0644), error);
    }
  }
  for (const fs::path& stray : strays) fs::remove(stray, error);
  if (lchown(folder.c_str(), getuid(), getgid()) != 0) {}
}

void giveWorkFolderTo(const fs::path& folder, uid_t uid, gid_t gid) {
  std::error_code error;
  if (lchown(folder.c_str(), uid, gid) != 0) throw std::runtime_error("sandbox: cannot hand " + folder.string() + " to the child's user: " + std::strerror(errno));
  for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end; it.increment(error))
    if (lchown(it->path().c_str(), uid, gid) != 0) {}
}

// Waits for `pid` up to the wall limit, reading the init's report from `reportFd`; kills `group`
// (a process group, or the namespace's init) at the limit.
bool waitWithDeadline(pid_t pid, int reportFd, double wallSeconds, InitReport& report, int& status,
                      double& seconds) {
  const auto start = std::chrono::steady_clock::now();
  bool timedOut = false;
  size_t got = 0;
  char* bytes = reinterpret_cast<char*>(&report);
  for (;;) {
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double left = wallSeconds - seconds;
    if (left <= 0) {
      timedOut = true;
      break;
    }
    pollfd p{reportFd, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::min(left * 1000 + 1, 100.0)));
    if (ready < 0 && errno != EINTR) break;
    if (ready > 0) {
      const ssize_t n = read(reportFd, bytes + got, sizeof report - got);
      if (n > 0) got += static_cast<size_t>(n);
      if (n == 0 || got == sizeof report) break;  // the writer is gone, or the report is complete
    }
  }
  if (timedOut) {
    kill(-pid, SIGKILL);
    kill(pid, SIGKILL);
  }
  waitpid(pid, &status, 0);
  kill(-pid, SIGKILL);  // whatever the program left in its group (unconfined runs)
  return timedOut;
}

}  // namespace

SandboxResult runSandboxed(const std::vector<std::string>& argv, const SandboxView& view,
                           const SandboxOptions& options) {
  if (argv.empty() || argv[0].empty() || argv[0][0] != '/')
    throw std::runtime_error("sandbox: the program must be an absolute path");
  const fs::path work = fs::absolute(view.workFolder);
  if (!fs::is_directory(work)) throw std::runtime_error("sandbox: no work folder " + work.string());

  PlanStorage storage(argv, view, options, work);
  const bool dropUser = options.confined && geteuid() == 0;
  if (dropUser) giveWorkFolderTo(work, options.uid, options.gid);

  int pipeFds[2];
  if (pipe2(pipeFds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("sandbox: pipe: ") + std::strerror(errno));
  storage.plan.reportFd = pipeFds[1];
  const pid_t pid = options.confined ? startConfined(storage.plan) : startUnconfined(storage.plan);
  const int startErrno = errno;
  close(pipeFds[1]);
  if (pid < 0) {
    close(pipeFds[0]);
    throw std::runtime_error(std::string("sandbox: cannot start the child: ") + std::strerror(startErrno));
  }
  SandboxResult result;
  result.limits = options.limits;
  InitReport report;
  int status = 0;
  const bool timedOut = waitWithDeadline(pid, pipeFds[0], options.limits.wallSeconds, report, status, result.seconds);
  close(pipeFds[0]);
  storage.removeRoot();
  reclaimWorkFolder(work);
  if (timedOut) result.end = SandboxResult::End::TimedOut;
  else if (!report.complete) {  // the supervisor itself died: report what ended it
    result.end = SandboxResult::End::SetupFailed;
    result.detail = "the sandbox's supervisor ended without a report (status " + std::to_string(status) + ")";
  } else classify(result, report, work);
  return result;
}

std::string confinementProblem() {
#ifndef __linux__
  return "confining submissions needs Linux namespaces, and this is not Linux";
#else
  if (geteuid() != 0)
    return "confining submissions needs root (run the grader with sudo): it builds each child's file system view "
           "in a mount namespace and runs the child as an unprivileged user";
  std::error_code error;
  const fs::path work = fs::temp_directory_path() / ("asst4-sandbox-probe-" + std::to_string(getpid()));
  fs::create_directories(work, error);
  std::string problem;
  try {
    SandboxOptions options;
    options.limits.wallSeconds = 10;
    const SandboxResult result = runSandboxed({"/usr/bin/true"}, SandboxView{{}, work.string()}, options);
    if (!result.succeeded()) problem = "a confined test run of /usr/bin/true failed: " + result.describe();
  } catch (const std::exception& e) {
    problem = e.what();
  }
  fs::remove_all(work, error);
  return problem;
#endif
}
