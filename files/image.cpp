// Framebuffer readback, PNG encode/decode and atomic file writes (see image.h).
// Relies on libpng 1.6 (low-level API, setjmp error handling), POSIX file calls
// (open/write/fsync/rename/link/unlink) and GL 1.1 (glReadPixels) through GLEW's header.
#include "files/image.h"

#include <GL/glew.h>
#include <png.h>

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// ---------------------------------------------------------------------------
// Files
// ---------------------------------------------------------------------------

std::string osError(int err) { return std::strerror(err); }

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// A temporary file next to its final destination. The destructor closes and removes
// it unless release() was called, so every early exit (exception) cleans up.
class TempFile {
public:
  // Creates "<dir>/.<base>.tmp-<pid>-<n>" exclusively. `failure` starts the error
  // message ("cannot write screenshot 'x/y.png'"), so errors name the final path.
  TempFile(const std::string& finalPath, const std::string& failure) {
    const std::size_t slash = finalPath.rfind('/');
    const std::string dirPrefix = slash == std::string::npos ? "" : finalPath.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? finalPath : finalPath.substr(slash + 1);
    if (base.empty() || base == "." || base == "..") {
      throw std::runtime_error(failure + ": the path names a directory, not a file");
    }
    static std::atomic<unsigned> counter{0};
    const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
    for (int attempt = 0; attempt < 100; ++attempt) {
      const std::string candidate = dirPrefix + "." + base + ".tmp-" + std::to_string(getpid()) +
                                    "-" + std::to_string(now % 1000000) + "-" +
                                    std::to_string(counter.fetch_add(1));
      // 0666: the umask then gives the file the same permissions as any new file.
      fd_ = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd_ >= 0) {
        path_ = candidate;
        return;
      }
      if (errno != EEXIST) throw std::runtime_error(failure + ": " + osError(errno));
    }
    throw std::runtime_error(failure + ": cannot create a unique temporary file in its directory");
  }
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!path_.empty()) ::unlink(path_.c_str());
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  const std::string& path() const { return path_; }

  // Writes everything, flushes it to the disk and closes the descriptor.
  void writeAllAndClose(const unsigned char* data, std::size_t size, const std::string& failure) {
    while (size > 0) {
      const ssize_t n = ::write(fd_, data, size);
      if (n < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(failure + ": " + osError(errno));
      }
      data += n;
      size -= static_cast<std::size_t>(n);
    }
    // Without fsync a crash shortly after the rename could leave an empty file under
    // the final name on some filesystems; the point of the exercise is to avoid that.
    if (::fsync(fd_) != 0) throw std::runtime_error(failure + ": " + osError(errno));
    const int fd = fd_;
    fd_ = -1;  // close() releases the descriptor even when it reports an error
    if (::close(fd) != 0) throw std::runtime_error(failure + ": " + osError(errno));
  }

  // The file now lives under another name: do not remove it.
  void release() { path_.clear(); }

private:
  int fd_ = -1;
  std::string path_;
};

void writeBytesAtomic(const std::string& path, const unsigned char* data, std::size_t size,
                      const std::string& failure) {
  TempFile tmp(path, failure);
  tmp.writeAllAndClose(data, size, failure);
  if (std::rename(tmp.path().c_str(), path.c_str()) != 0) {
    throw std::runtime_error(failure + ": " + osError(errno));
  }
  tmp.release();
}

// ---------------------------------------------------------------------------
// libpng glue
//
// libpng reports errors by longjmp()ing back to the setjmp in the function that
// called it. A longjmp that skips a C++ destructor is undefined behaviour, so every
// function that calls setjmp below (encodePng, readPngHeader, readPngRows) holds only
// trivially destructible locals and plain pointers; the C++ objects they use (buffers,
// the png structs' owners, the FILE) are owned by their callers, which longjmp never
// crosses. Callbacks called from inside libpng likewise hold no C++ objects.
// ---------------------------------------------------------------------------

struct PngError {
  char message[256] = "unknown libpng error";
};

void onPngError(png_structp png, png_const_charp msg) {
  auto* err = static_cast<PngError*>(png_get_error_ptr(png));
  if (err && msg) {
    std::size_t i = 0;
    for (; msg[i] != '\0' && i + 1 < sizeof err->message; ++i) err->message[i] = msg[i];
    err->message[i] = '\0';
  }
  png_longjmp(png, 1);
}

// Growable byte buffer filled by libpng's write callback. malloc/realloc rather than
// std::vector so that running out of memory is reported with png_error instead of an
// exception unwinding through libpng's C frames.
struct ByteBuffer {
  unsigned char* data = nullptr;
  std::size_t size = 0;
  std::size_t capacity = 0;
  ByteBuffer() = default;
  ByteBuffer(const ByteBuffer&) = delete;
  ByteBuffer& operator=(const ByteBuffer&) = delete;
  ~ByteBuffer() { std::free(data); }
};

