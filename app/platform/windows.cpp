// The platform layer on Windows (MSVC and MinGW-w64): the C runtime's descriptors (_wsopen_s),
// wide-character Win32 calls for UTF-8 paths, and a console control handler for the stop signals.
// See platform.h.
#include "app/platform/platform.h"

#ifndef NOMINMAX
#define NOMINMAX
#endif
#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#include <windows.h>

#include <fcntl.h>
#include <io.h>
#include <share.h>
#include <sys/stat.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <climits>
#include <filesystem>
#include <random>
#include <system_error>
#include <thread>
#include <vector>

namespace platform {

const char* const kPathSeparators = "/\\";

namespace {

// UTF-8 to UTF-16, as the W calls take paths. Empty (with errno EINVAL) if path is not UTF-8.
std::wstring widePath(const std::string& path) {
  if (path.empty()) return std::wstring();
  const int size = static_cast<int>(path.size());
  const int length = MultiByteToWideChar(CP_UTF8, MB_ERR_INVALID_CHARS, path.data(), size, nullptr, 0);
  if (length <= 0) return std::wstring();
  std::wstring wide(static_cast<std::size_t>(length), L'\0');
  MultiByteToWideChar(CP_UTF8, MB_ERR_INVALID_CHARS, path.data(), size, wide.data(), length);
  return wide;
}

// errno for the Win32 error of the last call, for the few reasons the callers tell apart.
int errnoOf(DWORD error) {
  switch (error) {
    case ERROR_FILE_EXISTS:
    case ERROR_ALREADY_EXISTS: return EEXIST;
    case ERROR_FILE_NOT_FOUND:
    case ERROR_PATH_NOT_FOUND:
    case ERROR_INVALID_NAME: return ENOENT;
    case ERROR_ACCESS_DENIED:
    case ERROR_SHARING_VIOLATION: return EACCES;
    case ERROR_NOT_SAME_DEVICE: return EXDEV;
    case ERROR_DISK_FULL: return ENOSPC;
    case ERROR_INVALID_FUNCTION:
    case ERROR_NOT_SUPPORTED: return EOPNOTSUPP;
    default: return EIO;
  }
}

int failWithLastError() {
  errno = errnoOf(GetLastError());
  return -1;
}

}  // namespace

int openForReading(const std::string& path) {
  const std::wstring wide = widePath(path);
  if (wide.empty()) {
    errno = path.empty() ? ENOENT : EINVAL;
    return -1;
  }
  std::error_code ignored;
  if (std::filesystem::is_directory(std::filesystem::path(wide), ignored)) {
    errno = EISDIR;
    return -1;
  }
  int fd = -1;
  const errno_t err = _wsopen_s(&fd, wide.c_str(), _O_RDONLY | _O_BINARY | _O_NOINHERIT, _SH_DENYNO, 0);
  if (err != 0) {
    errno = err;
    return -1;
  }
  return fd;
}

int standardInput() {
  _setmode(0, _O_BINARY);  // a script piped in is read as bytes, like a file
  return 0;
}

int createUniqueFile(std::string& pathTemplate) {
  static const char kLetters[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  if (pathTemplate.size() < 6 || pathTemplate.compare(pathTemplate.size() - 6, 6, "XXXXXX") != 0) {
    errno = EINVAL;
    return -1;
  }
  std::random_device seed;
  std::mt19937 random(seed());
  std::uniform_int_distribution<std::size_t> letter(0, sizeof kLetters - 2);
  for (int attempt = 0; attempt < 100; ++attempt) {
    for (std::size_t i = pathTemplate.size() - 6; i < pathTemplate.size(); ++i)
      pathTemplate[i] = kLetters[letter(random)];
    const std::wstring wide = widePath(pathTemplate);
    if (wide.empty()) {
      errno = EINVAL;
      return -1;
    }
    int fd = -1;
    const errno_t err = _wsopen_s(&fd, wide.c_str(), _O_CREAT | _O_EXCL | _O_RDWR | _O_BINARY | _O_NOINHERIT,
                                  _SH_DENYNO, _S_IREAD | _S_IWRITE);
    if (err == 0) return fd;
    if (err != EEXIST) {
      errno = err;
      return -1;
    }
  }
  errno = EEXIST;
  return -1;
}

long long readSome(int fd, void* buffer, std::size_t size) {
  return _read(fd, buffer, static_cast<unsigned>(size < INT_MAX ? size : INT_MAX));
}

long long writeSome(int fd, const void* data, std::size_t size) {
  return _write(fd, data, static_cast<unsigned>(size < INT_MAX ? size : INT_MAX));
}

int syncToDisk(int fd) { return _commit(fd); }

int closeFile(int fd) { return _close(fd); }

int replaceFile(const std::string& from, const std::string& to) {
  const std::wstring wideFrom = widePath(from), wideTo = widePath(to);
  if (wideFrom.empty() || wideTo.empty()) {
    errno = EINVAL;
    return -1;
  }
  // MOVEFILE_WRITE_THROUGH: returns once the rename is on the disk, like the fsync before it.
  if (!MoveFileExW(wideFrom.c_str(), wideTo.c_str(), MOVEFILE_REPLACE_EXISTING | MOVEFILE_WRITE_THROUGH))
    return failWithLastError();
  return 0;
}

int linkFile(const std::string& existing, const std::string& newName) {
  const std::wstring wideExisting = widePath(existing), wideNew = widePath(newName);
  if (wideExisting.empty() || wideNew.empty()) {
    errno = EINVAL;
    return -1;
  }
  if (!CreateHardLinkW(wideNew.c_str(), wideExisting.c_str(), nullptr)) return failWithLastError();
  return 0;
}

std::string executablePath() {
  std::vector<wchar_t> buffer(MAX_PATH);
  for (;;) {
    const DWORD n = GetModuleFileNameW(nullptr, buffer.data(), static_cast<DWORD>(buffer.size()));
    if (n == 0) return "";
    if (n < buffer.size()) return std::filesystem::path(std::wstring(buffer.data(), n)).u8string();
    if (buffer.size() >= 32768) return "";  // the longest path Windows has
    buffer.resize(buffer.size() * 2);
  }
}

// The console control handler runs on a thread of its own, so the flag is an atomic.
namespace {
std::atomic<int> g_stopSignal{0};

BOOL WINAPI recordConsoleEvent(DWORD event) {
  const bool closing = event == CTRL_CLOSE_EVENT || event == CTRL_LOGOFF_EVENT || event == CTRL_SHUTDOWN_EVENT;
  int expected = 0;
  g_stopSignal.compare_exchange_strong(expected, closing ? kSigHup : kSigInt);
  // Returning from a close, log-off or shutdown event ends the process at once; waiting here lets
  // the main loop write --state-out and exit (the system ends the process after about 5 s anyway).
  if (closing) std::this_thread::sleep_for(std::chrono::seconds(10));
  return TRUE;  // handled: Ctrl-C does not end the process by itself
}
}  // namespace

void catchStopSignals(bool /*restartCalls: no system call is interrupted on Windows*/) {
  SetConsoleCtrlHandler(recordConsoleEvent, TRUE);
}

int stopSignal() { return g_stopSignal.load(); }

bool stopRequested() { return g_stopSignal.load() != 0; }

void keepFreedMemory(std::size_t) {}  // the Windows heap does not trim the way glibc's does

}  // namespace platform
