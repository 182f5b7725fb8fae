// libFuzzer target for the event-script parser (script.h): any bytes either parse or throw
// ScriptError, and what parses keeps the parser's contract (ranges, one-word paths and names,
// finite tolerances) and reads back the same when written out again. A broken contract aborts,
// which the fuzzer reports as a crash.
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "app/files/image.h"
#include "session/replay/script.h"

namespace {

[[noreturn]] void broken(const ScriptEvent& e, const char* what) {
  std::fprintf(stderr, "fuzz_script: %s: contract broken: %s\n", e.where().c_str(), what);
  std::abort();
}

const char* buttonWord(ScriptButton b) {
  switch (b) {
    case ScriptButton::Middle: return "middle";
    case ScriptButton::Right: return "right";
    case ScriptButton::Left: break;
  }
  return "left";
}

// Shortest text that reads back as the same double.
std::string decimal(double v) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, v);
  return " " + std::string(text, result.ptr);
}

// The script line that means e (the grammar of script.h).
std::string format(const ScriptEvent& e) {
  const auto n = [](int v) { return " " + std::to_string(v); };
  const std::string button = std::string(" ") + buttonWord(e.button);
  switch (e.type) {
    case ScriptEventType::Key: return "key " + keyName(e.key);
    case ScriptEventType::KeyDown: return "keydown " + keyName(e.key);
    case ScriptEventType::KeyUp: return "keyup " + keyName(e.key);
    case ScriptEventType::Click: return "click" + button + n(e.x) + n(e.y);
    case ScriptEventType::ClickPart: return "click-part" + button + " " + e.name;
    case ScriptEventType::Drag: return "drag" + button + n(e.x) + n(e.y) + n(e.x1) + n(e.y1) + n(e.steps);
    case ScriptEventType::Down: return "down" + button + n(e.x) + n(e.y);
    case ScriptEventType::Move: return "move" + n(e.x) + n(e.y);
    case ScriptEventType::Up: return "up" + button + n(e.x) + n(e.y);
    case ScriptEventType::Resize: return "resize" + n(e.width) + n(e.height);
    case ScriptEventType::Screenshot: return "screenshot " + e.path;
    case ScriptEventType::State: return "state " + e.path;
    case ScriptEventType::Expect: return expectationText(e);
    case ScriptEventType::SetEye: return "set-eye " + e.name;
    case ScriptEventType::SetMode: return std::string("set-mode ") + (e.worldSky ? "world-sky" : "sky-sky");
    case ScriptEventType::Turn:
      return "turn " + e.name + " " + std::string(1, static_cast<char>('x' + e.axis)) + decimal(e.degrees);
    case ScriptEventType::Shift:
      return "shift " + e.name + decimal(e.shift[0]) + decimal(e.shift[1]) + decimal(e.shift[2]);
  }
  return "";
}

bool inRange(int v, int lo, int hi) { return v >= lo && v <= hi; }

bool oneWord(const std::string& s) { return !s.empty() && s.find_first_of(" \t\r\n\f\v#") == std::string::npos; }

bool finiteIn(const std::optional<double>& v, double lo, double hi) {
  return !v || (std::isfinite(*v) && *v >= lo && *v <= hi);
}

void checkExpectContract(const ScriptEvent& e) {
  switch (e.expect) {
    case ExpectKind::Picked:  // "" is `none`
      if (!e.name.empty() && (!oneWord(e.name) || e.name == "none")) broken(e, "picked name");
      break;
    case ExpectKind::Eye:
      if (!oneWord(e.name)) broken(e, "eye name is not one word");
      break;
    case ExpectKind::Robot:
      if (!oneWord(e.name)) broken(e, "robot name is not one word");
      break;
    case ExpectKind::Mode: break;
    case ExpectKind::State:
      if (!oneWord(e.path)) broken(e, "expected state path is not one word");
      if (!finiteIn(e.translationTolerance, 0, kMaxTranslationTolerance)) broken(e, "translation tolerance");
      if (!finiteIn(e.angleTolerance, 0, kMaxAngleTolerance)) broken(e, "angle tolerance");
      if (e.angleTolerance && !e.translationTolerance) broken(e, "an angle tolerance without a translation one");
      if (e.maxFraction) broken(e, "a state expectation with a fraction");
      break;
    case ExpectKind::Image:
      if (!oneWord(e.path)) broken(e, "expected image path is not one word");
      if (!finiteIn(e.maxFraction, 0, 1)) broken(e, "max fraction");
      if (e.translationTolerance || e.angleTolerance) broken(e, "an image expectation with tolerances");
      break;
  }
}

