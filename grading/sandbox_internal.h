// The parts of the confinement layer that sandbox.cpp and sandbox_namespaces.cpp share: the plan a
// child is started from (every string prepared before fork/clone, so the child only makes system
// calls), and the report its supervisor sends back through a pipe.
#pragma once

#include <sys/types.h>

#include <deque>
#include <filesystem>
#include <string>
#include <vector>

#include "grading/sandbox.h"

// One step of building the child's root folder; targets are host paths inside the new root.
struct MountStep {
  enum class Kind { MakeDir, MakeFile, Symlink, BindReadOnly, BindWritable, BindDevice, Tmpfs, Proc };
  Kind kind = Kind::MakeDir;
  const char* source = nullptr;  // Bind*: the host path; Symlink: the link's text; Tmpfs: options
  const char* target = nullptr;
};

struct ChildPlan {
  char* const* argv = nullptr;
  char* const* envp = nullptr;
  const char* workFolder = nullptr;  // the same path inside the view and outside
  const char* root = nullptr;        // an empty host folder: the new root's mount point
  const char* oldRoot = nullptr;     // root + "/.oldroot"
  const MountStep* steps = nullptr;
  size_t stepCount = 0;
  const SandboxLimits* limits = nullptr;
  bool dropUser = false;
  uid_t uid = 0;
  gid_t gid = 0;
  int reportFd = -1;
};

// Written once, in one write(2) (smaller than PIPE_BUF), by the supervisor when the child is gone.
struct InitReport {
  bool complete = false;
  int waitStatus = 0;
  long maxRssKiB = 0;
  double cpuSeconds = 0;
  bool tooManyProcesses = false;
  char setupError[256] = {};
};

// Owns the strings and arrays a ChildPlan points into, and the new root's empty mount point.
class PlanStorage {
public:
  PlanStorage(const std::vector<std::string>& argv, const SandboxView& view, const SandboxOptions& options,
              const std::filesystem::path& work);
  ~PlanStorage() { removeRoot(); }
  PlanStorage(const PlanStorage&) = delete;
  PlanStorage& operator=(const PlanStorage&) = delete;
  void removeRoot();

  ChildPlan plan;

private:
  void addStep(MountStep::Kind kind, const std::string& source, const std::filesystem::path& inside);
  void addParents(const std::filesystem::path& inside);
  void addSystemFolders();
  void addBind(const std::filesystem::path& hostPath, MountStep::Kind bind);

  const char* keep(const std::string& text) { return strings_.emplace_back(text).c_str(); }

  std::deque<std::string> strings_;  // a deque: pointers into it stay valid as it grows
  std::vector<char*> argvPointers_, envPointers_;
  std::vector<MountStep> steps_;
  std::string root_, oldRoot_;
};

void applyLimits(const SandboxLimits& limits);
[[noreturn]] void execChild(const ChildPlan& plan);
void closeFrom(int firstFd);

// Start the supervisor (returns its pid, or -1 with errno set). Confined: PID 1 of new
// namespaces; unconfined: a process group of its own.
pid_t startConfined(ChildPlan& plan);
pid_t startUnconfined(ChildPlan& plan);
