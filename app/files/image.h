// Images: an 8-bit RGB image and its PNG file (libpng), read and written whole (fileio.h). No
// OpenGL: the read-back of a frame is glsupport.h's readFramebuffer. Used by the window and
// headless programs, asst4-compare and the grader.
#pragma once

#include <string>
#include <vector>

// An 8-bit RGB image. Rows are stored top row first, 3 bytes per pixel, no padding:
// rgb.size() == width * height * 3 for any valid image.
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

// "WxH": how --size takes a window size and how every message writes a window's or an image's size.
std::string sizeText(int width, int height);

// Each function below reports failure by throwing std::runtime_error whose message names the file
// and the reason.

// Encodes `img` as an 8-bit RGB PNG and writes it to `path` like writeFileAtomic (fileio.h).
// Message on failure, e.g.: "cannot write screenshot 'x/y.png': No such file or directory".
void writePngAtomic(const std::string& path, const Image& img);

// Writes `img` as a PNG under the first free name produced by `pattern`
// ("shots/screenshot-%04d.png"), like writeFileNoOverwrite (fileio.h). Returns the path written.
std::string writePngNoOverwrite(const std::string& pattern, const Image& img);

// Whether path ends in .png (any case): screenshots are PNG files, and a name saying otherwise
// would mislead whoever opens them.
bool hasPngExtension(const std::string& path);

// Reads a PNG into 8-bit RGB: palette and grey images are expanded, 16-bit samples reduced to
// 8 (as sRGB unless a gAMA chunk says otherwise), alpha is dropped (not composited). Throws
// naming the path on any error.
Image readPng(const std::string& path);
