// PNG encode/decode and atomic file writes (see image.h). Relies on libpng 1.6's simplified API
// (png_image), the platform layer's file calls (platform/platform.h: descriptors, a unique
// temporary, fsync, an atomic rename, hard links) and std::filesystem.
#include "files/image.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <system_error>
#include <stdexcept>
#include <string>
#include <vector>

#include "platform/platform.h"

namespace {

// ---------------------------------------------------------------------------
// Files
// ---------------------------------------------------------------------------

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
    if (sync == FileSync::ToDisk && platform::syncToDisk(fd_) != 0)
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

void writeBytesAtomic(const std::string& path, const unsigned char* data, std::size_t size,
                      const std::string& failure, FileSync sync = FileSync::ToDisk) {
  TempFile tmp(path, failure);
  tmp.writeAllAndClose(data, size, failure, sync);
  if (platform::replaceFile(tmp.path(), path) != 0) {
    throw std::runtime_error(failure + ": " + osError(errno));
  }
  tmp.release();
}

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
// PNG, through libpng's simplified API (png_image)
// ---------------------------------------------------------------------------

void checkImage(const Image& img, const std::string& failure) {
  if (img.width < 1 || img.height < 1) {
    throw std::runtime_error(failure + ": the image is empty (" + std::to_string(img.width) + "x" +
                             std::to_string(img.height) + ")");
  }
  const std::size_t expected = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 3;
  if (img.rgb.size() != expected) {
    throw std::runtime_error(failure + ": the image holds " + std::to_string(img.rgb.size()) + " bytes but " +
                             std::to_string(img.width) + "x" + std::to_string(img.height) + " RGB needs " +
                             std::to_string(expected));
  }
  if (img.width > std::numeric_limits<png_int_32>::max() / 3) throw std::runtime_error(failure + ": the image is too wide");
}

// The PNG file of img (8-bit RGB, sRGB); `failure` starts the error message.
std::vector<unsigned char> encodePng(const Image& img, const std::string& failure) {
  checkImage(img, failure);
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(img.width);
  png.height = static_cast<png_uint_32>(img.height);
  png.format = PNG_FORMAT_RGB;
  // Speed over size: a 512x512 frame of this scene encodes in ~5 ms instead of ~19 ms and takes
  // ~40 KB instead of ~33 KB (measured, llvmpipe frames). The encode was most of a batch run's
  // cost per screenshot.
  png.flags |= PNG_IMAGE_FLAG_FAST;
  const png_int_32 stride = img.width * 3;
  // One encode, into a buffer of libpng's upper bound (the raw size plus chunk overhead):
  // png_image_write_get_memory_size is a whole encode of its own, and doubled a screenshot's cost.
  png_alloc_size_t size = PNG_IMAGE_PNG_SIZE_MAX(png);
  std::vector<unsigned char> bytes(size);
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, img.rgb.data(), stride, nullptr)) {
    if (size <= bytes.size()) throw std::runtime_error(failure + ": PNG encoding failed: " + png.message);
    bytes.resize(size);  // the bound overflowed (32-bit sizes): libpng has said what it needs
    if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, img.rgb.data(), stride, nullptr))
      throw std::runtime_error(failure + ": PNG encoding failed: " + png.message);
  }
  bytes.resize(size);
  return bytes;
}

// Decodes a PNG file's bytes into 8-bit RGB. Read as RGBA and the alpha dropped here: asking libpng
// for RGB would composite onto black instead.
Image decodePng(const std::string& bytes, const std::string& failure) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()))
    throw std::runtime_error(failure + ": " + png.message);
  png.format = PNG_FORMAT_RGBA;
  png.flags |= PNG_IMAGE_FLAG_16BIT_sRGB;  // 16-bit samples without a gAMA chunk are sRGB, like 8-bit ones
  if (png.width > static_cast<png_uint_32>(std::numeric_limits<png_int_32>::max() / 4) ||
      png.height > static_cast<png_uint_32>(std::numeric_limits<int>::max())) {
    png_image_free(&png);
    throw std::runtime_error(failure + ": image too large (" + std::to_string(png.width) + "x" +
                             std::to_string(png.height) + ")");
  }
  std::vector<unsigned char> rgba(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, rgba.data(), 0, nullptr))
    throw std::runtime_error(failure + ": " + png.message);  // finish_read frees png in any case
  Image img;
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  img.rgb.resize(rgba.size() / 4 * 3);
  for (std::size_t from = 0, to = 0; from < rgba.size(); from += 4, to += 3) {
    img.rgb[to] = rgba[from];
    img.rgb[to + 1] = rgba[from + 1];
    img.rgb[to + 2] = rgba[from + 2];
  }
  return img;
}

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

// ---------------------------------------------------------------------------
// Public API
// ---------------------------------------------------------------------------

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
    if (n > 0) text.append(buffer, static_cast<std::size_t>(n));
    else if (n == 0) return text;
    else if (errno != EINTR) throw std::runtime_error(failure + ": " + osError(errno));
  }
}

void writePngAtomic(const std::string& path, const Image& img) {
  const std::string failure = "cannot write screenshot " + quoted(path);
  const std::vector<unsigned char> png = encodePng(img, failure);
  writeBytesAtomic(path, png.data(), png.size(), failure);
}

namespace {
// Writes the bytes under the first free name of pattern (see writeFileNoOverwrite); `what` starts
// the messages ("screenshot", "pose file").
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
}  // namespace

std::string writePngNoOverwrite(const std::string& pattern, const Image& img) {
  const std::vector<unsigned char> png = encodePng(img, "cannot write screenshot " + quoted(parsePattern(pattern).format(0)));
  return writeBytesNoOverwrite(pattern, png.data(), png.size(), "screenshot");
}

std::string writeFileNoOverwrite(const std::string& pattern, const std::string& contents, const std::string& what) {
  return writeBytesNoOverwrite(pattern, reinterpret_cast<const unsigned char*>(contents.data()), contents.size(),
                               what);
}

bool hasPngExtension(const std::string& path) {
  if (path.size() <= 4) return false;
  std::string end = path.substr(path.size() - 4);
  for (char& c : end) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return end == ".png";
}

void checkWritableDestination(const std::string& path) {
  const std::string failure = "cannot write " + quoted(path);
  const std::size_t slash = path.find_last_of(platform::kPathSeparators);
  const std::string folder = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status folderStatus = fs::status(fs::u8path(folder), error);
  const bool missing =
      error ? error == std::errc::no_such_file_or_directory : folderStatus.type() == fs::file_type::not_found;
  if (missing)
    throw std::runtime_error(failure + ": the folder " + quoted(folder) + " does not exist");
  if (error) throw std::runtime_error(failure + ": " + error.message());
  if (!fs::is_directory(folderStatus)) throw std::runtime_error(failure + ": " + quoted(folder) + " is not a folder");
  if (fs::is_directory(fs::u8path(path), error)) throw std::runtime_error(failure + ": it is a folder");
  TempFile probe(path, failure);  // created, then removed: the folder takes new files
}

Image readPng(const std::string& path) {
  return decodePng(readWholeFile(path, "PNG"), "cannot read PNG " + quoted(path));
}
