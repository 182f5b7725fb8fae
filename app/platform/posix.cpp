// The platform layer on POSIX systems: Linux (glibc) and macOS. See platform.h.
#include "app/platform/platform.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <vector>

#if defined(__APPLE__)
#include <mach-o/dyld.h>
#endif
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace platform {

static_assert(kSigHup == SIGHUP && kSigInt == SIGINT && kSigTerm == SIGTERM, "the usual signal numbers");

const char* const kPathSeparators = "/";

int openForReading(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return -1;
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    errno = EISDIR;
    return -1;
  }
  return fd;
}

int standardInput() { return STDIN_FILENO; }

int createUniqueFile(std::string& pathTemplate) {
#if defined(__APPLE__)
  // macOS declares mkostemp only with _DARWIN_C_SOURCE; these programs start no child process on
  // another thread, so setting FD_CLOEXEC right after is as good.
  const int fd = ::mkstemp(pathTemplate.data());
  if (fd >= 0) ::fcntl(fd, F_SETFD, FD_CLOEXEC);
#else
  const int fd = ::mkostemp(pathTemplate.data(), O_CLOEXEC);
#endif
  if (fd < 0) return -1;
  // mkstemp makes the file 0600; give it the permissions of any new file (0666 minus the umask).
  // umask can only be read by setting it: these programs create no files on other threads.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(fd, 0666 & ~mask) != 0) {
    const int err = errno;
    ::close(fd);
    ::unlink(pathTemplate.c_str());
    errno = err;
    return -1;
  }
  return fd;
}

long long readSome(int fd, void* buffer, std::size_t size) { return ::read(fd, buffer, size); }

long long writeSome(int fd, const void* data, std::size_t size) { return ::write(fd, data, size); }

int syncToDisk(int fd) { return ::fsync(fd); }

int closeFile(int fd) { return ::close(fd); }

int replaceFile(const std::string& from, const std::string& to) { return std::rename(from.c_str(), to.c_str()); }

int linkFile(const std::string& existing, const std::string& newName) {
  return ::link(existing.c_str(), newName.c_str());
}

std::string executablePath() {
#if defined(__APPLE__)
  std::uint32_t size = 0;
  _NSGetExecutablePath(nullptr, &size);  // asks for the size
  std::vector<char> buffer(size + 1);
  if (_NSGetExecutablePath(buffer.data(), &size) != 0) return "";
  return buffer.data();
#else
  std::vector<char> buffer(4096);
  const ssize_t n = ::readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  return n > 0 ? std::string(buffer.data(), static_cast<std::size_t>(n)) : "";
#endif
}

// The handler writes one flag of type volatile sig_atomic_t, the only thing a handler may portably do.
namespace {
volatile std::sig_atomic_t g_stopSignal = 0;

extern "C" void recordStopSignal(int signalNumber) {
  if (g_stopSignal == 0) g_stopSignal = signalNumber;
}
}  // namespace

void catchStopSignals(bool restartCalls) {
  struct sigaction action {};
  action.sa_handler = recordStopSignal;
  sigfillset(&action.sa_mask);
  action.sa_flags = restartCalls ? SA_RESTART : 0;
  for (int signalNumber : {SIGINT, SIGTERM, SIGHUP}) sigaction(signalNumber, &action, nullptr);
  // A reader of stdout that went away (`| tee` in a closed terminal) must not end the program
  // before it writes --state-out: writes to it fail instead.
  std::signal(SIGPIPE, SIG_IGN);
}

int stopSignal() { return g_stopSignal; }

bool stopRequested() { return g_stopSignal != 0; }

void keepFreedMemory(std::size_t bytes) {
#if defined(__GLIBC__)
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(bytes));
  // Setting the trim threshold turns off glibc's own raising of the mmap threshold, which then
  // stays at 128 KB: every frame-sized buffer (a screenshot's pixels, its PNG) would be a fresh
  // mapping, zeroed and faulted in page by page, and unmapped when freed. Up to 32 MB (glibc's
  // largest) they come from the heap and its kept pages instead.
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(std::min<std::size_t>(bytes, 32u * 1024 * 1024)));
#else
  (void)bytes;  // macOS's allocator keeps freed blocks by itself
#endif
}

}  // namespace platform
