// The app's key and mouse bindings, in one table: the help (key h) prints it, App::keyboard
// handles exactly these keys, and tests/test_keys.cpp checks that README.md and docs/course.md
// list the same keys. The course's keys and where this app adds its own: docs/course.md.
#pragma once

#include <string>

// Keys beyond the course's, left free by it and by its next assignment (keyframes). GLUT reports
// Ctrl+letter as the ASCII control code: Ctrl-A = 1 ... Ctrl-Z = 26.
constexpr unsigned char kKeyUndo = 26;      // Ctrl-Z
constexpr unsigned char kKeyRedo = 25;      // Ctrl-Y
constexpr unsigned char kKeySavePose = 19;  // Ctrl-S
constexpr unsigned char kKeyLoadPose = 15;  // Ctrl-O
constexpr unsigned char kKeyReset = 'r';

struct KeyBinding {
  unsigned char code;  // what GLUT's keyboard callback reports
  const char* name;    // as the docs' key tables write it
  const char* does;    // the help's line
};

inline constexpr KeyBinding kKeyBindings[] = {
    {27, "Esc", "quit"},
    {'h', "h", "this help"},
    {'s', "s", "screenshot of the current frame (screenshot-NNNN.png, never overwrites)"},
    {'f', "f", "toggle the fragment shader: diffuse-lit / solid colour"},
    {'v', "v", "cycle the eye: sky camera -> robot1 -> robot2 -> sky camera"},
    {'m', "m", "with the sky camera as eye and nothing picked: world-sky (orbit) / sky-sky (ego)"},
    {'p', "p", "picking: the next left click picks a part (not a robot: the eye)"},
    {'a', "a", "show / hide the arcball"},
    {'c', "c", "ID view: the picker's ID frame (raw, then brightened, then off); the title names the ID "
               "and the part under the mouse"},
    {'t', "t", "axis triads, x red, y green, z blue: C(l) of the part that moves (thick), its parent's C(s) "
               "(thin), A = (C(l))_T (C(e))_R (long, dashed), the eye's C(e) (lower-left corner)"},
    {' ', "space (held)", "with the left button: the middle button"},
    {kKeyReset, "r", "reset every robot to the starting scene (undoable)"},
    {kKeyUndo, "Ctrl-Z", "undo the last change to the pose (a drag, r, Ctrl-O)"},
    {kKeyRedo, "Ctrl-Y", "redo what Ctrl-Z undid"},
    {kKeySavePose, "Ctrl-S", "save the pose as pose-NNNN.json (never overwrites)"},
    {kKeyLoadPose, "Ctrl-O", "load the pose saved last"},
};

struct MouseBinding {
  const char* name;  // as README.md's mouse table writes it
  const char* does;
};

inline constexpr MouseBinding kMouseBindings[] = {
    {"left drag", "rotate (arcball about the part's joint: twice the angle between the two points on the ball)"},
    {"right drag", "translate in the eye's x/y"},
    {"middle drag, left+right, space+left", "translate along the eye's z"},
};

// Every binding above, one per line (long ones wrapped), as key h prints it.
std::string bindingsHelpText();