void onPngWrite(png_structp png, png_bytep bytes, std::size_t length) {
  auto* buf = static_cast<ByteBuffer*>(png_get_io_ptr(png));
  if (length > buf->capacity - buf->size) {
    std::size_t wanted = buf->capacity < 65536 ? 65536 : buf->capacity;
    while (wanted - buf->size < length) {
      if (wanted > std::numeric_limits<std::size_t>::max() / 2) png_error(png, "PNG too large");
      wanted *= 2;
    }
    void* grown = std::realloc(buf->data, wanted);
    if (!grown) png_error(png, "out of memory while encoding the PNG");
    buf->data = static_cast<unsigned char*>(grown);
    buf->capacity = wanted;
  }
  std::memcpy(buf->data + buf->size, bytes, length);
  buf->size += length;
}

// Flushing a memory buffer is a no-op; passing no flush function would make libpng
// fflush() our io pointer as if it were a FILE*.
void onPngFlush(png_structp) {}

// Owners of libpng's structs (destroyed outside any setjmp scope).
struct PngWriter {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngWriter() {
    if (png) png_destroy_write_struct(&png, info ? &info : nullptr);
  }
};
struct PngReader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngReader() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
  }
};

// setjmp scope: trivially destructible locals only (see above).
bool encodePng(png_structp png, png_infop info, ByteBuffer* out, png_uint_32 width,
               png_uint_32 height, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, out, onPngWrite, onPngFlush);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

void checkImage(const Image& img, const std::string& failure) {
  if (img.width < 1 || img.height < 1) {
    throw std::runtime_error(failure + ": the image is empty (" + std::to_string(img.width) + "x" +
                             std::to_string(img.height) + ")");
  }
  const std::size_t expected =
      static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 3;
  if (img.rgb.size() != expected) {
    throw std::runtime_error(failure + ": the image holds " + std::to_string(img.rgb.size()) +
                             " bytes but " + std::to_string(img.width) + "x" +
                             std::to_string(img.height) + " RGB needs " + std::to_string(expected));
  }
}

// Encodes img into `out`; `failure` starts the error message.
void encodeToBuffer(const Image& img, ByteBuffer& out, const std::string& failure) {
  checkImage(img, failure);
  PngError err;
  PngWriter w;
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, onPngError, nullptr);
  if (!w.png) throw std::runtime_error(failure + ": png_create_write_struct failed (libpng version mismatch or out of memory)");
  w.info = png_create_info_struct(w.png);
  if (!w.info) throw std::runtime_error(failure + ": png_create_info_struct failed (out of memory)");

  // libpng's API takes non-const row pointers; it does not modify the rows when no
  // write transforms are set, as here.
  std::vector<png_bytep> rows(static_cast<std::size_t>(img.height));
  const std::size_t stride = static_cast<std::size_t>(img.width) * 3;
  for (std::size_t y = 0; y < rows.size(); ++y) {
    rows[y] = const_cast<png_bytep>(img.rgb.data() + y * stride);
  }
  if (!encodePng(w.png, w.info, &out, static_cast<png_uint_32>(img.width),
                 static_cast<png_uint_32>(img.height), rows.data())) {
    throw std::runtime_error(failure + ": PNG encoding failed: " + err.message);
  }
}

// setjmp scope: reads the header, sets transforms to 8-bit RGB, reports the result.
bool readPngHeader(png_structp png, png_infop info, FILE* file, png_uint_32* width,
                   png_uint_32* height, std::size_t* rowBytes, int* channels) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);  // the caller already read and checked the signature
  png_read_info(png, info);
  const int colorType = png_get_color_type(png, info);
  const int bitDepth = png_get_bit_depth(png, info);
  if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colorType == PNG_COLOR_TYPE_GRAY && bitDepth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (bitDepth == 16) png_set_strip_16(png);
  if (colorType & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
  if (colorType == PNG_COLOR_TYPE_GRAY || colorType == PNG_COLOR_TYPE_GRAY_ALPHA) {
    png_set_gray_to_rgb(png);
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  *width = png_get_image_width(png, info);
  *height = png_get_image_height(png, info);
  *rowBytes = png_get_rowbytes(png, info);
  *channels = png_get_channels(png, info);
  return true;
}

// setjmp scope: decodes all rows into the caller's row pointers.
bool readPngRows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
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
  const std::string failure = "invalid screenshot file pattern " + quoted(pattern);
  NumberPattern p;
  bool seen = false;
  std::string* out = &p.before;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const char c = pattern[i];
    if (c != '%') {
      if (c == '/' && seen) {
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

Image readFramebuffer(int width, int height) {
  if (width < 1 || height < 1) {
    throw std::runtime_error("readFramebuffer: cannot read a " + std::to_string(width) + "x" +
                             std::to_string(height) + " area; width and height must be >= 1");
  }
  Image img;
  img.width = width;
  img.height = height;
  const std::size_t stride = static_cast<std::size_t>(width) * 3;
  std::vector<unsigned char> bottomUp(stride * static_cast<std::size_t>(height));

  GLint savedAlignment = 4;
  glGetIntegerv(GL_PACK_ALIGNMENT, &savedAlignment);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);  // rows of 3*width bytes, no padding
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottomUp.data());
  const GLenum error = glGetError();
  glPixelStorei(GL_PACK_ALIGNMENT, savedAlignment);
  if (error != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(error));
    throw std::runtime_error(std::string("readFramebuffer: glReadPixels of ") +
                             std::to_string(width) + "x" + std::to_string(height) +
                             " failed with GL error " + code +
                             " (or an earlier GL call left it pending); is a GL context current "
                             "and the area inside the framebuffer?");
  }

  // GL returns the bottom row first; Image wants the top row first.
  img.rgb.resize(bottomUp.size());
  for (std::size_t y = 0; y < static_cast<std::size_t>(height); ++y) {
    const std::size_t src = (static_cast<std::size_t>(height) - 1 - y) * stride;
    std::memcpy(img.rgb.data() + y * stride, bottomUp.data() + src, stride);
  }
  return img;
}

