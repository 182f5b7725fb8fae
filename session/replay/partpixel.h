// Where a script's `click-part BUTTON NODE` clicks: a window pixel where the part NODE (all its
// shapes) is visible, found with the oracle's path product and ray caster (no student code), the
// app's projection and its window. So a check clicks the part however the submission builds it.
#pragma once

#include <string>

class App;

struct PartPixel {  // window coordinates as GLUT reports them: origin top-left
  int x = 0, y = 0;
};

// The part is every shape whose transform node is NODE (a ball at the joint as much as the limb).
// The pixel: the part's shapes are projected to bound the window pixels where it can be drawn; a
// grid over them (every pixel, or at most 128 a side, evenly spaced) is ray cast through the pixel
// each lands on (App::toFramebuffer); of the samples whose nearest hit is one of NODE's shapes,
// the largest 4-connected group is taken and, in it, the sample farthest from the group's edge
// (ties: nearest its centroid, then the first in reading order). The same scene, eye and window
// always give the same pixel. Throws std::runtime_error saying what is wrong: no node of that
// name, no shape directly under it, the part not in front of the eye, the window minimised, the
// part drawn outside the window, or no sampled pixel of it visible (other shapes cover it).
PartPixel partWindowPixel(const App& app, const std::string& node);
