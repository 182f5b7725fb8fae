// The headless runner's event script: one event per line, parsed and checked completely before
// anything is replayed (replay.h replays it). Pure text processing: no GL, no App (its own library,
// asst4_script, which the grader links to read check files' expectations).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/keys.h"

// Grammar (coordinates are window pixels, origin top-left, as GLUT reports them):
//   key K                              press and release key K
//   keydown K / keyup K                press / release only (e.g. keydown space ... keyup space)
//   click BUTTON X Y                   press and release at (X, Y)
//   click-part BUTTON NODE             press and release where the part NODE (all the shapes on that
//                                      joint) is visible, near the middle of its largest visible
//                                      area (session/replay/partpixel.h), e.g. click-part left robot1/neck
//   drag BUTTON X0 Y0 X1 Y1 [STEPS]    press at (X0, Y0), STEPS motions to (X1, Y1), release there
//   down BUTTON X Y / move X Y / up BUTTON X Y   (move with no button down: a passive motion)
//   resize W H                         0 <= W, H <= 16384 (0 = a minimised window)
//   screenshot FILE.png                the current frame as PNG (FILE: one word, no spaces)
//   state FILE                         the scene's state as JSON
//   expect picked NAME|none            what the last pick activated (a node's name, or nothing)
//   expect eye NAME                    the eye (sky, robot1, ...)
//   expect mode world-sky|sky-sky      the sky camera's frame
//   expect state FILE [T [A]]          every node within T world units and A degrees of a state file
//   expect image FILE [F]              at most a fraction F of the frame's pixels differ from a PNG
//   expect robot NAME                  NAME is a complete robot by the handout's rule (session/statefile/robotrule.h)
// Set-up events: harness code that puts the scene in a known state without the tasks' code (no v,
// no m, no drag), so that a check reaches its subject whatever the student's other parts do:
//   set-eye NAME                       the eye is NAME (sky, robot1, ...), without v (Task 3's cycleEye)
//   set-mode world-sky|sky-sky         the sky camera's frame, without m (whatever the eye and the pick)
//   turn NODE x|y|z DEGREES            NODE's RBT becomes RBT * R_axis(DEGREES): a turn about its own
//                                      origin and axis, in its own frame (right-handed, degrees)
//   shift NODE X Y Z                   NODE's RBT becomes T(X, Y, Z) * RBT: a move in its parent's frame
// NODE is a transform node's name as click-part takes it (robot1, robot1/right-shoulder, sky, ...).
// K is a key as app/keys.h's table names it, in any case: one printable character (p, v, m, f, a, h,
// s, r, ...), a name (Esc, space, Ctrl-Z, tab, enter, hash: the '#' key, as '#' starts a comment,
// ...) or Ctrl-A .. Ctrl-Z (the codes 1..26 GLUT reports for Ctrl+letter); keyName writes it back.
// BUTTON is left, middle or right. Numbers are decimal integers (optional '-'), nothing else;
// coordinates lie in -100000..100000, STEPS in 1..10000 (default 8). T, A and F are decimal
// numbers (1e-6, 0.5, 2): T in 0..1e6, A in 0..180, F in 0..1; left out, the comparison's defaults
// apply (session/compare/); DEGREES (-360..360) and X, Y, Z (-1000..1000 world units) are decimal numbers
// too. '#' starts a comment; blank lines are ignored; a UTF-8 byte-order mark at the start of the
// text is skipped. What an expectation means, and when its files are read, is
// session/replay/expect.h's; the parser only checks its form (the names of set-up events are checked
// against the scene before anything replays: replay.h's checkSetUpEvents).
constexpr int kMaxScriptCoordinate = 100000;
constexpr int kMaxScriptWindowSize = 16384;
constexpr int kMaxDragSteps = 10000;
constexpr int kDefaultDragSteps = 8;
constexpr double kMaxTranslationTolerance = 1e6;
constexpr double kMaxAngleTolerance = 180;
constexpr double kMaxTurnDegrees = 360;
constexpr double kMaxShift = 1000;

enum class ScriptEventType {
  Key,
  KeyDown,
  KeyUp,
  Click,
  ClickPart,
  Drag,
  Down,
  Move,
  Up,
  Resize,
  Screenshot,
  State,
  Expect,
  SetEye,
  SetMode,
  Turn,
  Shift  // set-up events
};
enum class ScriptButton { Left, Middle, Right };
enum class ExpectKind { Picked, Eye, Mode, State, Image, Robot };

struct ScriptEvent {
  ScriptEventType type = ScriptEventType::Key;
  std::string file;  // the script's name and the event's line (1-based), for messages
  int line = 0;
  unsigned char key = 0;                     // Key, KeyDown, KeyUp
  ScriptButton button = ScriptButton::Left;  // Click, ClickPart, Drag, Down, Up
  int x = 0, y = 0;                          // Click, Down, Move, Up; Drag's start
  int x1 = 0, y1 = 0;                        // Drag's end
  int steps = kDefaultDragSteps;             // Drag
  int width = 0, height = 0;                 // Resize
  std::string path;                          // Screenshot, State; Expect State / Image: the file
  ExpectKind expect = ExpectKind::Picked;    // Expect
  std::string name;             // ClickPart, Expect Picked ("" = none), Eye, Robot, SetEye, Turn, Shift: a node's name
  bool worldSky = true;         // Expect Mode, SetMode
  int axis = 0;                 // Turn: 0 x, 1 y, 2 z
  double degrees = 0;           // Turn
  double shift[3] = {0, 0, 0};  // Shift: X, Y, Z
  std::optional<double> translationTolerance;  // Expect State: T, A (unset: the defaults)
  std::optional<double> angleTolerance;
  std::optional<double> maxFraction;  // Expect Image: F (unset: the default)

  std::string where() const { return file + ":" + std::to_string(line); }  // "s.txt:3"
};

// Thrown for the first malformed line: "FILE:LINE: expected ..., got '...'".
struct ScriptError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parses a whole script; fileName is used only in messages (and copied into each event).
// Throws ScriptError for the first malformed line. An empty script is valid (no events).
std::vector<ScriptEvent> parseScript(const std::string& text, const std::string& fileName);

// Parses one line of a script (lineNumber is 1-based, for messages): no event for a blank or
// comment-only line. Throws ScriptError if it is malformed. parseScript calls it for every line;
// the grader's check files (grading/grader/checkfile.h) call it for their `expect` lines.
std::optional<ScriptEvent> parseScriptLine(const std::string& line, const std::string& fileName, int lineNumber);

// An expectation's line as the script would write it ("expect picked none", "expect state a.json
// 0.001"), for messages. Precondition: e.type == Expect.
std::string expectationText(const ScriptEvent& e);

// Whether word is a kind of expectation the runner knows (picked, eye, ...), and their names as a
// list for a message ("picked, eye, mode, state, image or robot"): the one table of them.
bool isExpectKind(const std::string& word);
std::string expectKindNames();
