// The key table (app/keys.h) is the one list of keys: the help prints every bound key and mouse gesture
// in it, App::keyboard answers exactly its bound keys, event scripts read every key by the table's
// name and keyName writes it back, and README.md and docs/course.md list exactly its bound keys
// (README.md its mouse gestures too), read from their Markdown tables.
#include <gtest/gtest.h>

#include <cctype>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/app.h"
#include "app/files/fileio.h"
#include "app/keys.h"
#include "session/replay/script.h"

namespace {

// The cells of one Markdown table row ("| a | b |"), trimmed; "\|" is a pipe inside a cell.
std::vector<std::string> cells(std::string row) {
  for (size_t at = row.find("\\|"); at != std::string::npos; at = row.find("\\|", at + 1)) row.replace(at, 2, "\x01");
  std::vector<std::string> result;
  std::istringstream in(row.substr(row.find('|') + 1));
  std::string cell;
  while (std::getline(in, cell, '|')) {
    const size_t first = cell.find_first_not_of(' '), last = cell.find_last_not_of(' ');
    result.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  if (!result.empty() && result.back().empty()) result.pop_back();  // after the closing '|'
  return result;
}

// The first column of every table in `markdown` whose header's first cell is `header`, in order.
std::vector<std::string> firstColumn(const std::string& markdown, const std::string& header) {
  std::vector<std::string> column;
  std::istringstream in(markdown);
  std::string line;
  auto isRow = [&line] { return line.rfind('|', 0) == 0; };
  while (std::getline(in, line)) {
    if (!isRow()) continue;
    const std::vector<std::string> head = cells(line);
    const bool wanted = !head.empty() && head[0] == header;
    std::getline(in, line);  // |---|---|
    while (std::getline(in, line) && isRow())
      if (wanted) column.push_back(cells(line).at(0));
  }
  return column;
}

std::string doc(const std::string& relative) { return readWholeFile(std::string(ASST4_SOURCE_DIR) + "/" + relative); }

// The keys the app binds, as the help and the docs name them.
std::vector<std::string> tableKeys() {
  std::vector<std::string> names;
  for (const KeyBinding& key : kKeyBindings)
    if (key.does) names.push_back(key.name);
  return names;
}

unsigned char scriptKey(const std::string& line) {
  const std::vector<ScriptEvent> events = parseScript(line + "\n", "keys.txt");
  EXPECT_EQ(events.size(), 1u) << line;
  return events.empty() ? 0 : events[0].key;
}

std::vector<std::string> tableGestures() {
  std::vector<std::string> names;
  for (const MouseBinding& gesture : kMouseBindings) names.push_back(gesture.name);
  return names;
}

}  // namespace

TEST(KeyTable, EveryKeyHasOneCodeOneNameAndABoundKeyOneCommand) {
  std::set<unsigned char> codes;
  std::set<std::string> names;
  std::set<KeyCommand> commands;
  for (const KeyBinding& key : kKeyBindings) {
    EXPECT_TRUE(codes.insert(key.code).second) << "code " << int(key.code) << " twice";
    EXPECT_TRUE(names.insert(key.name).second) << key.name << " twice";
    if (key.alias) {
      EXPECT_TRUE(names.insert(key.alias).second) << key.alias << " twice";
    }
    EXPECT_EQ(key.does != nullptr, key.command != KeyCommand::None) << key.name << ": a help line exactly when bound";
    if (key.command != KeyCommand::None) {
      EXPECT_TRUE(commands.insert(key.command).second) << key.name << ": its command is another key's too";
      EXPECT_EQ(keyCommand(key.code), key.command) << key.name;
      EXPECT_EQ(keyFor(key.command), key.code) << key.name;
    }
  }
}

// A script names every key of the table as the table does (any case, or its alias), and keyName
// writes each of them back as the table's name.
TEST(KeyTable, ScriptsReadEveryKeyByItsTableName) {
  for (const KeyBinding& key : kKeyBindings) {
    std::string upper = key.name;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    EXPECT_EQ(scriptKey(std::string("key ") + key.name), key.code) << key.name;
    if (upper.size() > 1) {
      EXPECT_EQ(scriptKey("keydown " + upper), key.code) << upper;
    }
    if (key.alias) {
      EXPECT_EQ(scriptKey(std::string("keyup ") + key.alias), key.code) << key.alias;
    }
    EXPECT_EQ(keyName(key.code), key.name);
  }
}

// Every code a script can press, named by keyName, reads back as itself; the names of the others
// (NUL, 28..31, 128..255) read back as no key.
TEST(KeyTable, KeyNamesRoundTripThroughTheParser) {
  int named = 0;
  for (int code = 0; code < 256; ++code) {
    const auto key = static_cast<unsigned char>(code);
    const std::optional<unsigned char> back = keyNamed(keyName(key));
    const bool pressable = (code >= 1 && code <= 27) || (code >= 32 && code <= 127);
    EXPECT_EQ(back.has_value(), pressable) << "code " << code << " named '" << keyName(key) << "'";
    if (!back) continue;
    ++named;
    EXPECT_EQ(*back, key) << "code " << code << " named '" << keyName(key) << "'";
    EXPECT_EQ(scriptKey("key " + keyName(key)), key) << keyName(key);
  }
  EXPECT_EQ(named, 27 + 96);
  EXPECT_EQ(keyName('#'), "hash");  // a script cannot write '#' itself: it starts a comment
}

// The parser's message lists the table's names.
TEST(KeyTable, TheScriptsMessageForABadKeyListsTheTablesNames) {
  std::string message;
  try {
    parseScript("key nokey\n", "keys.txt");
  } catch (const ScriptError& e) {
    message = e.what();
  }
  for (const KeyBinding& key : kKeyBindings) {
    const std::string name = key.name;
    if (name.size() > 1 && name.rfind("Ctrl-", 0) != 0) {
      EXPECT_NE(message.find(name + ","), std::string::npos) << name << " in " << message;
    }
  }
  EXPECT_NE(message.find("Ctrl-A .. Ctrl-Z"), std::string::npos) << message;
}

TEST(KeyTable, TheParserReadsTheFirstColumnOfTheNamedTableOnly) {
  const std::string markdown =
      "text\n\n| option | does |\n|---|---|\n| `--a\\|b` | x |\n\n| key | does |\n"
      "|---|---|\n| Esc | quit |\n| space (held) | y |\nafter\n| key | more |\n|---|---|\n| h | z |\n";
  EXPECT_EQ(firstColumn(markdown, "key"), (std::vector<std::string>{"Esc", "space (held)", "h"}));
  EXPECT_EQ(firstColumn(markdown, "mouse"), std::vector<std::string>{});
}

TEST(KeyTable, HelpPrintsEveryKeyAndGestureWithWhatItDoes) {
  const std::string help = App::helpText();
  for (const KeyBinding& key : kKeyBindings) {
    if (!key.does) {
      EXPECT_EQ(help.find("\n  " + std::string(key.name) + " "), std::string::npos) << key.name << ": not bound";
      continue;
    }
    EXPECT_NE(help.find("\n  " + std::string(key.name) + " "), std::string::npos) << key.name << " in\n" << help;
    const std::string does = key.does;
    EXPECT_NE(help.find(does.substr(0, does.find(' ', 20))), std::string::npos) << key.does;
  }
  for (const MouseBinding& gesture : kMouseBindings)
    EXPECT_NE(help.find("\n  " + std::string(gesture.name) + " "), std::string::npos) << gesture.name;
  std::istringstream lines(help);
  for (std::string line; std::getline(lines, line);) EXPECT_LE(line.size(), 100u) << line;
}

TEST(KeyTable, TheReadmeListsExactlyTheTablesKeysAndGestures) {
  const std::string readme = doc("README.md");
  EXPECT_EQ(firstColumn(readme, "key"), tableKeys());
  EXPECT_EQ(firstColumn(readme, "mouse"), tableGestures());
}

TEST(KeyTable, TheCourseConventionsListExactlyTheTablesKeys) {
  const std::vector<std::string> listed = firstColumn(doc("docs/course.md"), "key");
  const std::vector<std::string> keys = tableKeys();
  EXPECT_EQ(std::set<std::string>(listed.begin(), listed.end()), std::set<std::string>(keys.begin(), keys.end()));
  EXPECT_EQ(listed.size(), keys.size()) << "a key listed twice";
}

// Each bound key of the table does something a user sees (a line printed, or an action for the
// window); every other key does nothing. Without a GL context: s (a screenshot) needs one, and space
// only changes what the left button does.
TEST(KeyTable, TheAppAnswersExactlyTheTablesKeys) {
  std::set<unsigned char> inTable;
  for (const KeyBinding& key : kKeyBindings)
    if (key.command != KeyCommand::None) inTable.insert(key.code);
  for (int code = 0; code < 256; ++code) {
    const auto key = static_cast<unsigned char>(code);
    if (keyCommand(key) == KeyCommand::Screenshot || keyCommand(key) == KeyCommand::MiddleButton) continue;
    std::ostringstream out;
    App app(AppOptions(), out);
    const KeyAction action = app.keyboard(key);
    const bool answered = action != KeyAction::None || !out.str().empty();
    EXPECT_EQ(answered, inTable.count(key) == 1) << "key code " << code << " printed '" << out.str() << "'";
  }
}
