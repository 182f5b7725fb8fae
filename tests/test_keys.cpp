// The key table (keys.h) is the one list of bindings: the help prints every key and mouse gesture
// in it, App::keyboard answers exactly its keys, and README.md and docs/course.md list exactly its
// keys (README.md its mouse gestures too), read from their Markdown tables.
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app.h"
#include "files/image.h"
#include "keys.h"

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

std::vector<std::string> tableKeys() {
  std::vector<std::string> names;
  for (const KeyBinding& key : kKeyBindings) names.push_back(key.name);
  return names;
}

std::vector<std::string> tableGestures() {
  std::vector<std::string> names;
  for (const MouseBinding& gesture : kMouseBindings) names.push_back(gesture.name);
  return names;
}

}  // namespace

TEST(KeyTable, EveryKeyHasOneCodeAndOneName) {
  std::set<unsigned char> codes;
  std::set<std::string> names;
  for (const KeyBinding& key : kKeyBindings) {
    EXPECT_TRUE(codes.insert(key.code).second) << "code " << int(key.code) << " twice";
    EXPECT_TRUE(names.insert(key.name).second) << key.name << " twice";
  }
}

TEST(KeyTable, TheParserReadsTheFirstColumnOfTheNamedTableOnly) {
  const std::string markdown = "text\n\n| option | does |\n|---|---|\n| `--a\\|b` | x |\n\n| key | does |\n"
                               "|---|---|\n| Esc | quit |\n| space (held) | y |\nafter\n| key | more |\n|---|---|\n| h | z |\n";
  EXPECT_EQ(firstColumn(markdown, "key"), (std::vector<std::string>{"Esc", "space (held)", "h"}));
  EXPECT_EQ(firstColumn(markdown, "mouse"), std::vector<std::string>{});
}

TEST(KeyTable, HelpPrintsEveryKeyAndGestureWithWhatItDoes) {
  const std::string help = App::helpText();
  for (const KeyBinding& key : kKeyBindings) {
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

// Each key of the table does something a user sees (a line printed, or an action for the window);
// every other key does nothing. Without a GL context: s (a screenshot) needs one, and space only
// changes what the left button does.
TEST(KeyTable, TheAppAnswersExactlyTheTablesKeys) {
  std::set<unsigned char> inTable;
  for (const KeyBinding& key : kKeyBindings) inTable.insert(key.code);
  for (int code = 0; code < 256; ++code) {
    const auto key = static_cast<unsigned char>(code);
    if (key == 's' || key == ' ') continue;
    std::ostringstream out;
    App app(AppOptions(), out);
    const KeyAction action = app.keyboard(key);
    const bool answered = action != KeyAction::None || !out.str().empty();
    EXPECT_EQ(answered, inTable.count(key) == 1) << "key code " << code << " printed '" << out.str() << "'";
  }
}
