// The parts of the confinement layer that its files share: the plan a supervisor starts the child
// from (every string prepared before fork, so the child only makes system calls), the report the
// supervisor sends back through a pipe, and the engines' entry points. sandbox_supervise.cpp is
// linked into the library and into asst4-sandbox-init (the supervisor inside bubblewrap).
#pragma once

#include <sys/resource.h>
#include <sys/types.h>

#include <deque>
#include <string>
#include <vector>

#include "grading/grader/runchild.h"
#include "grading/sandbox/sandbox.h"

// How the supervisor counts the child's tasks (processes and threads) against the process limit.
enum class TaskCount {
  Namespace,  // every task in this PID namespace but its init (the supervisor is PID 1)
  User,       // every task of plan.uid on the machine (a uid that only this run uses)
  None,       // not counted: RLIMIT_NPROC alone (unconfined runs)
};

struct ChildPlan {
  char* const* argv = nullptr;
  char* const* envp = nullptr;
  const char* workFolder = nullptr;       // the same path inside the view and outside
  const char* const* mustRead = nullptr;  // uid confinement: paths the child must be able to read
  size_t mustReadCount = 0;
  SandboxLimits limits;     // wallSeconds too: the supervisor ends the run at the wall limit
  rlim_t processLimit = 0;  // RLIMIT_NPROC for the child (0: none); see sandbox_bwrap.cpp
  bool dropUser = false;    // the supervisor is root: the child becomes uid/gid before exec
  uid_t uid = 0;
  gid_t gid = 0;
  TaskCount count = TaskCount::None;
  bool denyNetwork = false;  // uid confinement: no sockets but Unix ones (a seccomp filter)
  bool reapOrphans = false;  // uid confinement: the supervisor is a subreaper and waits for every task of uid
  int reportFd = -1;
};

// Written once, in one write(2) (smaller than PIPE_BUF), by the supervisor when the child is gone.
struct InitReport {
  bool complete = false;
  int waitStatus = 0;
  long maxRssKiB = 0;
  double cpuSeconds = 0;
  bool tooManyProcesses = false;
  bool timedOut = false;
  char setupError[256] = {};
};

// Owns the strings and arrays a ChildPlan points into.
class PlanStrings {
public:
  const char* keep(const std::string& text) { return strings_.emplace_back(text).c_str(); }
  char* const* list(const std::vector<std::string>& items);

private:
  std::deque<std::string> strings_;  // a deque: pointers into it stay valid as it grows
  std::deque<std::vector<char*>> lists_;
};

// ---- sandbox_supervise.cpp: the child's side (async-signal-safe calls only; the limits and the
// descriptors: grading/grader/runchild.h)
// Ends every process of `uid` (a helper becomes uid and sends SIGKILL to all it may signal).
void killUser(uid_t uid);
// Tasks of `uid` on the machine (TaskCount::User), or of this PID namespace but PID 1; counting
// stops at `enough`.
int countTasks(TaskCount count, uid_t uid, int enough);
// Forks the child, waits for it (and, with reapOrphans, for every task of the uid), writes the
// report to plan.reportFd and exits.
[[noreturn]] void superviseChild(const ChildPlan& plan);

// ---- sandbox_bwrap.cpp: the namespaces and rootless levels
struct BwrapStart {
  pid_t pid = -1;    // bwrap itself
  int infoFd = -1;   // bwrap's --info-fd: {"child-pid": N}, the supervisor's pid outside
  int errorFd = -1;  // a memfd with bwrap's own messages
};
std::string findBwrap();  // "" when bubblewrap is not installed
BwrapStart startBwrap(const std::vector<std::string>& argv, const SandboxView& view, const SandboxOptions& options,
                      Confinement level, uid_t uid, gid_t gid, int reportFd);

// ---- sandbox_identity.cpp: the uid level's identities, and folders it may not read
// A uid (and gid) that only this run uses while the lease lives: taken from the pool of
// SandboxOptions (a lock file per uid, in a folder only root may write), its leftovers killed.
class UidLease {
public:
  explicit UidLease(const SandboxOptions& options);
  ~UidLease();
  UidLease(const UidLease&) = delete;
  UidLease& operator=(const UidLease&) = delete;
  uid_t uid = 0;
  gid_t gid = 0;

private:
  int lockFd_ = -1;
};
// Ends every task of uid and waits (up to a few seconds) until none is left.
void endEveryTaskOf(uid_t uid);
// Removes what uid left in the machine's shared writable folders (/tmp, /var/tmp, /dev/shm).
void removeLeftoversOf(uid_t uid);
