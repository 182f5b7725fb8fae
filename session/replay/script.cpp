// Event-script parser (see script.h): splits each line into words, checks the word count against
// the event's form and every number strictly (std::from_chars: no signs but '-', no trailing junk,
// no overflow, then the range).
#include "session/replay/script.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "app/files/image.h"

namespace {

struct EventForm {
  const char* name;
  ScriptEventType type;
  const char* usage;       // what the line should look like, for messages
  int minWords, maxWords;  // including the event's name
};
const EventForm kForms[] = {
    {"key", ScriptEventType::Key, "key K", 2, 2},
    {"keydown", ScriptEventType::KeyDown, "keydown K", 2, 2},
    {"keyup", ScriptEventType::KeyUp, "keyup K", 2, 2},
    {"click", ScriptEventType::Click, "click BUTTON X Y", 4, 4},
    {"click-part", ScriptEventType::ClickPart, "click-part BUTTON NODE", 3, 3},
    {"drag", ScriptEventType::Drag, "drag BUTTON X0 Y0 X1 Y1 [STEPS]", 6, 7},
    {"down", ScriptEventType::Down, "down BUTTON X Y", 4, 4},
    {"move", ScriptEventType::Move, "move X Y", 3, 3},
    {"up", ScriptEventType::Up, "up BUTTON X Y", 4, 4},
    {"resize", ScriptEventType::Resize, "resize W H", 3, 3},
    {"screenshot", ScriptEventType::Screenshot, "screenshot FILE", 2, 2},
    {"state", ScriptEventType::State, "state FILE", 2, 2},
    {"expect", ScriptEventType::Expect, "expect picked|eye|mode|state|image|robot ...", 2, 5},  // parseExpect checks
    {"set-eye", ScriptEventType::SetEye, "set-eye NAME", 2, 2},
    {"set-mode", ScriptEventType::SetMode, "set-mode world-sky|sky-sky", 2, 2},
    {"turn", ScriptEventType::Turn, "turn NODE x|y|z DEGREES", 4, 4},
    {"shift", ScriptEventType::Shift, "shift NODE X Y Z", 5, 5},
};

// "key, keydown, ..., shift": every event's name, for the message about a line that names none.
std::string eventNames() {
  std::string names;
  for (const EventForm& f : kForms) names += (names.empty() ? "" : ", ") + std::string(f.name);
  return names;
}

struct ExpectForm {
  const char* name;
  ExpectKind kind;
  const char* usage;
  int minWords, maxWords;  // including "expect" and the kind
};
const ExpectForm kExpectForms[] = {
    {"picked", ExpectKind::Picked, "expect picked NAME|none", 3, 3},
    {"eye", ExpectKind::Eye, "expect eye NAME", 3, 3},
    {"mode", ExpectKind::Mode, "expect mode world-sky|sky-sky", 3, 3},
    {"state", ExpectKind::State, "expect state FILE [TRANSLATION_TOL [ANGLE_TOL_DEGREES]]", 3, 5},
    {"image", ExpectKind::Image, "expect image FILE [MAX_FRACTION]", 3, 4},
    {"robot", ExpectKind::Robot, "expect robot NAME", 3, 3},
};

}  // namespace

bool isExpectKind(const std::string& word) {
  for (const ExpectForm& f : kExpectForms)
    if (word == f.name) return true;
  return false;
}

std::string expectKindNames() {
  std::string names;
  const size_t n = sizeof(kExpectForms) / sizeof(kExpectForms[0]);
  for (size_t i = 0; i < n; ++i) names += std::string(i == 0 ? "" : i + 1 == n ? " or " : ", ") + kExpectForms[i].name;
  return names;
}

namespace {

// One line being parsed: its words and how to complain about it.
class LineParser {
public:
  LineParser(const std::string& file, int line, std::string text, std::vector<std::string> words)
      : file_(file), line_(line), text_(std::move(text)), words_(std::move(words)) {}

  [[noreturn]] void fail(const std::string& expected) const {
    throw ScriptError(file_ + ":" + std::to_string(line_) + ": expected " + expected + ", got '" + text_ + "'");
  }
  // A problem with one word: names the word and shows the line.
  [[noreturn]] void failWord(size_t index, const std::string& expected) const {
    throw ScriptError(file_ + ":" + std::to_string(line_) + ": expected " + expected + ", got '" + words_[index] +
                      "' in '" + text_ + "'");
  }

