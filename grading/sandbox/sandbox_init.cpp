// asst4-sandbox-init: PID 1 inside bubblewrap's namespaces (sandbox_bwrap.cpp starts it). It
// supervises the child as sandbox_supervise.cpp says and reports to the grader through a pipe.
// Usage (written by startBwrap, not by people):
//   asst4-sandbox-init REPORT_FD DROP UID GID WALL CPU MEMORY PROCESSES FILE FILES NPROC WORK -- PROGRAM ARGS...
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "grading/sandbox/sandbox_internal.h"

extern char** environ;

int main(int argc, char** argv) {
  if (argc < 15 || std::strcmp(argv[13], "--") != 0) {
    std::fprintf(stderr, "asst4-sandbox-init: started by the sandbox only (see grading/sandbox/sandbox_bwrap.cpp)\n");
    return 125;
  }
  prctl(PR_SET_DUMPABLE, 0);  // the child (maybe the same uid) may not read this process's descriptors
  ChildPlan plan;
  plan.reportFd = std::atoi(argv[1]);
  plan.dropUser = std::strcmp(argv[2], "1") == 0;
  plan.uid = static_cast<uid_t>(std::strtoul(argv[3], nullptr, 10));
  plan.gid = static_cast<gid_t>(std::strtoul(argv[4], nullptr, 10));
  plan.limits.wallSeconds = std::strtod(argv[5], nullptr);
  plan.limits.cpuSeconds = std::strtod(argv[6], nullptr);
  plan.limits.memoryBytes = std::strtoull(argv[7], nullptr, 10);
  plan.limits.processes = std::atoi(argv[8]);
  plan.limits.fileBytes = std::strtoull(argv[9], nullptr, 10);
  plan.limits.openFiles = std::atoi(argv[10]);
  plan.processLimit = static_cast<rlim_t>(std::strtoull(argv[11], nullptr, 10));
  plan.workFolder = argv[12];
  plan.argv = argv + 14;
  plan.envp = environ;
  plan.count = TaskCount::Namespace;
  superviseChild(plan);
}