void writeFileAtomic(const std::string& path, const std::string& contents) {
  writeBytesAtomic(path, reinterpret_cast<const unsigned char*>(contents.data()), contents.size(),
                   "cannot write " + quoted(path));
}

void writePngAtomic(const std::string& path, const Image& img) {
  const std::string failure = "cannot write screenshot " + quoted(path);
  ByteBuffer png;
  encodeToBuffer(img, png, failure);
  writeBytesAtomic(path, png.data, png.size, failure);
}

std::string writePngNoOverwrite(const std::string& pattern, const Image& img) {
  const NumberPattern p = parsePattern(pattern);
  const std::string first = p.format(0);
  ByteBuffer png;
  encodeToBuffer(img, png, "cannot write screenshot " + quoted(first));

  // The temporary lives in the directory the pattern names; the destructor removes it
  // whether or not a link succeeded.
  TempFile tmp(first, "cannot write screenshot " + quoted(first));
  tmp.writeAllAndClose(png.data, png.size, "cannot write screenshot " + quoted(first));
  for (int n = 0; n < std::numeric_limits<int>::max(); ++n) {
    const std::string candidate = p.format(n);
    if (::link(tmp.path().c_str(), candidate.c_str()) == 0) return candidate;
    if (errno == EEXIST) continue;  // taken: never overwrite, try the next number
    const int err = errno;
    std::string hint;
    if (err == EPERM || err == EOPNOTSUPP) hint = " (this filesystem may not support hard links)";
    throw std::runtime_error("cannot write screenshot " + quoted(candidate) + ": " + osError(err) + hint);
  }
  throw std::runtime_error("cannot write screenshot: every number for pattern " + quoted(pattern) +
                           " is taken");
}

Image readPng(const std::string& path) {
  const std::string failure = "cannot read PNG " + quoted(path);
  std::unique_ptr<FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw std::runtime_error(failure + ": " + osError(errno));

  png_byte signature[8];
  if (std::fread(signature, 1, sizeof signature, file.get()) != sizeof signature ||
      png_sig_cmp(signature, 0, sizeof signature) != 0) {
    throw std::runtime_error(failure + ": not a PNG file (bad or missing signature)");
  }

  PngError err;
  PngReader r;
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, onPngError, nullptr);
  if (!r.png) throw std::runtime_error(failure + ": png_create_read_struct failed (libpng version mismatch or out of memory)");
  r.info = png_create_info_struct(r.png);
  if (!r.info) throw std::runtime_error(failure + ": png_create_info_struct failed (out of memory)");

  png_uint_32 width = 0, height = 0;
  std::size_t rowBytes = 0;
  int channels = 0;
  if (!readPngHeader(r.png, r.info, file.get(), &width, &height, &rowBytes, &channels)) {
    throw std::runtime_error(failure + ": " + err.message);
  }
  if (channels != 3 || rowBytes != static_cast<std::size_t>(width) * 3) {
    throw std::runtime_error(failure + ": could not convert it to 8-bit RGB (got " +
                             std::to_string(channels) + " channels, " + std::to_string(rowBytes) +
                             " bytes per row)");
  }
  if (width > static_cast<png_uint_32>(std::numeric_limits<int>::max()) ||
      height > static_cast<png_uint_32>(std::numeric_limits<int>::max())) {
    throw std::runtime_error(failure + ": image too large");
  }

  Image img;
  img.width = static_cast<int>(width);
  img.height = static_cast<int>(height);
  img.rgb.resize(rowBytes * height);
  std::vector<png_bytep> rows(height);
  for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = img.rgb.data() + y * rowBytes;
  if (!readPngRows(r.png, r.info, rows.data())) {
    throw std::runtime_error(failure + ": " + err.message);
  }
  return img;
}
