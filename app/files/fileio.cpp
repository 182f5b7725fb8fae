// Files written whole or not at all, and read whole (see fileio.h). Relies on the platform layer's
// file calls (app/platform/platform.h: descriptors, a unique temporary, fsync, an atomic rename, hard
// links) and std::filesystem.
#include "app/files/fileio.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>

#include "app/platform/platform.h"

namespace {

std::atomic<bool> g_waitForDisk{true};  // setOutputsWaitForDisk

std::string osError(int err) { return std::strerror(err); }

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// A temporary file next to its final destination. The destructor closes and removes it unless
// release() was called, so every early exit (exception) cleans up.
class TempFile {
public:
  // Creates "<dir>/.<base>.tmp-XXXXXX" (platform::createUniqueFile). `failure` starts the error
  // message ("cannot write screenshot 'x/y.png'"), so errors name the final path.
  TempFile(const std::string& finalPath, const std::string& failure) {
    const std::size_t slash = finalPath.find_last_of(platform::kPathSeparators);
    const std::string dirPrefix = slash == std::string::npos ? "" : finalPath.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? finalPath : finalPath.substr(slash + 1);
    if (base.empty() || base == "." || base == "..") {
      throw std::runtime_error(failure + ": the path names a directory, not a file");
    }
    std::string name = dirPrefix + "." + base + ".tmp-XXXXXX";
    fd_ = platform::createUniqueFile(name);
    if (fd_ < 0) throw std::runtime_error(failure + ": " + osError(errno));
    path_ = name;
  }
  ~TempFile() {
    if (fd_ >= 0) platform::closeFile(fd_);
    std::error_code ignored;
    if (!path_.empty()) std::filesystem::remove(std::filesystem::u8path(path_), ignored);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  const std::string& path() const { return path_; }

  // Writes everything, flushes it to the disk (unless sync says not to wait) and closes the descriptor.
  void writeAllAndClose(const unsigned char* data, std::size_t size, const std::string& failure,
                        FileSync sync = FileSync::ToDisk) {
    while (size > 0) {
      const long long n = platform::writeSome(fd_, data, size);
      if (n < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(failure + ": " + osError(errno));
      }
      data += n;
      size -= static_cast<std::size_t>(n);
    }
    // Without fsync a crash shortly after the rename could leave an empty file under the final
    // name on some filesystems; the point of the exercise is to avoid that.
    if (sync == FileSync::ToDisk && g_waitForDisk && platform::syncToDisk(fd_) != 0)
      throw std::runtime_error(failure + ": " + osError(errno));
    const int fd = fd_;
    fd_ = -1;  // close() releases the descriptor even when it reports an error
    if (platform::closeFile(fd) != 0) throw std::runtime_error(failure + ": " + osError(errno));
  }

  // The file now lives under another name: do not remove it.
  void release() { path_.clear(); }

private:
  int fd_ = -1;
  std::string path_;
};

class FileDescriptor {
public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ > 2) platform::closeFile(fd_);  // not standard input
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

private:
  int fd_;
};

// ---------------------------------------------------------------------------
// File-name patterns ("screenshot-%04d.png")
// ---------------------------------------------------------------------------

struct NumberPattern {
  std::string before, after;  // literal text around the conversion, "%%" resolved
  bool zeroPad = false;
  std::size_t width = 0;

  std::string format(int n) const {
    std::string digits = std::to_string(n);
    if (digits.size() < width) digits.insert(0, width - digits.size(), zeroPad ? '0' : ' ');
    return before + digits + after;
  }
};

// Parsed by hand rather than passed to snprintf: a pattern from the command line is
// then never a format-string hazard, and mistakes get a precise message.
NumberPattern parsePattern(const std::string& pattern) {
  const std::string failure = "invalid file pattern " + quoted(pattern);
  NumberPattern p;
  bool seen = false;
  std::string* out = &p.before;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const char c = pattern[i];
    if (c != '%') {
      if (std::strchr(platform::kPathSeparators, c) && seen) {
        throw std::runtime_error(failure + ": the number must be in the file name, not in a directory");
      }
      out->push_back(c);
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      out->push_back('%');
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    bool zero = false;
    if (j < pattern.size() && pattern[j] == '0') {
      zero = true;
      ++j;
    }
    std::size_t width = 0;
    while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9' && width < 100) {
      width = width * 10 + static_cast<std::size_t>(pattern[j] - '0');
      ++j;
    }
    if (j >= pattern.size() || pattern[j] != 'd' || width >= 100) {
      throw std::runtime_error(failure + ": only %d, %Nd or %0Nd (N < 100) and %% are supported");
    }
    if (seen) throw std::runtime_error(failure + ": it must contain exactly one %d conversion");
    seen = true;
    p.zeroPad = zero;
    p.width = width;
    out = &p.after;
    i = j;
  }
  if (!seen) throw std::runtime_error(failure + ": it must contain a %d conversion, e.g. 'screenshot-%04d.png'");
  return p;
}

}  // namespace