void checkContract(const ScriptEvent& e, int lines) {
  if (e.file != "fuzz.txt" || e.line < 1 || e.line > lines) broken(e, "file or line");
  const int c = kMaxScriptCoordinate;
  switch (e.type) {
    case ScriptEventType::Key:
    case ScriptEventType::KeyDown:
    case ScriptEventType::KeyUp:
      if (e.key == 0) broken(e, "key 0");
      break;
    case ScriptEventType::Drag:
      if (!inRange(e.x1, -c, c) || !inRange(e.y1, -c, c)) broken(e, "drag end out of range");
      if (!inRange(e.steps, 1, kMaxDragSteps)) broken(e, "steps out of range");
      [[fallthrough]];
    case ScriptEventType::Click:
    case ScriptEventType::Down:
    case ScriptEventType::Move:
    case ScriptEventType::Up:
      if (!inRange(e.x, -c, c) || !inRange(e.y, -c, c)) broken(e, "coordinate out of range");
      break;
    case ScriptEventType::ClickPart:
      if (!oneWord(e.name)) broken(e, "node name is not one word");
      break;
    case ScriptEventType::Resize:
      if (!inRange(e.width, 0, kMaxScriptWindowSize) || !inRange(e.height, 0, kMaxScriptWindowSize))
        broken(e, "size out of range");
      break;
    case ScriptEventType::Screenshot:
    case ScriptEventType::State:
      if (!oneWord(e.path)) broken(e, "path is not one word");
      if (e.type == ScriptEventType::Screenshot && !hasPngExtension(e.path)) broken(e, "screenshot not .png");
      break;
    case ScriptEventType::Expect: checkExpectContract(e); break;
    case ScriptEventType::SetEye:
    case ScriptEventType::SetMode:
      if (e.type == ScriptEventType::SetEye && !oneWord(e.name)) broken(e, "eye name is not one word");
      break;
    case ScriptEventType::Turn:
      if (!oneWord(e.name) || !inRange(e.axis, 0, 2)) broken(e, "turn's node or axis");
      if (!finiteIn(e.degrees, -kMaxTurnDegrees, kMaxTurnDegrees)) broken(e, "turn's degrees");
      break;
    case ScriptEventType::Shift:
      if (!oneWord(e.name)) broken(e, "shift's node is not one word");
      for (double v : e.shift)
        if (!finiteIn(v, -kMaxShift, kMaxShift)) broken(e, "shift out of range");
      break;
  }
}

bool sameEvent(const ScriptEvent& a, const ScriptEvent& b) {
  return a.type == b.type && a.key == b.key && a.button == b.button && a.x == b.x && a.y == b.y && a.x1 == b.x1 &&
         a.y1 == b.y1 && a.steps == b.steps && a.width == b.width && a.height == b.height && a.path == b.path &&
         a.expect == b.expect && a.name == b.name && a.worldSky == b.worldSky &&
         a.translationTolerance == b.translationTolerance && a.angleTolerance == b.angleTolerance &&
         a.maxFraction == b.maxFraction && a.axis == b.axis && a.degrees == b.degrees && a.shift[0] == b.shift[0] &&
         a.shift[1] == b.shift[1] && a.shift[2] == b.shift[2];
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<ScriptEvent> events;
  try {
    events = parseScript(text, "fuzz.txt");
  } catch (const ScriptError& error) {
    const std::string message = error.what();
    if (message.rfind("fuzz.txt:", 0) != 0 || message.find(": expected ") == std::string::npos) {
      std::fprintf(stderr, "fuzz_script: an error that names no line: %s\n", message.c_str());
      std::abort();
    }
    return 0;
  }
  int lines = 1;
  for (char ch : text) lines += ch == '\n';
  std::string written;
  for (const ScriptEvent& e : events) {
    checkContract(e, lines);
    written += format(e) + "\n";
  }
  // Written out and parsed again: the same events, one per line.
  const std::vector<ScriptEvent> again = parseScript(written, "fuzz.txt");  // must not throw
  if (again.size() != events.size()) broken(events.front(), "re-parse gives another event count");
  for (size_t i = 0; i < events.size(); ++i) {
    if (!sameEvent(events[i], again[i])) broken(events[i], ("re-parse differs: " + format(events[i])).c_str());
    if (again[i].line != static_cast<int>(i) + 1) broken(again[i], "re-parse line numbers");
  }
  return 0;
}
