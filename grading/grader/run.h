// How asst4-grade runs a program it did not write: one command as a child with resource limits
// and, at a confinement level, a private file system view, no network and an unprivileged user
// (grading/instructor/grading.md, "Confinement levels"). Two builds implement it: the sandbox
// (grading/sandbox/, the instructor's: every level, bubblewrap for namespaces) and, where the tree
// has no sandbox (a student's starter, or -DASST4_SANDBOX=OFF), unconfined.cpp: level none only,
// limits and a process group, so that only --unconfined grading is possible there. The limits, the
// reasons and the levels' names are run.cpp's, shared by both.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

// What a child may use. 0 means "no limit" for every field but wallSeconds.
struct SandboxLimits {
  double wallSeconds = 10;                 // every process of the child is killed after this
  double cpuSeconds = 60;                  // per process (RLIMIT_CPU); llvmpipe runs threads
  std::uint64_t memoryBytes = 2ull << 30;  // address space per process (RLIMIT_AS)
  int processes = 128;                     // processes and threads of the child, counted (README)
  std::uint64_t fileBytes = 256ull << 20;  // the largest file it may write (RLIMIT_FSIZE)
  int openFiles = 256;                     // descriptors per process (RLIMIT_NOFILE)
};

// Sets one limit from "NAME=VALUE": wall=10, cpu=60 (seconds), memory=2G, file=256M (bytes, with
// an optional K/M/G suffix, powers of 1024), processes=128, files=256. Throws
// std::invalid_argument naming the problem for an unknown name or a bad value.
void setSandboxLimit(SandboxLimits& limits, const std::string& assignment);

// What the child sees (namespaces and rootless): every path in readOnly at the same place,
// read-only (files or folders), /usr and the library folders read-only, a private /proc, /dev with
// the devices named in `devices` only, an empty /tmp, and workFolder writable. Nothing else of the
// machine exists there. With uid confinement the child sees the machine's files as an unprivileged
// user: readOnly must be readable by others, and the caller locks its own files (lockDownForSandbox).
struct SandboxView {
  std::vector<std::string> readOnly;
  std::string workFolder;  // the child's working folder; it gets stdout.txt and stderr.txt
  std::vector<std::string> devices = {"null", "zero", "full", "random", "urandom"};  // names in /dev
};

// How strongly a child is confined, strongest first (grading/instructor/grading.md, "Confinement levels").
enum class Confinement {
  Auto,        // the strongest level this process can have (confinementLevels())
  Namespaces,  // root: bubblewrap's namespaces, the child as a uid of its own
  Rootless,    // an ordinary user: bubblewrap in a user namespace
  Uid,         // root where no namespace can be made: the child as a uid of its own, limits
  None,        // limits and a process group only
};
const char* confinementName(Confinement level);  // "auto", "namespaces", "rootless", "uid", "none"
// "auto", "namespaces", ... back to the level; throws std::invalid_argument for anything else.
Confinement parseConfinement(const std::string& name);

struct SandboxOptions {
  SandboxLimits limits;
  bool confined = true;  // false: Confinement::None, whatever `confinement` says (the grader's --unconfined)
  Confinement confinement = Confinement::Auto;
  // Who the child runs as when the grader is root (namespaces, uid). 0: a uid of the pool
  // poolUid .. poolUid + poolSize - 1 that no other run uses at the same time (gid the same
  // number); otherwise exactly uid/gid, shared by every run that asks for it (runs wait for it).
  uid_t uid = 0;
  gid_t gid = 0;
  uid_t poolUid = 65100;
  int poolSize = 64;
  std::vector<std::string> environment;  // NAME=value; the child gets only these and PATH, HOME
};

struct SandboxResult {
  enum class End {
    Exited,    // status holds the exit status
    Crashed,   // signal holds the signal
    TimedOut,  // wall clock
    CpuLimit,
    MemoryLimit,  // an allocation failed at the address-space limit
    TooManyProcesses,
    FileSizeLimit,
    SetupFailed,  // the sandbox could not be built: detail says why
  };
  End end = End::SetupFailed;
  int status = -1;
  int signal = 0;
  double seconds = 0;  // wall clock
  std::string detail;  // SetupFailed: the failing step and errno text
  SandboxLimits limits;
  Confinement confinement = Confinement::None;  // the level the child had (never Auto)

  bool succeeded() const { return end == End::Exited && status == 0; }
  // "exit status 1", "crashed: SIGSEGV", "timed out after 10 s", "killed: memory limit (2 GiB)",
  // "killed: CPU time limit (60 s)", "too many processes (limit 128)", "file size limit (256 MiB)".
  std::string describe() const;
};

// Runs argv (argv[0] an absolute path inside the view) in view.workFolder: stdin from /dev/null,
// stdout and stderr to stdout.txt and stderr.txt there. Returns when every process the child
// started is gone. Afterwards the work folder holds only regular files and folders, owned by the
// caller (links, FIFOs and devices the child made are removed), so it is safe to read.
// A level that cannot be had (options.confinement, or Auto where no level above None works)
// gives End::SetupFailed with the reason, never a weaker level.
// Throws std::runtime_error if the child cannot be started at all.
SandboxResult runSandboxed(const std::vector<std::string>& argv, const SandboxView& view,
                           const SandboxOptions& options);

// Which level this process can have, and why not the stronger ones. Found once per process by
// running /usr/bin/true at each level, strongest first, until one works.
struct ConfinementReport {
  Confinement best = Confinement::None;
  std::vector<std::pair<Confinement, std::string>> unavailable;  // stronger levels and why not
  std::string describe() const;                                  // "rootless (namespaces: needs root)"
};
const ConfinementReport& confinementLevels();

// Why this process cannot confine children at all ("" when some level above None works).
std::string confinementProblem();

// False in a build without the sandbox (unconfined.cpp), where no level above None can ever be had.
bool sandboxBuilt();

// Takes read, write and search permission for others from `path` and everything under it, so
// that the uid level's child (an "other" to every file) cannot reach it. Throws on failure.
void lockDownForSandbox(const std::string& path);

// The number of bytes written as "2 GiB", "256 MiB", "512 KiB" or "100 B".
std::string describeBytes(std::uint64_t bytes);

// ---- shared by the implementations of runSandboxed (sandbox.cpp, unconfined.cpp)

// How a child that was waited for ended, from its wait status, peak resident size and CPU time:
// Exited (status), Crashed (signal), CpuLimit, FileSizeLimit or MemoryLimit (an allocation that
// failed at the limit, seen in the size or in workFolder's stderr.txt). result.limits are the run's.
void classifyWaitStatus(SandboxResult& result, int waitStatus, long maxRssKiB, double cpuSeconds,
                        const std::string& workFolder);

// The child's files become the caller's plain files (0644, or 0755 for folders and programs the
// child made executable, such as a linked build): links, FIFOs, sockets and devices removed, so a
// later read cannot be sent elsewhere or block.
void reclaimWorkFolder(const std::string& folder);
