// The confinement layer (see sandbox.h): the choice of level, and the grader's side of a run:
// start the supervisor (in bubblewrap for namespaces and rootless, a fork of this process for uid
// and none), wait up to the wall limit, end every process the child started, make the work folder
// safe to read and say how the child ended (the limits and reasons themselves: grading/grader/run.cpp).
#include "grading/sandbox/sandbox.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "grading/sandbox/sandbox_internal.h"

namespace fs = std::filesystem;

char* const* PlanStrings::list(const std::vector<std::string>& items) {
  std::vector<char*>& pointers = lists_.emplace_back();
  for (const std::string& item : items) pointers.push_back(const_cast<char*>(keep(item)));
  pointers.push_back(nullptr);
  return pointers.data();
}

// ---- the grader's side

namespace {

void classify(SandboxResult& result, const InitReport& report, const fs::path& workFolder) {
  if (report.setupError[0] != '\0') {
    result.end = SandboxResult::End::SetupFailed;
    result.detail = report.setupError;
    return;
  }
  if (report.tooManyProcesses) {
    result.end = SandboxResult::End::TooManyProcesses;
    return;
  }
  if (report.timedOut) {
    result.end = SandboxResult::End::TimedOut;
    return;
  }
  classifyWaitStatus(result, report.waitStatus, report.maxRssKiB, report.cpuSeconds, workFolder.string());
}

void giveWorkFolderTo(const fs::path& folder, uid_t uid, gid_t gid) {
  std::error_code error;
  if (lchown(folder.c_str(), uid, gid) != 0)
    throw std::runtime_error("sandbox: cannot hand " + folder.string() +
                             " to the child's user: " + std::strerror(errno));
  for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end; it.increment(error))
    if (lchown(it->path().c_str(), uid, gid) != 0) {}
}

constexpr double kBackstopSeconds = 5;

// What one run started: the supervisor's pid (bwrap, or a fork of this process) and its pipes.
struct Started {
  pid_t pid = -1;
  int reportFd = -1, infoFd = -1, errorFd = -1;
  pid_t initPid = -1;  // bwrap: the supervisor inside, from --info-fd
  std::string info;
};

// Reads the report (and bwrap's info) until the report is complete, its writer is gone or the
// wall limit passes; returns true at the wall limit.
bool waitForReport(Started& s, double wallSeconds, InitReport& report, double& seconds) {
  const auto start = std::chrono::steady_clock::now();
  size_t got = 0;
  char* bytes = reinterpret_cast<char*>(&report);
  for (;;) {
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double left = wallSeconds - seconds;
    if (left <= 0) return true;
    pollfd p[2] = {{s.reportFd, POLLIN, 0}, {s.infoFd, POLLIN, 0}};
    const int ready = poll(p, s.infoFd >= 0 ? 2 : 1, static_cast<int>(std::min(left * 1000 + 1, 100.0)));
    if (ready < 0 && errno != EINTR) return false;
    if (ready <= 0) continue;
    if (s.infoFd >= 0 && p[1].revents) {
      char chunk[512];
      const ssize_t n = read(s.infoFd, chunk, sizeof chunk);
      if (n > 0) s.info.append(chunk, static_cast<size_t>(n));
      const size_t key = s.info.find("\"child-pid\":");
      if (key != std::string::npos && s.initPid < 0) s.initPid = std::atoi(s.info.c_str() + key + 12);
      if (n <= 0) {
        close(s.infoFd);
        s.infoFd = -1;
      }
    }
    if (p[0].revents) {
      const ssize_t n = read(s.reportFd, bytes + got, sizeof report - got);
      if (n > 0) got += static_cast<size_t>(n);
      if (n == 0 || got == sizeof report) return false;  // the writer is gone, or the report is complete
    }
  }
}

std::string bwrapMessages(int errorFd) {
  if (errorFd < 0) return "";
  char text[512] = {};
  const ssize_t n = pread(errorFd, text, sizeof text - 1, 0);
  std::string message(text, n > 0 ? static_cast<size_t>(n) : 0);
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  for (char& c : message)
    if (c == '\n') c = ' ';
  return message;
}

