// The scene's state as JSON (format 1): window, eye, picked node, projection, every transform node
// (RBT and world frame), every shape (draw order) and the geometries. For graders and bug reports.
#pragma once

#include <string>

class App;

std::string stateToJson(const App& app);  // pretty-printed, floats in shortest round-trip form
