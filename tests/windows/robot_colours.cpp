// robot_colours: does a screenshot of the default scene show both robots? Counts the pixels of
// robot1's colour (red, app/scene.h's kRobot1Color) in the left half of the image and of robot2's
// (blue, kRobot2Color) in the right half, as the sky camera sees them; each needs at least
// kMinPixels. Built for Windows and run under Wine by scripts/windows-check.sh, so that it checks
// the PNG reader there too. Usage: robot_colours PNG. Exit 0 both seen, 1 not, 2 bad input.
#include <exception>
#include <iostream>

#include "app/files/image.h"

namespace {

constexpr int kMinPixels = 500;  // each robot covers tens of thousands of a 512x512 frame

// A shaded pure red or blue: that channel bright, the other two dark. The sky (light blue) and
// the ground (dark green) are neither; the picked part's highlight is red with some green and
// blue, so it may or may not count.
bool isShadedPrimary(const unsigned char* p, int channel) {
  const int bright = p[channel], other1 = p[(channel + 1) % 3], other2 = p[(channel + 2) % 3];
  return bright >= 80 && other1 * 3 < bright && other2 * 3 < bright;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: robot_colours PNG\n";
    return 2;
  }
  Image image;
  try {
    image = readPng(argv[1]);
  } catch (const std::exception& e) {
    std::cerr << "robot_colours: " << e.what() << '\n';
    return 2;
  }
  long red = 0, blue = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const unsigned char* p = &image.rgb[(static_cast<size_t>(y) * image.width + x) * 3];
      if (x < image.width / 2 && isShadedPrimary(p, 0)) ++red;
      if (x >= image.width / 2 && isShadedPrimary(p, 2)) ++blue;
    }
  std::cout << argv[1] << ": " << image.width << "x" << image.height << ", robot1 (red) " << red
            << " pixels in the left half, robot2 (blue) " << blue << " in the right half\n";
  if (red < kMinPixels || blue < kMinPixels) {
    std::cout << "robot_colours: " << (red < kMinPixels ? "robot1 (red)" : "robot2 (blue)")
              << " is missing (fewer than " << kMinPixels << " pixels)\n";
    return 1;
  }
  return 0;
}
