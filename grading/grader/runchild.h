// The child's side of a run, between fork and exec, the same for the sandbox's levels
// (grading/sandbox/sandbox_supervise.cpp) and for a build without it (unconfined.cpp).
// Async-signal-safe calls only: the grader that forks may have other threads (asst4-grade --jobs).
#pragma once

#include <sys/resource.h>

#include "grading/grader/run.h"

// The run's limits: CPU seconds (SIGXCPU, then SIGKILL a second later), address space, file size,
// open files, processes (processLimit), and no core files. A limit of 0 is none.
void applyLimits(const SandboxLimits& limits, rlim_t processLimit);
// Closes every descriptor from firstFd up.
void closeFrom(int firstFd);
// In the work folder (the current one): stdin from /dev/null, stdout to stdout.txt and stderr to
// stderr.txt (never through a link), errorFd moved to 3 and closed by exec, every other descriptor
// closed, every signal's action the default and none blocked. False, with errno, if a file cannot
// be opened.
bool redirectForRun(int& errorFd);
