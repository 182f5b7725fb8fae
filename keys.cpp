// The help text made from the key and mouse tables of keys.h.
#include "keys.h"

#include <algorithm>
#include <cstring>
#include <string>

namespace {

// Appends "  NAME  DOES" with NAME padded to nameWidth, wrapping DOES at word breaks so that no line
// is longer than kWidth; continuation lines start under DOES.
void appendRow(std::string& text, const char* name, const char* does, size_t nameWidth) {
  constexpr size_t kWidth = 100;
  std::string line = "  " + std::string(name);
  line.resize(2 + nameWidth, ' ');
  const size_t indent = line.size();
  const std::string words = does;
  size_t start = 0;
  while (start < words.size()) {
    size_t end = words.find(' ', start);
    if (end == std::string::npos) end = words.size();
    const std::string word = words.substr(start, end - start);
    if (line.size() > indent && line.size() + 1 + word.size() > kWidth) {
      text += line + '\n';
      line = std::string(indent, ' ');
    }
    if (line.size() > indent) line += ' ';
    line += word;
    start = end + 1;
  }
  text += line + '\n';
}

}  // namespace

std::string bindingsHelpText() {
  std::string text = "Keys:\n";
  size_t keyWidth = 0;
  for (const KeyBinding& key : kKeyBindings) keyWidth = std::max(keyWidth, std::strlen(key.name));
  for (const KeyBinding& key : kKeyBindings) appendRow(text, key.name, key.does, keyWidth + 1);
  text += "Mouse (moves the picked part, or the eye when nothing is picked):\n";
  size_t mouseWidth = 0;
  for (const MouseBinding& gesture : kMouseBindings) mouseWidth = std::max(mouseWidth, std::strlen(gesture.name));
  for (const MouseBinding& gesture : kMouseBindings) appendRow(text, gesture.name, gesture.does, mouseWidth + 1);
  text += "A robot's eye looks along its -z, away from the sky camera: the first view from a robot\n"
          "shows sky and ground only (turn it with a left drag to see the other robot).\n";
  return text;
}
