// Two frames compared pixel by pixel: how many pixels differ by more than a per-channel threshold,
// where they are, and a diff image that shows them. One implementation for asst4-compare and for
// scripts' `expect image`. Relies on app/files/image.h's Image only: no GL.
#pragma once

#include <stdexcept>
#include <string>

#include "app/files/image.h"

// A pixel differs when one of its channels differs by more than this (of 255): shading rounding
// on another CPU or Mesa build stays below it; a part drawn one pixel off does not (robot red
// against sky blue is a difference of ~200).
constexpr int kDefaultChannelThreshold = 8;
// The fraction of the frame that may differ: a few pixels on edges that rounding can flip
// (26 pixels of 512x512); a part turned by a degree changes more.
constexpr double kDefaultMaxFraction = 1e-4;

struct ImageTolerance {
  int channelThreshold = kDefaultChannelThreshold;  // 0..255
  double maxFraction = kDefaultMaxFraction;         // 0..1
};

struct ImageComparison {
  ImageTolerance tolerance;
  int width = 0, height = 0;
  long long differing = 0;                         // pixels with a channel differing by more than the threshold
  double fraction = 0;                             // differing / (width * height)
  int maxDifference = 0;                           // the largest channel difference anywhere (0..255)
  int left = 0, top = 0, right = -1, bottom = -1;  // the differing pixels' bounding box, top-left origin

  bool same() const { return fraction <= tolerance.maxFraction; }
};

// Images of different sizes.
struct ImagesNotComparable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws ImagesNotComparable ("expected 512x512, seen 256x256") if the sizes differ.
ImageComparison compareImages(const Image& expected, const Image& seen, const ImageTolerance& tolerance);

// Where they differ: pixels beyond the threshold in red (255, 0, 0), every other pixel the
// expected image's grey level at a third of its brightness (r = g = b <= 85), so the scene stays
// recognisable behind the red. Same size as the inputs (precondition: they have one size).
Image diffImage(const Image& expected, const Image& seen, int channelThreshold);

// The three frames a student needs to see a difference, side by side left to right with a white
// gap of 4 pixels between them: expected, seen and diffImage(expected, seen, channelThreshold).
// Precondition: expected and seen have one size.
Image comparisonStrip(const Image& expected, const Image& seen, int channelThreshold);

// "same: 0 of 262144 pixels (0%) differ by more than 8 in a channel (at most 0.01% may)" or
// "different: 8412 of 262144 pixels (3.21%) differ by more than 8 in a channel (at most 0.01%
// may), in x 100..180 y 200..260, max difference 203".
std::string imageSummaryLine(const ImageComparison& c);
