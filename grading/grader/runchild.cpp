#include "grading/grader/runchild.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cmath>

#if defined(__linux__)
#include <sys/syscall.h>
#endif

namespace {

void setLimit(int resource, rlim_t value) {
  const rlimit limit{value == 0 ? RLIM_INFINITY : value, value == 0 ? RLIM_INFINITY : value};
  setrlimit(resource, &limit);
}

}  // namespace

void applyLimits(const SandboxLimits& limits, rlim_t processLimit) {
  const rlim_t cpu = static_cast<rlim_t>(std::ceil(limits.cpuSeconds));
  const rlimit cpuLimit{cpu == 0 ? RLIM_INFINITY : cpu, cpu == 0 ? RLIM_INFINITY : cpu + 1};  // SIGXCPU, then SIGKILL
  setrlimit(RLIMIT_CPU, &cpuLimit);
  setLimit(RLIMIT_AS, limits.memoryBytes);
  setLimit(RLIMIT_FSIZE, limits.fileBytes);
  setLimit(RLIMIT_NOFILE, static_cast<rlim_t>(limits.openFiles));
  setLimit(RLIMIT_NPROC, processLimit);
  const rlimit noCore{0, 0};
  setrlimit(RLIMIT_CORE, &noCore);
}

void closeFrom(int firstFd) {
#if defined(__linux__) && defined(SYS_close_range)
  if (syscall(SYS_close_range, firstFd, ~0U, 0) == 0) return;
#endif
  const long last = sysconf(_SC_OPEN_MAX);
  for (long fd = firstFd; fd < (last > 0 ? last : 4096); ++fd) close(static_cast<int>(fd));
}

bool redirectForRun(int& errorFd) {
  const int in = open("/dev/null", O_RDONLY);
  const int out = open("stdout.txt", O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0644);
  const int err = open("stderr.txt", O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0644);
  if (in < 0 || out < 0 || err < 0) return false;
  dup2(in, 0);
  dup2(out, 1);
  dup2(err, 2);
  if (errorFd != 3) {
    dup2(errorFd, 3);
    errorFd = 3;
  }
  fcntl(errorFd, F_SETFD, FD_CLOEXEC);
  closeFrom(4);  // nothing of the grader's: report files, the status pipe
  for (int s = 1; s < NSIG; ++s) signal(s, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  return true;
}
