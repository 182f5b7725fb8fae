// The platform layer in a browser (emscripten, WebAssembly): the third platform beside POSIX and
// Windows. See platform.h and docs/web.md. Files live in emscripten's in-memory file system (the
// page's shaders are preloaded there); a file that gets its final name (the last step of every
// write the app makes: `s`'s screenshot and Ctrl-S's pose) is also handed to the page as a
// download, the only way a page writes a file. A page gets no stop signals, has no executable
// path and no glibc allocator to tune.
#include "app/platform/platform.h"

#include <emscripten.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <vector>

namespace {

// Offers `size` bytes as a download named `name`: Module.asst4Download(name, bytes) where the page
// defines it (front/web/asst4.html does, to tell the page's user and the tests), else a plain link click.
// clang-format off
EM_JS(void, asst4OfferDownload, (const char* name, const unsigned char* data, int size), {
  const fileName = UTF8ToString(name);
  const bytes = HEAPU8.slice(data, data + size);
  if (typeof Module['asst4Download'] === 'function') {
    Module['asst4Download'](fileName, bytes);
    return;
  }
  const url = URL.createObjectURL(new Blob([bytes]));
  const link = document.createElement('a');
  link.href = url;
  link.download = fileName;
  document.body.appendChild(link);
  link.click();
  link.remove();
  setTimeout(function() { URL.revokeObjectURL(url); }, 60000);
});
// clang-format on

// Reads the whole file at path; false (errno set) if it cannot.
bool readAll(const std::string& path, std::vector<unsigned char>& bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return false;
  unsigned char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      errno = err;
      return false;
    }
    if (n == 0) break;
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  return ::close(fd) == 0;
}

// The file at path, under its last path component, as a download. Best effort: the file itself
// was written, so a failure here is not the write's.
void offerAsDownload(const std::string& path) {
  std::vector<unsigned char> bytes;
  if (!readAll(path, bytes)) return;
  const std::string name = path.substr(path.find_last_of('/') + 1);
  asst4OfferDownload(name.c_str(), bytes.data(), static_cast<int>(bytes.size()));
}

}  // namespace

namespace platform {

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

int createUniqueFile(std::string& pathTemplate) { return ::mkostemp(pathTemplate.data(), O_CLOEXEC); }

long long readSome(int fd, void* buffer, std::size_t size) { return ::read(fd, buffer, size); }

long long writeSome(int fd, const void* data, std::size_t size) { return ::write(fd, data, size); }

int syncToDisk(int) { return 0; }  // memory is all there is

int closeFile(int fd) { return ::close(fd); }

int replaceFile(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) return -1;
  offerAsDownload(to);
  return 0;
}

// emscripten's file system has no hard links (link(2) fails with EMLINK). A page runs one thread,
// so an exclusive create of newName and a copy give link(2)'s promise: an existing file is never
// replaced (EEXIST), and newName appears with the whole contents.
int linkFile(const std::string& existing, const std::string& newName) {
  std::vector<unsigned char> bytes;
  if (!readAll(existing, bytes)) return -1;
  const int fd = ::open(newName.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return -1;
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      ::unlink(newName.c_str());
      errno = err;
      return -1;
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) return -1;
  offerAsDownload(newName);
  return 0;
}

std::string executablePath() { return ""; }

void catchStopSignals(bool) {}  // a page gets no SIGINT, SIGTERM or SIGHUP
int stopSignal() { return 0; }
bool stopRequested() { return false; }

void keepFreedMemory(std::size_t) {}  // no glibc, no Mesa: nothing to tune

}  // namespace platform
