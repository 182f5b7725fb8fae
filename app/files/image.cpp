// Images and their PNG files (see image.h), through libpng 1.6's simplified API (png_image); the
// files are written and read whole by fileio.h.
#include "app/files/image.h"

#include <png.h>

#include <cstddef>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/files/fileio.h"

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

void checkImage(const Image& img, const std::string& failure) {
  if (img.width < 1 || img.height < 1) {
    throw std::runtime_error(failure + ": the image is empty (" + sizeText(img.width, img.height) + ")");
  }
  const std::size_t expected = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 3;
  if (img.rgb.size() != expected) {
    throw std::runtime_error(failure + ": the image holds " + std::to_string(img.rgb.size()) + " bytes but " +
                             sizeText(img.width, img.height) + " RGB needs " + std::to_string(expected));
  }
  if (img.width > std::numeric_limits<png_int_32>::max() / 3)
    throw std::runtime_error(failure + ": the image is too wide");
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
  // The buffer is not zeroed first (new[] of unsigned char leaves it as it is): the PNG is a
  // tenth of the bound or less, and zeroing the rest cost more than the encode.
  png_alloc_size_t size = PNG_IMAGE_PNG_SIZE_MAX(png);
  png_alloc_size_t capacity = size;
  std::unique_ptr<unsigned char[]> buffer(new unsigned char[capacity]);
  if (!png_image_write_to_memory(&png, buffer.get(), &size, 0, img.rgb.data(), stride, nullptr)) {
    if (size <= capacity) throw std::runtime_error(failure + ": PNG encoding failed: " + png.message);
    capacity = size;  // the bound overflowed (32-bit sizes): libpng has said what it needs
    buffer.reset(new unsigned char[capacity]);
    if (!png_image_write_to_memory(&png, buffer.get(), &size, 0, img.rgb.data(), stride, nullptr))
      throw std::runtime_error(failure + ": PNG encoding failed: " + png.message);
  }
  return std::vector<unsigned char>(buffer.get(), buffer.get() + size);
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
    throw std::runtime_error(failure + ": image too large (" + sizeText(png.width, png.height) + ")");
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

}  // namespace

std::string sizeText(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

void writePngAtomic(const std::string& path, const Image& img) {
  const std::string failure = "cannot write screenshot " + quoted(path);
  const std::vector<unsigned char> png = encodePng(img, failure);
  writeBytesAtomic(path, png.data(), png.size(), failure);
}

std::string writePngNoOverwrite(const std::string& pattern, const Image& img) {
  const std::vector<unsigned char> png = encodePng(img, "cannot write screenshot " + quoted(firstPatternName(pattern)));
  return writeBytesNoOverwrite(pattern, png.data(), png.size(), "screenshot");
}

bool hasPngExtension(const std::string& path) {
  if (path.size() <= 4) return false;
  std::string end = path.substr(path.size() - 4);
  for (char& c : end) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return end == ".png";
}

Image readPng(const std::string& path) {
  return decodePng(readWholeFile(path, "PNG"), "cannot read PNG " + quoted(path));
}