  int integer(size_t index, const char* what, int lo, int hi) const {
    const std::string& word = words_[index];
    const std::string expected =
        std::string(what) + " to be an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
    int value = 0;
    const char* first = word.data();
    const char* last = word.data() + word.size();
    const auto [end, error] = std::from_chars(first, last, value);  // decimal, optional '-' only
    if (error != std::errc() || end != last || value < lo || value > hi) failWord(index, expected);
    return value;
  }
  // A decimal number (1e-6, 0.5, 2; std::from_chars: no '+', no hex, no junk) in lo..hi.
  double number(size_t index, const char* what, double lo, double hi) const {
    const std::string& word = words_[index];
    std::ostringstream expected;
    expected << what << " to be a number in " << lo << ".." << hi;
    double value = 0;
    const char* last = word.data() + word.size();
    const auto [end, error] = std::from_chars(word.data(), last, value, std::chars_format::general);
    if (error != std::errc() || end != last || !std::isfinite(value) || value < lo || value > hi)
      failWord(index, expected.str());
    return value;
  }

  int coordinate(size_t index, const char* what) const {
    return integer(index, what, -kMaxScriptCoordinate, kMaxScriptCoordinate);
  }

  ScriptButton button(size_t index) const {
    const std::string& word = words_[index];
    if (word == "left") return ScriptButton::Left;
    if (word == "middle") return ScriptButton::Middle;
    if (word == "right") return ScriptButton::Right;
    failWord(index, "BUTTON to be left, middle or right");
  }

  // K: a key's name from app/keys.h's table (keyNamed), in any case.
  unsigned char key(size_t index) const {
    if (const std::optional<unsigned char> code = keyNamed(words_[index])) return *code;
    failWord(index, "K to be " + keyNamesText());
  }

  const std::string& word(size_t index) const { return words_[index]; }

private:
  const std::string& file_;
  int line_;
  std::string text_;  // the line without its comment, trimmed
  std::vector<std::string> words_;
};

std::string trim(const std::string& s) {
  const char* space = " \t\r\f\v";
  const size_t first = s.find_first_not_of(space);
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(space) - first + 1);
}

std::vector<std::string> splitWords(const std::string& s) {
  std::vector<std::string> words;
  std::istringstream in(s);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

void parseExpect(const LineParser& p, const std::vector<std::string>& words, ScriptEvent& e) {
  const ExpectForm* form = nullptr;
  for (const ExpectForm& f : kExpectForms)
    if (words[1] == f.name) form = &f;
  if (!form) p.failWord(1, "what to expect: " + expectKindNames());
  const int count = static_cast<int>(words.size());
  if (count < form->minWords || count > form->maxWords) p.fail(std::string("'") + form->usage + "'");
  e.expect = form->kind;
  switch (form->kind) {
    case ExpectKind::Picked: e.name = words[2] == "none" ? "" : words[2]; break;
    case ExpectKind::Eye:
    case ExpectKind::Robot: e.name = words[2]; break;
    case ExpectKind::Mode:
      if (words[2] != "world-sky" && words[2] != "sky-sky") p.failWord(2, "the mode to be world-sky or sky-sky");
      e.worldSky = words[2] == "world-sky";
      break;
    case ExpectKind::State:
      e.path = words[2];
      if (count > 3) e.translationTolerance = p.number(3, "TRANSLATION_TOL", 0, kMaxTranslationTolerance);
      if (count > 4) e.angleTolerance = p.number(4, "ANGLE_TOL_DEGREES", 0, kMaxAngleTolerance);
      break;
    case ExpectKind::Image:
      e.path = words[2];
      if (count > 3) e.maxFraction = p.number(3, "MAX_FRACTION", 0, 1);
      break;
  }
}

ScriptEvent parseLine(const LineParser& p, const EventForm& form, const std::vector<std::string>& words) {
  ScriptEvent e;
  e.type = form.type;
  switch (form.type) {
    case ScriptEventType::Key:
    case ScriptEventType::KeyDown:
    case ScriptEventType::KeyUp: e.key = p.key(1); break;
    case ScriptEventType::Click:
    case ScriptEventType::Down:
    case ScriptEventType::Up:
      e.button = p.button(1);
      e.x = p.coordinate(2, "X");
      e.y = p.coordinate(3, "Y");
      break;
    case ScriptEventType::ClickPart:
      e.button = p.button(1);
      e.name = p.word(2);
      break;
    case ScriptEventType::Drag:
      e.button = p.button(1);
      e.x = p.coordinate(2, "X0");
      e.y = p.coordinate(3, "Y0");
      e.x1 = p.coordinate(4, "X1");
      e.y1 = p.coordinate(5, "Y1");
      if (words.size() == 7) e.steps = p.integer(6, "STEPS", 1, kMaxDragSteps);
      break;
    case ScriptEventType::Move:
      e.x = p.coordinate(1, "X");
      e.y = p.coordinate(2, "Y");
      break;
    case ScriptEventType::Resize:
      e.width = p.integer(1, "W", 0, kMaxScriptWindowSize);
      e.height = p.integer(2, "H", 0, kMaxScriptWindowSize);
      break;
    case ScriptEventType::Screenshot:
      if (!hasPngExtension(p.word(1))) p.failWord(1, "FILE to end in .png");
      e.path = p.word(1);
      break;
    case ScriptEventType::State: e.path = p.word(1); break;
    case ScriptEventType::Expect: parseExpect(p, words, e); break;
    case ScriptEventType::SetEye: e.name = p.word(1); break;
    case ScriptEventType::SetMode:
      if (words[1] != "world-sky" && words[1] != "sky-sky") p.failWord(1, "the mode to be world-sky or sky-sky");
      e.worldSky = words[1] == "world-sky";
      break;
    case ScriptEventType::Turn:
      e.name = p.word(1);
      if (words[2] != "x" && words[2] != "y" && words[2] != "z") p.failWord(2, "AXIS to be x, y or z");
      e.axis = words[2][0] - 'x';
      e.degrees = p.number(3, "DEGREES", -kMaxTurnDegrees, kMaxTurnDegrees);
      break;
    case ScriptEventType::Shift:
      e.name = p.word(1);
      e.shift[0] = p.number(2, "X", -kMaxShift, kMaxShift);
      e.shift[1] = p.number(3, "Y", -kMaxShift, kMaxShift);
      e.shift[2] = p.number(4, "Z", -kMaxShift, kMaxShift);
      break;
  }
  return e;
}

}  // namespace

