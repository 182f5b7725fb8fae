// The app's keys, in one table (code, name, help text, command), and its mouse bindings: the help
// (key h) prints them, App::keyboard dispatches on the table's commands, event scripts name keys by
// the table's names (session/replay/script.h), and tests/test_keys.cpp checks that README.md and
// docs/course.md list the same keys. The course's keys and where this app adds its own: docs/course.md.
#pragma once

#include <optional>
#include <string>

// Keys beyond the course's are left free by it and by its next assignment (keyframes). GLUT reports
// Ctrl+letter as the ASCII control code: Ctrl-A = 1 ... Ctrl-Z = 26.

// What a bound key does. App::keyboard (app/events.cpp) switches on it, every command in one switch.
enum class KeyCommand {
  None,  // a key the app does not bind: a script may still press it, by its name
  Quit,
  Help,
  Screenshot,
  ToggleShader,
  CycleEye,
  ToggleSkyFrame,
  Pick,
  ToggleArcball,
  MiddleButton,
  IdView,
  Triads,
  Reset,
  Undo,
  Redo,
  SavePose,
  LoadPose,
};

struct KeyBinding {
  unsigned char code;  // what GLUT's keyboard callback reports
  const char* name;    // the key's one spelling: the help, the docs' key tables, scripts' `key NAME`
  const char* alias;   // another name a script may use, or nullptr (names are read in any case)
  const char* does;    // the help's line; nullptr for a key the app does not bind
  KeyCommand command;
};

inline constexpr KeyBinding kKeyBindings[] = {
    {27, "Esc", "escape", "quit", KeyCommand::Quit},
    {'h', "h", nullptr, "this help", KeyCommand::Help},
    {'s', "s", nullptr, "screenshot of the current frame (screenshot-NNNN.png, never overwrites)",
     KeyCommand::Screenshot},
    {'f', "f", nullptr, "toggle the fragment shader: diffuse-lit / solid colour", KeyCommand::ToggleShader},
    {'v', "v", nullptr, "cycle the eye: sky camera -> robot1 -> robot2 -> sky camera", KeyCommand::CycleEye},
    {'m', "m", nullptr, "with the sky camera as eye and nothing picked: world-sky (orbit) / sky-sky (ego)",
     KeyCommand::ToggleSkyFrame},
    {'p', "p", nullptr, "picking: the next left click picks a part (not a robot: the eye)", KeyCommand::Pick},
    {'a', "a", nullptr, "show / hide the arcball", KeyCommand::ToggleArcball},
    {'c', "c", nullptr,
     "ID view: the picker's ID frame (raw, then brightened, then off); the title names the ID "
     "and the part under the mouse",
     KeyCommand::IdView},
    {'t', "t", nullptr,
     "axis triads, x red, y green, z blue: C(l) of the part that moves (thick), its parent's "
     "C(s) (thin), A = (C(l))_T (C(e))_R (long, dashed), the eye's C(e) (lower-left corner)",
     KeyCommand::Triads},
    {' ', "space", nullptr, "held, with the left button: the middle button", KeyCommand::MiddleButton},
    {'r', "r", nullptr, "reset every robot to the starting scene (undoable)", KeyCommand::Reset},
    {26, "Ctrl-Z", nullptr, "undo the last change to the pose (a drag, r, Ctrl-O)", KeyCommand::Undo},
    {25, "Ctrl-Y", nullptr, "redo what Ctrl-Z undid", KeyCommand::Redo},
    {19, "Ctrl-S", nullptr, "save the pose as pose-NNNN.json (never overwrites)", KeyCommand::SavePose},
    {15, "Ctrl-O", nullptr, "load the pose saved last", KeyCommand::LoadPose},
    // Unbound keys with names, for scripts; any other printable character is its own name, and
    // Ctrl-A .. Ctrl-Z name the other control codes ('#' needs one: it starts a script's comment).
    {'\t', "tab", nullptr, nullptr, KeyCommand::None},
    {'\r', "enter", "return", nullptr, KeyCommand::None},  // what GLUT reports for Return
    {8, "backspace", nullptr, nullptr, KeyCommand::None},  // also Ctrl-H's code: the key's own name wins
    {127, "delete", nullptr, nullptr, KeyCommand::None},
    {'#', "hash", nullptr, nullptr, KeyCommand::None},
};

// The command the key with this code is bound to; KeyCommand::None if none.
KeyCommand keyCommand(unsigned char code);

// The code of the key bound to command (command is not None).
constexpr unsigned char keyFor(KeyCommand command) {
  for (const KeyBinding& key : kKeyBindings)
    if (key.command == command) return key.code;
  return 0;
}

// The code a key's name stands for, in any case: a name or alias of the table, one printable
// character (itself), or Ctrl-A .. Ctrl-Z. Empty for anything else.
std::optional<unsigned char> keyNamed(const std::string& name);

// The key's one spelling, which keyNamed reads back: the table's name, Ctrl-A .. Ctrl-Z, or the
// character itself ("p", "Esc", "space", "Ctrl-Z").
std::string keyName(unsigned char code);

// What keyNamed accepts, for messages: "one printable character or a key name (Esc, space, ...)".
std::string keyNamesText();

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
