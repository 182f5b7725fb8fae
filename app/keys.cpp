// The key table's look-ups and the help text made from the key and mouse tables of app/keys.h.
#include "app/keys.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <string>

namespace {

bool sameIgnoringCase(const std::string& a, const char* b) {
  if (!b || a.size() != std::strlen(b)) return false;
  return std::equal(a.begin(), a.end(), b, [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
  });
}

const KeyBinding* bindingOf(unsigned char code) {
  for (const KeyBinding& key : kKeyBindings)
    if (key.code == code) return &key;
  return nullptr;
}

constexpr char kCtrlPrefix[] = "Ctrl-";  // Ctrl-A .. Ctrl-Z: the codes 1..26
constexpr size_t kCtrlPrefixLength = sizeof kCtrlPrefix - 1;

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

KeyCommand keyCommand(unsigned char code) {
  const KeyBinding* key = bindingOf(code);
  return key ? key->command : KeyCommand::None;
}

std::optional<unsigned char> keyNamed(const std::string& name) {
  if (name.size() == 1 && name[0] > ' ' && name[0] < 127) return static_cast<unsigned char>(name[0]);
  for (const KeyBinding& key : kKeyBindings)
    if (sameIgnoringCase(name, key.name) || sameIgnoringCase(name, key.alias)) return key.code;
  const unsigned char letter = name.size() == kCtrlPrefixLength + 1 ? static_cast<unsigned char>(name.back()) : 0;
  if (std::isalpha(letter) && sameIgnoringCase(name.substr(0, kCtrlPrefixLength), kCtrlPrefix))
    return static_cast<unsigned char>(std::tolower(letter) - 'a' + 1);
  return std::nullopt;
}

std::string keyName(unsigned char code) {
  if (const KeyBinding* key = bindingOf(code)) return key->name;
  if (code >= 1 && code <= 26) return kCtrlPrefix + std::string(1, static_cast<char>('A' + code - 1));
  return std::string(1, static_cast<char>(code));
}

std::string keyNamesText() {
  std::string names;
  for (const KeyBinding& key : kKeyBindings) {
    if (key.name[1] == '\0' || std::strncmp(key.name, kCtrlPrefix, kCtrlPrefixLength) == 0) continue;  // 'h', Ctrl-Z
    names += std::string(names.empty() ? "" : ", ") + key.name;
  }
  return "one printable character or a key name (" + names + ", " + kCtrlPrefix + "A .. " + kCtrlPrefix + "Z)";
}

std::string bindingsHelpText() {
  std::string text = "Keys:\n";
  size_t keyWidth = 0;
  for (const KeyBinding& key : kKeyBindings)
    if (key.does) keyWidth = std::max(keyWidth, std::strlen(key.name));
  for (const KeyBinding& key : kKeyBindings)
    if (key.does) appendRow(text, key.name, key.does, keyWidth + 1);
  text += "Mouse (moves the picked part, or the eye when nothing is picked):\n";
  size_t mouseWidth = 0;
  for (const MouseBinding& gesture : kMouseBindings) mouseWidth = std::max(mouseWidth, std::strlen(gesture.name));
  for (const MouseBinding& gesture : kMouseBindings) appendRow(text, gesture.name, gesture.does, mouseWidth + 1);
  text +=
      "A robot's eye looks along its -z, away from the sky camera: the first view from a robot\n"
      "shows sky and ground only (turn it with a left drag to see the other robot).\n";
  return text;
}
