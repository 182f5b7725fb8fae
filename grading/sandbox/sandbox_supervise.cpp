// The supervisor of one sandboxed child (sandbox_internal.h): it forks the child, which drops to
// its user, sets the limits and execs; then it reaps, counts the child's tasks against the process
// limit and reports how the child ended. It runs as PID 1 inside bubblewrap (asst4-sandbox-init) or
// as a forked process of the grader (uid, none). Only async-signal-safe calls: the grader that forks
// it may have other threads (asst4-grade --jobs), and a lock one of them held at the fork (malloc's,
// or AddressSanitizer's allocator's) is held forever in the fork, so /proc is read with getdents64
// into the stack, not with opendir.
#include "grading/sandbox/sandbox_internal.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>

#ifdef __linux__
#include <grp.h>
#include <linux/audit.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/syscall.h>

#include <cstddef>
#endif

namespace {

// The child's failure before exec goes to the supervisor through `errorFd` (closed by a
// successful exec), so that it is reported as the sandbox's, not as the program's.
[[noreturn]] void failChild(int errorFd, const char* step, const char* what) {
  char message[240];
  std::snprintf(message, sizeof message, "%s %s: %s", step, what, std::strerror(errno));
  (void)!write(errorFd, message, std::strlen(message));
  _exit(127);
}

#ifdef __linux__
void dropPrivileges(const ChildPlan& plan, int errorFd) {
  if (setgroups(0, nullptr) != 0 || setresgid(plan.gid, plan.gid, plan.gid) != 0 ||
      setresuid(plan.uid, plan.uid, plan.uid) != 0)
    failChild(errorFd, "becoming the sandbox's user", "");
}
#endif

#if defined(__linux__) && (defined(__x86_64__) || defined(__aarch64__))
// The uid level has the machine's network namespace: a seccomp filter lets the child make Unix
// sockets only (socket(2) of any other family fails with EACCES), and no io_uring (which can
// open sockets of its own). System calls of another ABI (x86's 32-bit ones) fail with EPERM.
bool denyNetwork() {
#ifdef __x86_64__
  const unsigned arch = AUDIT_ARCH_X86_64, otherAbi = 0x40000000;  // x32's system call bit
#else
  const unsigned arch = AUDIT_ARCH_AARCH64, otherAbi = 0;
#endif
  sock_filter filter[] = {
      BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, arch)),
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, arch, 0, 8),  // another architecture: deny
      BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, nr)),
      BPF_JUMP(BPF_JMP | BPF_JSET | BPF_K, otherAbi, 6, 0),
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_io_uring_setup, 5, 0),
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_socket, 0, 3),
      BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, args[0])),  // the family (low half)
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, AF_UNIX, 1, 0),
      BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ERRNO | EACCES),
      BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW),
      BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ERRNO | EPERM),
  };
  sock_fprog program{static_cast<unsigned short>(sizeof filter / sizeof filter[0]), filter};
  return prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &program) == 0;
}
#else
bool denyNetwork() {
  errno = ENOSYS;
  return false;
}
#endif

[[noreturn]] void execChild(const ChildPlan& plan, int errorFd) {
#ifdef __linux__
  if (plan.dropUser) dropPrivileges(plan, errorFd);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0);
#endif
  for (size_t i = 0; i < plan.mustReadCount; ++i)
    if (access(plan.mustRead[i], R_OK) != 0)
      failChild(errorFd, "the sandbox's user cannot read", plan.mustRead[i]);  // README: "Locking files down"
  if (chdir(plan.workFolder) != 0) failChild(errorFd, "chdir to the work folder", plan.workFolder);
  if (!redirectForRun(errorFd)) failChild(errorFd, "opening", "stdin, stdout.txt or stderr.txt");
  applyLimits(plan.limits, plan.processLimit);
  if (plan.denyNetwork && !denyNetwork()) failChild(errorFd, "installing the network filter", "(seccomp)");
  execve(plan.argv[0], plan.argv, plan.envp);
  failChild(errorFd, "exec", plan.argv[0]);
}

// A folder's entries without malloc: getdents64 into a buffer on the stack (Linux), else readdir.
// forEachEntry(path, f) calls f(folderFd, name) for each entry but "." and ".." (folderFd: the open
// folder, for fstatat); false where it cannot open.
template <typename F>
bool forEachEntry(const char* path, F&& f) {
#if defined(__linux__) && defined(SYS_getdents64)
  const int fd = open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return false;
  alignas(8) char buffer[8192];
  for (;;) {
    const long n = syscall(SYS_getdents64, fd, buffer, sizeof buffer);
    if (n <= 0) break;
    for (long at = 0; at < n;) {
      // struct linux_dirent64: inode (8 bytes), offset (8), record length (2), type (1), name
      unsigned short length = 0;
      std::memcpy(&length, buffer + at + 16, sizeof length);
      const char* name = buffer + at + 19;
      if (length == 0) {
        close(fd);
        return true;
      }
      at += length;
      if (name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'))) continue;
      f(fd, name);
    }
  }
  close(fd);
  return true;
#else
  DIR* folder = opendir(path);
  if (!folder) return false;
  while (const dirent* entry = readdir(folder))
    if (std::strcmp(entry->d_name, ".") != 0 && std::strcmp(entry->d_name, "..") != 0) f(dirfd(folder), entry->d_name);
  closedir(folder);
  return true;
#endif
}

int tasksOf(const char* pid) {  // pid: at most 11 characters
  char path[40];
  std::snprintf(path, sizeof path, "/proc/%.11s/task", pid);
  int count = 0;
  forEachEntry(path, [&](int, const char*) { ++count; });
  return count;
}

double monotonicSeconds() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) / 1e9;
}

