// Where a script's `click-part BUTTON NODE` clicks: the window pixel where the centre of the first
// shape directly under NODE is drawn, found from the scene graph itself with the oracle's path
// product (oracle/pathproduct.h: no student code), the app's projection and its window. So a check
// clicks the part wherever the submission's robot puts it.
#pragma once

#include <string>

class App;

struct PartPixel {  // window coordinates as GLUT reports them: origin top-left
  int x = 0, y = 0;
};

// Throws std::runtime_error saying what is wrong: no node of that name, no shape directly under it,
// the shape's centre not in front of the eye or outside the window.
PartPixel partWindowPixel(const App& app, const std::string& node);