bool setOutputsWaitForDisk(bool wait) { return g_waitForDisk.exchange(wait); }

void writeBytesAtomic(const std::string& path, const unsigned char* data, std::size_t size, const std::string& failure,
                      FileSync sync) {
  TempFile tmp(path, failure);
  tmp.writeAllAndClose(data, size, failure, sync);
  if (platform::replaceFile(tmp.path(), path) != 0) {
    throw std::runtime_error(failure + ": " + osError(errno));
  }
  tmp.release();
}

void writeFileAtomic(const std::string& path, const std::string& contents, FileSync sync) {
  writeBytesAtomic(path, reinterpret_cast<const unsigned char*>(contents.data()), contents.size(),
                   "cannot write " + quoted(path), sync);
}

std::string readWholeFile(const std::string& path, const std::string& what, bool (*stop)()) {
  const std::string failure = "cannot read " + what + " " + quoted(path);
  const FileDescriptor fd(path == "-" ? platform::standardInput() : platform::openForReading(path));
  if (fd.get() < 0) {
    if (errno == EISDIR) throw std::runtime_error(failure + ": it is a directory");
    throw std::runtime_error(failure + ": " + osError(errno));
  }
  std::string text;
  char buffer[65536];
  for (;;) {
    if (stop && stop()) throw std::runtime_error(failure + ": " + osError(EINTR));
    const long long n = platform::readSome(fd.get(), buffer, sizeof buffer);
    if (n > 0)
      text.append(buffer, static_cast<std::size_t>(n));
    else if (n == 0)
      return text;
    else if (errno != EINTR)
      throw std::runtime_error(failure + ": " + osError(errno));
  }
}

std::string writeBytesNoOverwrite(const std::string& pattern, const unsigned char* data, std::size_t size,
                                  const std::string& what) {
  const NumberPattern p = parsePattern(pattern);
  const std::string first = p.format(0);
  // The temporary lives in the directory the pattern names; the destructor removes it whether or
  // not a link succeeded.
  TempFile tmp(first, "cannot write " + what + " " + quoted(first));
  tmp.writeAllAndClose(data, size, "cannot write " + what + " " + quoted(first));
  for (int n = 0; n < std::numeric_limits<int>::max(); ++n) {
    const std::string candidate = p.format(n);
    if (platform::linkFile(tmp.path(), candidate) == 0) return candidate;
    if (errno == EEXIST) continue;  // taken: never overwrite, try the next number
    const int err = errno;
    std::string hint;
    if (err == EPERM || err == EOPNOTSUPP) hint = " (this filesystem may not support hard links)";
    throw std::runtime_error("cannot write " + what + " " + quoted(candidate) + ": " + osError(err) + hint);
  }
  throw std::runtime_error("cannot write " + what + ": every number for pattern " + quoted(pattern) + " is taken");
}

std::string writeFileNoOverwrite(const std::string& pattern, const std::string& contents, const std::string& what) {
  return writeBytesNoOverwrite(pattern, reinterpret_cast<const unsigned char*>(contents.data()), contents.size(), what);
}

std::string firstPatternName(const std::string& pattern) { return parsePattern(pattern).format(0); }

void checkWritableDestination(const std::string& path) {
  const std::string failure = "cannot write " + quoted(path);
  const std::size_t slash = path.find_last_of(platform::kPathSeparators);
  const std::string folder = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status folderStatus = fs::status(fs::u8path(folder), error);
  const bool missing =
      error ? error == std::errc::no_such_file_or_directory : folderStatus.type() == fs::file_type::not_found;
  if (missing) throw std::runtime_error(failure + ": the folder " + quoted(folder) + " does not exist");
  if (error) throw std::runtime_error(failure + ": " + error.message());
  if (!fs::is_directory(folderStatus)) throw std::runtime_error(failure + ": " + quoted(folder) + " is not a folder");
  if (fs::is_directory(fs::u8path(path), error)) throw std::runtime_error(failure + ": it is a folder");
  TempFile probe(path, failure);  // created, then removed: the folder takes new files
}