SandboxResult setupFailed(Confinement level, const SandboxLimits& limits, const std::string& why) {
  SandboxResult result;
  result.confinement = level;
  result.limits = limits;
  result.detail = why;
  return result;
}

// Why `level` cannot even be tried by this process ("" when it can).
std::string precondition(Confinement level) {
#ifndef __linux__
  if (level != Confinement::None) return "needs Linux";
#endif
  const bool root = geteuid() == 0;
  switch (level) {
    case Confinement::Namespaces:
      if (!root) return "needs root";
      return findBwrap().empty() ? "bubblewrap (bwrap) is not installed (scripts/install-deps.sh)" : "";
    case Confinement::Rootless:
      if (root) return "the grader is root (namespaces is the level for root)";
      return findBwrap().empty() ? "bubblewrap (bwrap) is not installed (scripts/install-deps.sh)" : "";
    case Confinement::Uid: return root ? "" : "needs root (to run the child as a uid of its own)";
    default: return "";
  }
}

SandboxResult runAt(Confinement level, const std::vector<std::string>& argv, const SandboxView& view,
                    const SandboxOptions& options) {
  const fs::path work = fs::absolute(view.workFolder).lexically_normal();
  if (const std::string why = precondition(level); !why.empty())
    return setupFailed(level, options.limits, std::string(confinementName(level)) + " confinement " + why);
  const bool ownUid = level == Confinement::Namespaces || level == Confinement::Uid;
  std::unique_ptr<UidLease> lease;
  if (ownUid) {
    lease = std::make_unique<UidLease>(options);
    giveWorkFolderTo(work, lease->uid, lease->gid);
    if (level == Confinement::Uid && chmod(work.c_str(), 0700) != 0) {}
  }
  int pipeFds[2];
  if (pipe2(pipeFds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("sandbox: pipe: ") + std::strerror(errno));
  Started s;
  s.reportFd = pipeFds[0];
  PlanStrings strings;
  ChildPlan plan;
  try {
    if (level == Confinement::Namespaces || level == Confinement::Rootless) {
      const BwrapStart b =
          startBwrap(argv, view, options, level, lease ? lease->uid : 0, lease ? lease->gid : 0, pipeFds[1]);
      s.pid = b.pid;
      s.infoFd = b.infoFd;
      s.errorFd = b.errorFd;
    } else {
      std::vector<std::string> env = {"PATH=/usr/bin:/bin", "HOME=" + work.string(), "LANG=C.UTF-8",
                                      "TMPDIR=" + (level == Confinement::Uid ? work.string() : "/tmp")};
      env.insert(env.end(), options.environment.begin(), options.environment.end());
      plan.argv = strings.list(argv);
      plan.envp = strings.list(env);
      plan.workFolder = strings.keep(work.string());
      plan.limits = options.limits;
      plan.processLimit = static_cast<rlim_t>(options.limits.processes);
      plan.reportFd = pipeFds[1];
      if (level == Confinement::Uid) {
        std::vector<std::string> readable = view.readOnly;
        readable.push_back(argv[0]);
        plan.mustRead = strings.list(readable);
        plan.mustReadCount = readable.size();
        plan.dropUser = true;
        plan.uid = lease->uid;
        plan.gid = lease->gid;
        plan.count = TaskCount::User;
        plan.reapOrphans = true;
        plan.denyNetwork = true;
      }
      s.pid = fork();
      if (s.pid == 0) {
        setpgid(0, 0);
#ifdef __linux__
        prctl(PR_SET_PDEATHSIG, SIGKILL);
#endif
        // Nothing of the grader's but the report pipe: the pipes and locks of runs that other
        // threads started (asst4-grade --jobs) must not stay open in this supervisor.
        if (plan.reportFd != 3) {
          dup2(plan.reportFd, 3);
          plan.reportFd = 3;
        }
        closeFrom(4);
        superviseChild(plan);
      }
      if (s.pid < 0) throw std::runtime_error(std::string("sandbox: cannot start the child: ") + std::strerror(errno));
      setpgid(s.pid, s.pid);
    }
  } catch (...) {
    close(pipeFds[0]);
    close(pipeFds[1]);
    throw;
  }
  close(pipeFds[1]);

  SandboxResult result;
  result.limits = options.limits;
  result.confinement = level;
  InitReport report;
  // The supervisor ends the run at the wall limit itself; this clock is the backstop for a
  // supervisor that cannot (bwrap stuck in its set-up, or starved of CPU time).
  const bool timedOut = waitForReport(s, options.limits.wallSeconds + kBackstopSeconds, report, result.seconds);
  if (timedOut) {
    if (level == Confinement::Uid) endEveryTaskOf(lease->uid);
    if (s.initPid > 0) kill(s.initPid, SIGKILL);  // the namespace's init: every process in it goes too
    if (level == Confinement::None) kill(-s.pid, SIGKILL);
    if (s.initPid <= 0) kill(s.pid, SIGKILL);
  }
  int status = 0;
  waitpid(s.pid, &status, 0);
  if (level == Confinement::None) kill(-s.pid, SIGKILL);  // whatever the program left in its group
  if (level == Confinement::Uid) endEveryTaskOf(lease->uid);
  close(s.reportFd);
  if (s.infoFd >= 0) close(s.infoFd);
  reclaimWorkFolder(work.string());  // before the leftovers go: the work folder itself may lie in /tmp
  if (level == Confinement::Uid) removeLeftoversOf(lease->uid);
  if (timedOut)
    result.end = SandboxResult::End::TimedOut;
  else if (!report.complete) {  // the supervisor, or bwrap before it, ended without a report
    const std::string messages = bwrapMessages(s.errorFd);
    result.end = SandboxResult::End::SetupFailed;
    result.detail = !messages.empty()
                        ? messages
                        : "the sandbox's supervisor ended without a report (status " + std::to_string(status) + ")";
  } else
    classify(result, report, work);
  if (s.errorFd >= 0) close(s.errorFd);
  return result;
}

}  // namespace

