// asst4-sandbox-init: PID 1 inside bubblewrap's namespaces (sandbox_bwrap.cpp starts it). It
// supervises the child as sandbox_supervise.cpp says and reports to the grader through a pipe.
// Usage (written by startBwrap, not by people):
//   asst4-sandbox-init REPORT_FD DROP UID GID CPU MEMORY PROCESSES FILE FILES NPROC WORK -- PROGRAM ARGS...
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "grading/sandbox_internal.h"

extern char** environ;

int main(int argc, char** argv) {
  if (argc < 14 || std::strcmp(argv[12], "--") != 0) {
    std::fprintf(stderr, "asst4-sandbox-init: started by the sandbox only (see grading/sandbox_bwrap.cpp)\n");
    return 125;
  }
  prctl(PR_SET_DUMPABLE, 0);  // the child (maybe the same uid) may not read this process's descriptors
  ChildPlan plan;
  plan.reportFd = std::atoi(argv[1]);
  plan.dropUser = std::strcmp(argv[2], "1") == 0;
  plan.uid = static_cast<uid_t>(std::strtoul(argv[3], nullptr, 10));
  plan.gid = static_cast<gid_t>(std::strtoul(argv[4], nullptr, 10));
  plan.limits.cpuSeconds = std::strtod(argv[5], nullptr);
  plan.limits.memoryBytes = std::strtoull(argv[6], nullptr, 10);
  plan.limits.processes = std::atoi(argv[7]);
  plan.limits.fileBytes = std::strtoull(argv[8], nullptr, 10);
  plan.limits.openFiles = std::atoi(argv[9]);
  plan.processLimit = static_cast<rlim_t>(std::strtoull(argv[10], nullptr, 10));
  plan.workFolder = argv[11];
  plan.argv = argv + 13;
  plan.envp = environ;
  plan.count = TaskCount::Namespace;
  superviseChild(plan);
}
