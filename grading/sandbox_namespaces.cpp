// Starting and supervising a sandboxed child (sandbox_internal.h): the mount plan for the private
// root, the namespace init that builds it and watches the child, and the unconfined fallback.
// Linux-only parts are behind __linux__; elsewhere only the unconfined start exists.
#include "grading/sandbox_internal.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#ifdef __linux__
#include <grp.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/mount.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#endif

namespace fs = std::filesystem;

// ---- the plan, built by the caller before anything is started

PlanStorage::PlanStorage(const std::vector<std::string>& argv, const SandboxView& view,
                         const SandboxOptions& options, const fs::path& work) {
  for (const std::string& a : argv) argvPointers_.push_back(const_cast<char*>(keep(a)));
  argvPointers_.push_back(nullptr);
  std::vector<std::string> env = {"PATH=/usr/bin:/bin", "HOME=" + work.string(), "TMPDIR=/tmp", "LANG=C.UTF-8"};
  env.insert(env.end(), options.environment.begin(), options.environment.end());
  for (const std::string& e : env) envPointers_.push_back(const_cast<char*>(keep(e)));
  envPointers_.push_back(nullptr);
  plan.argv = argvPointers_.data();
  plan.envp = envPointers_.data();
  plan.workFolder = keep(work.string());
  plan.limits = &options.limits;
  plan.dropUser = options.confined && geteuid() == 0;
  plan.uid = options.uid;
  plan.gid = options.gid;
  if (!options.confined) return;

  std::string pattern = (fs::temp_directory_path() / "asst4-sandbox-root-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("sandbox: mkdtemp: " + std::string(std::strerror(errno)));
  root_ = pattern;
  oldRoot_ = root_ + "/.oldroot";
  plan.root = root_.c_str();
  plan.oldRoot = oldRoot_.c_str();
  using K = MountStep::Kind;
  addStep(K::Tmpfs, "size=16m,mode=0755", "/");
  addSystemFolders();
  addStep(K::MakeDir, "", "/proc");
  addStep(K::Proc, "", "/proc");
  addStep(K::MakeDir, "", "/dev");
  addStep(K::Tmpfs, "size=64k,mode=0755", "/dev");
  for (const char* device : {"/dev/null", "/dev/zero", "/dev/full", "/dev/random", "/dev/urandom"}) {
    addStep(K::MakeFile, "", device);
    addStep(K::BindDevice, device, device);
  }
  addStep(K::Symlink, "/proc/self/fd", "/dev/fd");
  addStep(K::MakeDir, "", "/tmp");
  addStep(K::Tmpfs, "size=64m,mode=1777", "/tmp");
  addBind(work, K::BindWritable);
  for (const std::string& path : view.readOnly) addBind(fs::absolute(path).lexically_normal(), K::BindReadOnly);
  addStep(K::MakeDir, "", "/.oldroot");
  plan.steps = steps_.data();
  plan.stepCount = steps_.size();
}

void PlanStorage::removeRoot() {
  if (!root_.empty()) rmdir(root_.c_str());  // an empty mount point; the mounts lived in the child's namespace
  root_.clear();
}

void PlanStorage::addStep(MountStep::Kind kind, const std::string& source, const fs::path& inside) {
  MountStep step;
  step.kind = kind;
  step.source = source.empty() ? nullptr : keep(source);
  step.target = keep(inside == "/" ? root_ : root_ + inside.string());
  steps_.push_back(step);
}

void PlanStorage::addParents(const fs::path& inside) {
  fs::path prefix = "/";
  for (const fs::path& part : inside.parent_path().relative_path()) {
    prefix /= part;
    addStep(MountStep::Kind::MakeDir, "", prefix);
  }
}

// /usr, the library and program folders (or, with merged /usr, the links to them), and the
// dynamic linker's cache, all read-only: what any dynamically linked program needs.
void PlanStorage::addSystemFolders() {
  using K = MountStep::Kind;
  for (const char* name : {"/usr", "/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"}) {
    std::error_code error;
    const fs::file_status status = fs::symlink_status(name, error);
    if (fs::is_symlink(status)) addStep(K::Symlink, fs::read_symlink(name, error).string(), name);
    else if (fs::is_directory(status)) {
      addStep(K::MakeDir, "", name);
      addStep(K::BindReadOnly, name, name);
    }
  }
  addStep(K::MakeDir, "", "/etc");
  if (fs::exists("/etc/ld.so.cache")) {
    addStep(K::MakeFile, "", "/etc/ld.so.cache");
    addStep(K::BindReadOnly, "/etc/ld.so.cache", "/etc/ld.so.cache");
  }
}

void PlanStorage::addBind(const fs::path& hostPath, MountStep::Kind bind) {
  std::error_code error;
  if (!fs::exists(hostPath, error)) throw std::runtime_error("sandbox: nothing to show the child at " + hostPath.string());
  addParents(hostPath);
  addStep(fs::is_directory(hostPath, error) ? MountStep::Kind::MakeDir : MountStep::Kind::MakeFile, "", hostPath);
  addStep(bind, hostPath.string(), hostPath);
}

void closeFrom(int firstFd) {
#if defined(__linux__) && defined(SYS_close_range)
  if (syscall(SYS_close_range, firstFd, ~0U, 0) == 0) return;
#endif
  const long last = sysconf(_SC_OPEN_MAX);
  for (long fd = firstFd; fd < (last > 0 ? last : 4096); ++fd) close(static_cast<int>(fd));
}

// ---- the supervisor: starts the child and waits for it (async-signal-safe calls, plus opendir)

namespace {

void sendReport(const ChildPlan& plan, InitReport& report) {
  report.complete = true;
  (void)!write(plan.reportFd, &report, sizeof report);
}

bool failStep(InitReport& report, const char* step, const char* target) {
  std::snprintf(report.setupError, sizeof report.setupError, "%s %s: %s", step, target ? target : "",
                std::strerror(errno));
  return false;
}

#ifdef __linux__
// Tasks (processes and threads) in this PID namespace other than its init.
int countTasks() {
  int count = 0;
  DIR* proc = opendir("/proc");
  if (!proc) return 0;
  while (const dirent* entry = readdir(proc)) {
    if (entry->d_name[0] < '1' || entry->d_name[0] > '9' || std::strcmp(entry->d_name, "1") == 0) continue;
    char path[300];
    std::snprintf(path, sizeof path, "/proc/%s/task", entry->d_name);
    if (DIR* tasks = opendir(path)) {
      while (const dirent* task = readdir(tasks)) count += task->d_name[0] != '.';
      closedir(tasks);
    }
  }
  closedir(proc);
  return count;
}

void dropPrivileges(const ChildPlan& plan) {
  if (setgroups(0, nullptr) != 0 || setresgid(plan.gid, plan.gid, plan.gid) != 0 ||
      setresuid(plan.uid, plan.uid, plan.uid) != 0 || prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) {
    const char message[] = "sandbox: cannot drop to the unprivileged user\n";
    (void)!write(2, message, sizeof message - 1);
    _exit(127);
  }
}
#endif

// Forks the child, then reaps until it is gone; in a namespace (`confined`), also ends the run
// when the namespace holds as many tasks as the process limit allows (a fork loop).
[[noreturn]] void superviseChild(ChildPlan& plan, InitReport& report, bool confined) {
  sigset_t childSignal;
  sigemptyset(&childSignal);
  sigaddset(&childSignal, SIGCHLD);
  sigprocmask(SIG_BLOCK, &childSignal, nullptr);
  const pid_t child = fork();
  if (child < 0) {
    failStep(report, "fork", "the child");
    sendReport(plan, report);
    _exit(125);
  }
  if (child == 0) {
#ifdef __linux__
    if (plan.dropUser) dropPrivileges(plan);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
#endif
    execChild(plan);
  }
  for (bool done = false; !done;) {
    int status = 0;
    rusage usage{};
    for (pid_t reaped; (reaped = wait4(-1, &status, WNOHANG, &usage)) > 0;) {
      if (reaped != child) continue;  // an orphan of the child's, adopted by this init
      report.waitStatus = status;
      report.maxRssKiB = usage.ru_maxrss;
      report.cpuSeconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                          static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
      done = true;
    }
#ifdef __linux__
    if (!done && confined && !report.tooManyProcesses && plan.limits->processes > 0 &&
        countTasks() >= plan.limits->processes) {
      report.tooManyProcesses = true;
      kill(-1, SIGKILL);  // from a namespace's init: every process of the namespace but itself
    }
    const timespec tick{0, 10 * 1000 * 1000};
    if (!done) sigtimedwait(&childSignal, nullptr, &tick);
#else
    (void)confined;
    if (!done) usleep(10 * 1000);
#endif
  }
  sendReport(plan, report);
  _exit(0);  // as a namespace's init, this kills whatever the child left running
}

#ifdef __linux__
bool runStep(const MountStep& step) {
  using K = MountStep::Kind;
  const unsigned long bind = MS_BIND | MS_REMOUNT | MS_NOSUID;
  switch (step.kind) {
    case K::MakeDir: return mkdir(step.target, 0755) == 0 || errno == EEXIST;
    case K::MakeFile: {
      const int fd = open(step.target, O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
      return fd >= 0 && close(fd) == 0;
    }
    case K::Symlink: return symlink(step.source, step.target) == 0;
    case K::BindReadOnly:
      return mount(step.source, step.target, nullptr, MS_BIND, nullptr) == 0 &&
             mount(nullptr, step.target, nullptr, bind | MS_RDONLY | MS_NODEV, nullptr) == 0;
    case K::BindWritable:
      return mount(step.source, step.target, nullptr, MS_BIND, nullptr) == 0 &&
             mount(nullptr, step.target, nullptr, bind | MS_NODEV | MS_NOEXEC, nullptr) == 0;
    case K::BindDevice:
      return mount(step.source, step.target, nullptr, MS_BIND, nullptr) == 0 &&
             mount(nullptr, step.target, nullptr, bind | MS_NOEXEC, nullptr) == 0;
    case K::Tmpfs: return mount("tmpfs", step.target, "tmpfs", MS_NOSUID | MS_NODEV, step.source) == 0;
    case K::Proc: return mount("proc", step.target, "proc", MS_NOSUID | MS_NODEV | MS_NOEXEC, nullptr) == 0;
  }
  return false;
}

const char* stepName(MountStep::Kind kind) {
  using K = MountStep::Kind;
  switch (kind) {
    case K::MakeDir: return "mkdir";
    case K::MakeFile: return "creating the mount point";
    case K::Symlink: return "symlink";
    case K::BindReadOnly: return "binding read-only";
    case K::BindWritable: return "binding writable";
    case K::BindDevice: return "binding the device";
    case K::Tmpfs: return "mounting a tmpfs at";
    case K::Proc: return "mounting proc at";
  }
  return "?";
}

// The new root: a private copy of the mount tree, the plan's steps, then pivot_root into it and
// the old tree detached, so nothing else of the machine can be reached by any path.
bool buildView(const ChildPlan& plan, InitReport& report) {
  if (mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) return failStep(report, "making / private", "");
  for (size_t i = 0; i < plan.stepCount; ++i)
    if (!runStep(plan.steps[i])) return failStep(report, stepName(plan.steps[i].kind), plan.steps[i].target);
  if (syscall(SYS_pivot_root, plan.root, plan.oldRoot) != 0) return failStep(report, "pivot_root to", plan.root);
  if (chdir("/") != 0) return failStep(report, "chdir", "/");
  if (umount2("/.oldroot", MNT_DETACH) != 0) return failStep(report, "detaching", "the old root");
  if (rmdir("/.oldroot") != 0) return failStep(report, "rmdir", "/.oldroot");
  if (mount(nullptr, "/", nullptr, MS_BIND | MS_REMOUNT | MS_RDONLY | MS_NOSUID | MS_NODEV, nullptr) != 0)
    return failStep(report, "making read-only", "/");
  const char hostname[] = "sandbox";
  sethostname(hostname, sizeof hostname - 1);
  return true;
}

int confinedInit(void* argument) {
  ChildPlan& plan = *static_cast<ChildPlan*>(argument);
  InitReport report;
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // the grader gone: the namespace goes too
  if (!buildView(plan, report)) {
    sendReport(plan, report);
    _exit(125);
  }
  superviseChild(plan, report, true);
}
#endif

}  // namespace

pid_t startConfined(ChildPlan& plan) {
#ifdef __linux__
  const size_t stackSize = 1 << 20;
  void* stack = mmap(nullptr, stackSize, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_STACK, -1, 0);
  if (stack == MAP_FAILED) return -1;
  const int flags = CLONE_NEWNS | CLONE_NEWPID | CLONE_NEWNET | CLONE_NEWIPC | CLONE_NEWUTS | SIGCHLD;
  const pid_t pid = clone(confinedInit, static_cast<char*>(stack) + stackSize, flags, &plan);
  const int cloneErrno = errno;
  munmap(stack, stackSize);  // the clone has its own copy of the address space
  errno = cloneErrno;
  return pid;
#else
  (void)plan;
  errno = ENOSYS;
  return -1;
#endif
}

pid_t startUnconfined(ChildPlan& plan) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
#ifdef __linux__
    prctl(PR_SET_PDEATHSIG, SIGKILL);
#endif
    InitReport report;
    superviseChild(plan, report, false);
  }
  if (pid > 0) setpgid(pid, pid);
  return pid;
}
