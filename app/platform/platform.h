// What differs between POSIX (Linux, macOS) and Windows, in one place: files by descriptor, atomic
// replacement and hard links, the executable's path, stop signals and the C library's memory trim.
// CMakeLists.txt compiles app/platform/posix.cpp or app/platform/windows.cpp; everything else is portable C++17.
#pragma once

#include <cstddef>
#include <string>

namespace platform {

// The characters that end a folder name in a path: "/" on POSIX, "/\\" on Windows.
extern const char* const kPathSeparators;

// ---- Files by descriptor. Descriptors are POSIX ones, or the C runtime's (_wsopen_s) on Windows,
// always binary and not inherited by child processes. Paths are UTF-8. Like POSIX, each call
// returns -1 and sets errno on failure, so std::strerror(errno) says why.

int openForReading(const std::string& path);  // errno EISDIR for a folder
int standardInput();                          // the descriptor of stdin (0)
// Creates a new file whose name is pathTemplate with its last six characters ("XXXXXX") replaced,
// exclusively (never an existing file), with the permissions of any new file (0666 minus the umask
// on POSIX). Returns its descriptor; pathTemplate then holds its name.
int createUniqueFile(std::string& pathTemplate);
long long readSome(int fd, void* buffer, std::size_t size);  // 0 at the end; errno EINTR: retry
long long writeSome(int fd, const void* data, std::size_t size);
int syncToDisk(int fd);  // fsync / _commit
int closeFile(int fd);
// Renames from over to, atomically replacing to if it exists (rename(2); MoveFileExW on Windows).
int replaceFile(const std::string& from, const std::string& to);
// Gives the file at existing a second name; fails with EEXIST if newName exists (link(2);
// CreateHardLinkW on Windows). EPERM or EOPNOTSUPP where the filesystem has no hard links (FAT).
int linkFile(const std::string& existing, const std::string& newName);

// The running program's own file (/proc/self/exe, _NSGetExecutablePath, GetModuleFileNameW), or ""
// when the system cannot say.
std::string executablePath();

// ---- Stop signals: Ctrl-C, kill and a closed terminal on POSIX (SIGINT, SIGTERM, SIGHUP, with
// sigaction); Ctrl-C/Ctrl-Break and closing the console, logging off or shutting down on Windows
// (SetConsoleCtrlHandler, reported as SIGINT and SIGHUP). The handler only records which came; the
// program's own loop asks for it between events, writes --state-out and exits with the
// conventional status 128 + the number (130, 143, 129). On Windows the console's close waits in
// the handler (the system allows it about 5 s) while the program's loop does that.

// Installs the handlers. With restartCalls, a POSIX system call the signal interrupts resumes
// (SA_RESTART: what X and GL calls in the window expect); without it, it fails with EINTR, so that
// the headless runner's blocking read of a script from stdin returns. SIGPIPE is ignored.
void catchStopSignals(bool restartCalls);

constexpr int kSigHup = 1, kSigInt = 2, kSigTerm = 15;  // the numbers POSIX and Windows report
int stopSignal();                                       // 0, or the number of the first stop signal caught
bool stopRequested();                                   // stopSignal() != 0: a predicate for loops that can stop
inline const char* stopSignalName(int signalNumber) {
  switch (signalNumber) {
    case kSigInt: return "SIGINT";
    case kSigTerm: return "SIGTERM";
    case kSigHup: return "SIGHUP";
    default: return "a signal";
  }
}

// Mesa's llvmpipe allocates and frees blocks of ~64 KB on every draw. With glibc's default trim
// threshold, a free at the top of the heap hands the memory back to the kernel and the next draw
// faults it in again. Raises glibc's trim threshold to `bytes` and its mmap threshold to `bytes` or
// 32 MB, whichever is less (mallopt), so that freed blocks up to that size are reused, not unmapped
// and faulted in again; elsewhere nothing to do.
void keepFreedMemory(std::size_t bytes);

}  // namespace platform
