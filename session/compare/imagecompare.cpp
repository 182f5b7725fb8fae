// Frames compared pixel by pixel (see imagecompare.h).
#include "session/compare/imagecompare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace {

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g%%", fraction * 100);
  return text;
}

// The largest of the three channel differences of pixel i (its first byte's index / 3).
int channelDifference(const Image& a, const Image& b, size_t i) {
  int largest = 0;
  for (size_t k = i * 3; k < i * 3 + 3; ++k) largest = std::max(largest, std::abs(int(a.rgb[k]) - int(b.rgb[k])));
  return largest;
}

}  // namespace

ImageComparison compareImages(const Image& expected, const Image& seen, const ImageTolerance& tolerance) {
  if (expected.width != seen.width || expected.height != seen.height)
    throw ImagesNotComparable("different sizes: expected " + sizeText(expected.width, expected.height) + ", seen " +
                              sizeText(seen.width, seen.height));
  ImageComparison c;
  c.tolerance = tolerance;
  c.width = expected.width;
  c.height = expected.height;
  c.left = c.width;
  c.top = c.height;
  for (int y = 0; y < c.height; ++y) {
    for (int x = 0; x < c.width; ++x) {
      const int d = channelDifference(expected, seen, static_cast<size_t>(y) * static_cast<size_t>(c.width) + x);
      c.maxDifference = std::max(c.maxDifference, d);
      if (d <= tolerance.channelThreshold) continue;
      ++c.differing;
      c.left = std::min(c.left, x);
      c.right = std::max(c.right, x);
      c.top = std::min(c.top, y);
      c.bottom = std::max(c.bottom, y);
    }
  }
  if (c.differing == 0) c.left = c.top = 0;
  const double pixels = static_cast<double>(c.width) * c.height;
  c.fraction = pixels > 0 ? static_cast<double>(c.differing) / pixels : 0;
  return c;
}

Image diffImage(const Image& expected, const Image& seen, int channelThreshold) {
  Image diff;
  diff.width = expected.width;
  diff.height = expected.height;
  diff.rgb.resize(expected.rgb.size());
  for (size_t i = 0; i < expected.rgb.size() / 3; ++i) {
    unsigned char* out = &diff.rgb[i * 3];
    if (channelDifference(expected, seen, i) > channelThreshold) {
      out[0] = 255;
      out[1] = out[2] = 0;
      continue;
    }
    const unsigned char* in = &expected.rgb[i * 3];
    const int grey = (int(in[0]) + int(in[1]) + int(in[2])) / 9;  // the mean, at a third of its brightness
    out[0] = out[1] = out[2] = static_cast<unsigned char>(grey);
  }
  return diff;
}

Image comparisonStrip(const Image& expected, const Image& seen, int channelThreshold) {
  const int gap = 4;
  const Image diff = diffImage(expected, seen, channelThreshold);
  Image strip;
  strip.width = 3 * expected.width + 2 * gap;
  strip.height = expected.height;
  strip.rgb.assign(static_cast<size_t>(strip.width) * static_cast<size_t>(strip.height) * 3, 255);
  const size_t row = static_cast<size_t>(expected.width) * 3;
  for (int y = 0; y < strip.height; ++y) {
    const Image* parts[3] = {&expected, &seen, &diff};
    for (size_t k = 0; k < 3; ++k) {
      const size_t to =
          (static_cast<size_t>(y) * static_cast<size_t>(strip.width) + k * static_cast<size_t>(expected.width + gap)) *
          3;
      std::copy_n(parts[k]->rgb.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(y) * row), row,
                  strip.rgb.begin() + static_cast<std::ptrdiff_t>(to));
    }
  }
  return strip;
}

std::string imageSummaryLine(const ImageComparison& c) {
  std::ostringstream line;
  line << (c.same() ? "same: " : "different: ") << c.differing << " of " << static_cast<long long>(c.width) * c.height
       << " pixels (" << percent(c.fraction) << ") differ by more than " << c.tolerance.channelThreshold
       << " in a channel (at most " << percent(c.tolerance.maxFraction) << " may)";
  if (c.differing > 0) line << ", in x " << c.left << ".." << c.right << " y " << c.top << ".." << c.bottom;
  line << ", max difference " << c.maxDifference;
  return line.str();
}
