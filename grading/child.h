// Runs one check's program under test as a child process, in its own process group and working
// folder, with a wall-clock limit: the one place where student-built code is started, so that
// confinement (resource limits, namespaces) wraps exactly this call.
#pragma once

#include <string>
#include <vector>

struct ChildLimits {
  double wallSeconds = 10;
};

struct ChildResult {
  bool exited = false;   // exited normally with `status`
  int status = -1;
  int signal = 0;        // the signal that ended it, if any
  bool timedOut = false;
  double seconds = 0;
  std::string describe() const;  // "exit status 1", "crashed: SIGSEGV", "timed out after 10 s"
};

// Runs argv[0] (a path) with argv in folder `cwd`: stdin from /dev/null, stdout and stderr to
// cwd/stdout.txt and cwd/stderr.txt, DISPLAY removed from the environment. On the limit the whole
// process group is killed. Throws std::runtime_error if the child cannot be started.
ChildResult runChild(const std::vector<std::string>& argv, const std::string& cwd, const ChildLimits& limits);
