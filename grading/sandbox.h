// Confinement for code the grader did not write: runs one command as a child with resource limits,
// a private file system view, no network and an unprivileged user (Linux namespaces; the README's
// "What the grader confines"). Relies on being started as root; elsewhere only limits apply.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

// What a child may use. 0 means "no limit" for every field but wallSeconds.
struct SandboxLimits {
  double wallSeconds = 10;                 // the whole process group is killed after this
  double cpuSeconds = 60;                  // per process (RLIMIT_CPU); llvmpipe runs threads
  std::uint64_t memoryBytes = 2ull << 30;  // address space per process (RLIMIT_AS)
  int processes = 128;                     // processes and threads of the child's user (RLIMIT_NPROC)
  std::uint64_t fileBytes = 256ull << 20;  // the largest file it may write (RLIMIT_FSIZE)
  int openFiles = 256;                     // descriptors per process (RLIMIT_NOFILE)
};

// Sets one limit from "NAME=VALUE": wall=10, cpu=60 (seconds), memory=2G, file=256M (bytes, with
// an optional K/M/G suffix, powers of 1024), processes=128, files=256. Throws
// std::invalid_argument naming the problem for an unknown name or a bad value.
void setSandboxLimit(SandboxLimits& limits, const std::string& assignment);

// What the child sees: every path in readOnly at the same place, read-only (files or folders),
// /usr and the library folders read-only, a private /proc, /dev with null, zero, random and
// urandom only, an empty /tmp, and workFolder writable. Nothing else of the machine exists there.
struct SandboxView {
  std::vector<std::string> readOnly;
  std::string workFolder;  // the child's working folder; it gets stdout.txt and stderr.txt
};

struct SandboxOptions {
  SandboxLimits limits;
  bool confined = true;   // false: limits and a process group only (the grader's --unconfined)
  uid_t uid = 65534;      // who the child runs as when the grader is root (nobody on Debian)
  gid_t gid = 65534;      // nogroup
  std::vector<std::string> environment;  // NAME=value; the child gets only these and PATH, HOME
};

struct SandboxResult {
  enum class End {
    Exited,           // status holds the exit status
    Crashed,          // signal holds the signal
    TimedOut,         // wall clock
    CpuLimit,
    MemoryLimit,      // an allocation failed at the address-space limit
    TooManyProcesses,
    FileSizeLimit,
    SetupFailed,      // the sandbox could not be built: detail says why
  };
  End end = End::SetupFailed;
  int status = -1;
  int signal = 0;
  double seconds = 0;  // wall clock
  std::string detail;  // SetupFailed: the failing step and errno text
  SandboxLimits limits;

  bool succeeded() const { return end == End::Exited && status == 0; }
  // "exit status 1", "crashed: SIGSEGV", "timed out after 10 s", "killed: memory limit (2 GiB)",
  // "killed: CPU time limit (60 s)", "too many processes (limit 128)", "file size limit (256 MiB)".
  std::string describe() const;
};

// Runs argv (argv[0] an absolute path inside the view) in view.workFolder: stdin from /dev/null,
// stdout and stderr to stdout.txt and stderr.txt there. Returns when every process the child
// started is gone. Afterwards the work folder holds only regular files and folders, owned by the
// caller (links, FIFOs and devices the child made are removed), so it is safe to read.
// Throws std::runtime_error if the child cannot be started at all.
SandboxResult runSandboxed(const std::vector<std::string>& argv, const SandboxView& view,
                           const SandboxOptions& options);

// Why this process cannot confine children ("" when it can): not Linux, not root, or the kernel
// refused a namespace. It runs /usr/bin/true confined once to find out.
std::string confinementProblem();

// The number of bytes written as "2 GiB", "256 MiB", "512 KiB" or "100 B".
std::string describeBytes(std::uint64_t bytes);