void reportSetupError(InitReport& report, const char* step) {
  std::snprintf(report.setupError, sizeof report.setupError, "%s: %s", step, std::strerror(errno));
}

}  // namespace

void killUser(uid_t uid) {
  const pid_t killer = fork();
  if (killer == 0) {
    if (setresuid(uid, uid, uid) == 0) kill(-1, SIGKILL);  // every process it may signal: those of uid
    _exit(0);
  }
  if (killer > 0) waitpid(killer, nullptr, 0);
}

int countTasks(TaskCount count, uid_t uid, int enough) {
  if (count == TaskCount::None) return 0;
  // The processes first (one directory read): a fork loop is seen without reading each one's
  // threads, which matters when its spinning processes leave the supervisor little CPU time.
  char processes[2048][12];
  int found = 0;
  const bool opened = forEachEntry("/proc", [&](int proc, const char* name) {
    if (name[0] < '1' || name[0] > '9' || std::strlen(name) >= sizeof processes[0]) return;
    if (count == TaskCount::Namespace && std::strcmp(name, "1") == 0) return;
    struct stat info {};
    if (count == TaskCount::User && (fstatat(proc, name, &info, 0) != 0 || info.st_uid != uid)) return;
    if (found < 2048) std::strcpy(processes[found], name);
    ++found;
  });
  if (!opened) return 0;
  if (found >= enough || found > 2048) return found;  // each process is at least one task
  int tasks = 0;
  for (int i = 0; i < found && tasks < enough; ++i) tasks += tasksOf(processes[i]);
  return tasks;
}

[[noreturn]] void superviseChild(const ChildPlan& plan) {
  InitReport report;
#ifdef __linux__
  if (plan.reapOrphans) prctl(PR_SET_CHILD_SUBREAPER, 1);
#endif
  sigset_t childSignal;
  sigemptyset(&childSignal);
  sigaddset(&childSignal, SIGCHLD);
  sigprocmask(SIG_BLOCK, &childSignal, nullptr);
  int errorPipe[2] = {-1, -1};
  if (pipe(errorPipe) != 0) reportSetupError(report, "pipe");
  const pid_t child = report.setupError[0] ? -1 : fork();
  if (child < 0 && !report.setupError[0]) reportSetupError(report, "fork of the child");
  if (child == 0) {
    close(errorPipe[0]);
    fcntl(errorPipe[1], F_SETFD, FD_CLOEXEC);
    execChild(plan, errorPipe[1]);
  }
  if (errorPipe[1] >= 0) close(errorPipe[1]);
  const double start = monotonicSeconds();
  auto endAll = [&] {
    if (plan.count == TaskCount::User)
      killUser(plan.uid);
    else if (plan.count == TaskCount::Namespace)
      kill(-1, SIGKILL);  // from a namespace's init: all but itself
  };
  for (bool childDone = child < 0;;) {
    int status = 0;
    rusage usage{};
    pid_t reaped;
    while ((reaped = wait4(-1, &status, WNOHANG, &usage)) > 0) {
      if (reaped != child) continue;  // an orphan of the child's, adopted by this supervisor
      report.waitStatus = status;
      report.maxRssKiB = usage.ru_maxrss;
      report.cpuSeconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                          static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
      childDone = true;
    }
    const bool noneLeft = reaped < 0 && errno == ECHILD;
    if (childDone && (!plan.reapOrphans || noneLeft)) break;
    const bool atLimit = !childDone && !report.tooManyProcesses && !report.timedOut && plan.limits.processes > 0 &&
                         countTasks(plan.count, plan.uid, plan.limits.processes) >= plan.limits.processes;
    if (childDone)
      endAll();  // the child is gone: what it left running goes too
    else if (atLimit) {
      report.tooManyProcesses = true;  // a fork loop: the kernel holds it at the limit, the count ends it
      endAll();
    } else if (!report.tooManyProcesses && !report.timedOut && monotonicSeconds() - start >= plan.limits.wallSeconds) {
      // At the wall limit the count just made decides: a fork loop that the supervisor, short of
      // CPU time among its spinning processes, had not yet seen is still at the process limit.
      report.timedOut = true;
      endAll();
      if (plan.count == TaskCount::None && child > 0) kill(-child, SIGKILL);
    }
#ifdef __linux__
    const timespec tick{0, 10 * 1000 * 1000};
    sigtimedwait(&childSignal, nullptr, &tick);
#else
    usleep(10 * 1000);
#endif
  }
  if (errorPipe[0] >= 0 && !report.setupError[0]) {
    const ssize_t n = read(errorPipe[0], report.setupError, sizeof report.setupError - 1);
    report.setupError[n > 0 ? n : 0] = '\0';
  }
  report.complete = true;
  (void)!write(plan.reportFd, &report, sizeof report);
  _exit(0);  // as a namespace's init, this kills whatever the child left running
}