std::optional<ScriptEvent> parseScriptLine(const std::string& line, const std::string& fileName, int lineNumber) {
  const std::string content = trim(line.substr(0, line.find('#')));
  if (content.empty()) return std::nullopt;
  const std::vector<std::string> words = splitWords(content);
  const LineParser p(fileName, lineNumber, content, words);

  const EventForm* form = nullptr;
  for (const EventForm& f : kForms)
    if (words[0] == f.name) form = &f;
  if (!form) p.fail("an event (" + eventNames() + ")");
  const int count = static_cast<int>(words.size());
  if (form->type != ScriptEventType::Expect && (count < form->minWords || count > form->maxWords))
    p.fail(std::string("'") + form->usage + "'");
  if (form->type == ScriptEventType::Expect && count < 2) p.fail(std::string("'") + form->usage + "'");

  ScriptEvent e = parseLine(p, *form, words);
  e.file = fileName;
  e.line = lineNumber;
  return e;
}

std::vector<ScriptEvent> parseScript(const std::string& text, const std::string& fileName) {
  std::vector<ScriptEvent> events;
  // Editors on Windows may start a UTF-8 file with a byte-order mark: it is not part of line 1.
  const std::string bom = "\xEF\xBB\xBF";
  std::istringstream in(text.compare(0, bom.size(), bom) == 0 ? text.substr(bom.size()) : text);
  int lineNumber = 0;
  for (std::string raw; std::getline(in, raw);)
    if (auto e = parseScriptLine(raw, fileName, ++lineNumber)) events.push_back(std::move(*e));
  return events;
}

namespace {
// Shortest text that reads back as the same double.
std::string shortest(double v) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, v);
  return std::string(text, result.ptr);
}
}  // namespace

std::string expectationText(const ScriptEvent& e) {
  switch (e.expect) {
    case ExpectKind::Picked: return "expect picked " + (e.name.empty() ? std::string("none") : e.name);
    case ExpectKind::Eye: return "expect eye " + e.name;
    case ExpectKind::Robot: return "expect robot " + e.name;
    case ExpectKind::Mode: return std::string("expect mode ") + (e.worldSky ? "world-sky" : "sky-sky");
    case ExpectKind::State: {
      std::string text = "expect state " + e.path;
      if (e.translationTolerance) text += " " + shortest(*e.translationTolerance);
      if (e.angleTolerance) text += " " + shortest(*e.angleTolerance);
      return text;
    }
    case ExpectKind::Image:
      return "expect image " + e.path + (e.maxFraction ? " " + shortest(*e.maxFraction) : std::string());
  }
  return "expect";
}