SandboxResult runSandboxed(const std::vector<std::string>& argv, const SandboxView& view,
                           const SandboxOptions& options) {
  if (argv.empty() || argv[0].empty() || argv[0][0] != '/')
    throw std::runtime_error("sandbox: the program must be an absolute path");
  const fs::path work = fs::absolute(view.workFolder);
  if (!fs::is_directory(work)) throw std::runtime_error("sandbox: no work folder " + work.string());
  Confinement level = options.confined ? options.confinement : Confinement::None;
  if (level == Confinement::Auto) {
    level = confinementLevels().best;
    if (level == Confinement::None)
      return setupFailed(level, options.limits, confinementProblem());  // none only when asked
  }
  return runAt(level, argv, view, options);
}

const ConfinementReport& confinementLevels() {
  static ConfinementReport report;
  static std::once_flag found;
  std::call_once(found, [] {
    std::error_code error;
    const fs::path work = fs::temp_directory_path() / ("asst4-sandbox-probe-" + std::to_string(getpid()));
    for (Confinement level : {Confinement::Namespaces, Confinement::Rootless, Confinement::Uid}) {
      std::string why = precondition(level);
      if (why.empty()) {
        fs::remove_all(work, error);
        fs::create_directories(work, error);
        SandboxOptions options;
        options.confinement = level;
        options.limits.wallSeconds = 20;
        try {
          const SandboxResult r = runAt(level, {"/usr/bin/true"}, SandboxView{{}, work.string()}, options);
          if (!r.succeeded()) why = "a test run of /usr/bin/true failed: " + r.describe();
        } catch (const std::exception& e) {
          why = e.what();
        }
      }
      if (why.empty()) {
        report.best = level;
        break;
      }
      report.unavailable.emplace_back(level, why);
    }
    fs::remove_all(work, error);
  });
  return report;
}

std::string confinementProblem() {
  const ConfinementReport& report = confinementLevels();
  if (report.best != Confinement::None) return "";
  std::string text = "no confinement works here (";
  for (size_t i = 0; i < report.unavailable.size(); ++i)
    text += (i ? "; " : "") + std::string(confinementName(report.unavailable[i].first)) + ": " +
            report.unavailable[i].second;
  return text + ")";
}

bool sandboxBuilt() { return true; }
