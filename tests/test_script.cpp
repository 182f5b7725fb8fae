// Tests of the event-script parser (script.h): every event kind, the defaults, comments and blank
// lines, and each malformed form with the exact "FILE:LINE: expected ..." message. No GL needed.
#include "session/replay/script.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

// The message parseScript throws for text, or "" if it does not throw.
std::string errorOf(const std::string& text, const std::string& file = "s.txt") {
  try {
    parseScript(text, file);
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "";
}

ScriptEvent only(const std::string& line) {
  const std::vector<ScriptEvent> events = parseScript(line, "s.txt");
  EXPECT_EQ(events.size(), 1u) << line;
  return events.empty() ? ScriptEvent() : events[0];
}

}  // namespace

// ---------------------------------------------------------------- every event kind

TEST(ScriptParse, KeyIsOnePrintableCharacter) {
  const ScriptEvent e = only("key p");
  EXPECT_EQ(e.type, ScriptEventType::Key);
  EXPECT_EQ(e.key, 'p');
  EXPECT_EQ(only("key P").key, 'P');  // single characters are taken literally, case and all
  EXPECT_EQ(only("key ~").key, '~');
  EXPECT_EQ(only("key 7").key, '7');
}

TEST(ScriptParse, KeyNames) {
  EXPECT_EQ(only("key Esc").key, 27);
  EXPECT_EQ(only("key esc").key, 27);
  EXPECT_EQ(only("key ESCAPE").key, 27);
  EXPECT_EQ(only("key space").key, ' ');
  EXPECT_EQ(only("key tab").key, '\t');
  EXPECT_EQ(only("key enter").key, '\r');  // what GLUT reports for Return
  EXPECT_EQ(only("key return").key, '\r');
  EXPECT_EQ(only("key backspace").key, 8);
  EXPECT_EQ(only("key delete").key, 127);
  EXPECT_EQ(only("key hash").key, '#');
}

// GLUT reports Ctrl+letter as its ASCII control code: Ctrl-A = 1 ... Ctrl-Z = 26.
TEST(ScriptParse, CtrlLettersAreTheirControlCodes) {
  EXPECT_EQ(only("key ctrl-z").key, 26);  // undo
  EXPECT_EQ(only("key ctrl-y").key, 25);  // redo
  EXPECT_EQ(only("key Ctrl-S").key, 19);
  EXPECT_EQ(only("keydown CTRL-O").key, 15);
  EXPECT_EQ(only("key ctrl-a").key, 1);
  for (const char* bad : {"key ctrl-", "key ctrl-1", "key ctrl-zz", "key ctrl+z", "key ^z"})
    EXPECT_EQ(errorOf(bad).rfind("s.txt:1: expected K to be", 0), 0u) << bad;
}

TEST(ScriptParse, AUtf8ByteOrderMarkAtTheStartIsSkipped) {
  const std::vector<ScriptEvent> events = parseScript("\xEF\xBB\xBFkey p\nclick left 1 2\n", "s.txt");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].type, ScriptEventType::Key);
  EXPECT_EQ(events[0].key, 'p');
  EXPECT_EQ(events[0].line, 1);
  EXPECT_EQ(only("\xEF\xBB\xBF# a comment first\nkey v").key, 'v');
  // Only at the very start: anywhere else the three bytes are junk, and the message shows them.
  EXPECT_EQ(errorOf("key p\n\xEF\xBB\xBFkey v\n").rfind("s.txt:2: expected an event", 0), 0u);
}

TEST(ScriptParse, KeyDownAndKeyUp) {
  const std::vector<ScriptEvent> events = parseScript("keydown space\nkeyup space\n", "s.txt");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].type, ScriptEventType::KeyDown);
  EXPECT_EQ(events[0].key, ' ');
  EXPECT_EQ(events[1].type, ScriptEventType::KeyUp);
  EXPECT_EQ(events[1].key, ' ');
}

TEST(ScriptParse, ClickWithEachButton) {
  const ScriptEvent e = only("click left 250 300");
  EXPECT_EQ(e.type, ScriptEventType::Click);
  EXPECT_EQ(e.button, ScriptButton::Left);
  EXPECT_EQ(e.x, 250);
  EXPECT_EQ(e.y, 300);
  EXPECT_EQ(only("click middle 1 2").button, ScriptButton::Middle);
  EXPECT_EQ(only("click right 1 2").button, ScriptButton::Right);
}

TEST(ScriptParse, ClickPartNamesAButtonAndANode) {
  const ScriptEvent e = only("click-part right robot2/left-knee");
  EXPECT_EQ(e.type, ScriptEventType::ClickPart);
  EXPECT_EQ(e.button, ScriptButton::Right);
  EXPECT_EQ(e.name, "robot2/left-knee");
  EXPECT_THROW(only("click-part left"), ScriptError);
  EXPECT_THROW(only("click-part up robot1"), ScriptError);
  EXPECT_THROW(only("click-part left robot1 robot2"), ScriptError);
}

TEST(ScriptParse, DragDefaultsToEightSteps) {
  const ScriptEvent e = only("drag left 250 300 320 280");
  EXPECT_EQ(e.type, ScriptEventType::Drag);
  EXPECT_EQ(e.button, ScriptButton::Left);
  EXPECT_EQ(e.x, 250);
  EXPECT_EQ(e.y, 300);
  EXPECT_EQ(e.x1, 320);
  EXPECT_EQ(e.y1, 280);
  EXPECT_EQ(e.steps, 8);
}

TEST(ScriptParse, DragWithSteps) {
  EXPECT_EQ(only("drag right 0 0 10 10 3").steps, 3);
  EXPECT_EQ(only("drag right 0 0 10 10 1").steps, 1);
  EXPECT_EQ(only("drag right 0 0 10 10 10000").steps, 10000);
}

TEST(ScriptParse, DownMoveUp) {
  const std::vector<ScriptEvent> events = parseScript("down right 100 100\nmove 120 90\nup right 120 90\n", "s.txt");
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].type, ScriptEventType::Down);
  EXPECT_EQ(events[0].button, ScriptButton::Right);
  EXPECT_EQ(events[0].x, 100);
  EXPECT_EQ(events[0].y, 100);
  EXPECT_EQ(events[1].type, ScriptEventType::Move);
  EXPECT_EQ(events[1].x, 120);
  EXPECT_EQ(events[1].y, 90);
  EXPECT_EQ(events[2].type, ScriptEventType::Up);
  EXPECT_EQ(events[2].button, ScriptButton::Right);
  EXPECT_EQ(events[2].x, 120);
  EXPECT_EQ(events[2].y, 90);
}

TEST(ScriptParse, ResizeIncludingMinimised) {
  const ScriptEvent e = only("resize 640 480");
  EXPECT_EQ(e.type, ScriptEventType::Resize);
  EXPECT_EQ(e.width, 640);
  EXPECT_EQ(e.height, 480);
  EXPECT_EQ(only("resize 0 0").width, 0);  // a minimised window
  EXPECT_EQ(only("resize 16384 1").width, 16384);
}

TEST(ScriptParse, ScreenshotAndStateTakeAPath) {
  const std::vector<ScriptEvent> events = parseScript("screenshot out/frame1.png\nstate out/state1.json\n", "s.txt");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].type, ScriptEventType::Screenshot);
  EXPECT_EQ(events[0].path, "out/frame1.png");
  EXPECT_EQ(events[1].type, ScriptEventType::State);
  EXPECT_EQ(events[1].path, "out/state1.json");
}

TEST(ScriptErrors, AScreenshotNameMustEndInPng) {
  EXPECT_EQ(only("screenshot shot.PNG").path, "shot.PNG");
  EXPECT_EQ(errorOf("screenshot out/x.jpg"),
            "s.txt:1: expected FILE to end in .png, got 'out/x.jpg' in 'screenshot out/x.jpg'");
  for (const char* bad : {"screenshot png", "screenshot .png", "screenshot x.png.txt", "screenshot x"})
    EXPECT_EQ(errorOf(bad).rfind("s.txt:1: expected FILE to end in .png", 0), 0u) << bad;
}

TEST(ScriptParse, CoordinatesMayBeNegativeOrOutsideTheWindowWithinLimits) {
  const ScriptEvent e = only("move -100000 100000");
  EXPECT_EQ(e.x, -100000);
  EXPECT_EQ(e.y, 100000);
  EXPECT_EQ(only("move -0 007").y, 7);
}

// ---------------------------------------------------------------- layout

TEST(ScriptParse, EmptyScriptIsValid) {
  EXPECT_TRUE(parseScript("", "s.txt").empty());
  EXPECT_TRUE(parseScript("\n\n   \n\t\n", "s.txt").empty());
  EXPECT_TRUE(parseScript("# only a comment\n   # another\n", "s.txt").empty());
}

TEST(ScriptParse, CommentsBlankLinesAndLineNumbers) {
  const std::string text =
      "# a script\n"
      "\n"
      "key p          # picking mode\n"
      "   click\tleft  10   20   \n"
      "move 1 2#no space before the comment\n";
  const std::vector<ScriptEvent> events = parseScript(text, "dir/s.txt");
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].line, 3);
  EXPECT_EQ(events[1].line, 4);
  EXPECT_EQ(events[2].line, 5);
  EXPECT_EQ(events[1].x, 10);
  EXPECT_EQ(events[1].y, 20);
  EXPECT_EQ(events[2].y, 2);
  EXPECT_EQ(events[1].file, "dir/s.txt");
  EXPECT_EQ(events[1].where(), "dir/s.txt:4");
}

TEST(ScriptParse, WindowsLineEndingsAndNoFinalNewline) {
  const std::vector<ScriptEvent> events = parseScript("key p\r\nclick left 1 2\r\nresize 3 4", "s.txt");
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[1].y, 2);
  EXPECT_EQ(events[2].height, 4);
}

// ---------------------------------------------------------------- malformed lines, exact messages

TEST(ScriptErrors, MissingNumbersNameTheForm) {
  EXPECT_EQ(errorOf("key p\n\ndrag left 1 2\n"),
            "s.txt:3: expected 'drag BUTTON X0 Y0 X1 Y1 [STEPS]', got 'drag left 1 2'");
  EXPECT_EQ(errorOf("click left 10"), "s.txt:1: expected 'click BUTTON X Y', got 'click left 10'");
  EXPECT_EQ(errorOf("move 5"), "s.txt:1: expected 'move X Y', got 'move 5'");
  EXPECT_EQ(errorOf("resize 640"), "s.txt:1: expected 'resize W H', got 'resize 640'");
  EXPECT_EQ(errorOf("down left"), "s.txt:1: expected 'down BUTTON X Y', got 'down left'");
  EXPECT_EQ(errorOf("up"), "s.txt:1: expected 'up BUTTON X Y', got 'up'");
  EXPECT_EQ(errorOf("key"), "s.txt:1: expected 'key K', got 'key'");
  EXPECT_EQ(errorOf("keydown"), "s.txt:1: expected 'keydown K', got 'keydown'");
  EXPECT_EQ(errorOf("keyup"), "s.txt:1: expected 'keyup K', got 'keyup'");
  EXPECT_EQ(errorOf("screenshot"), "s.txt:1: expected 'screenshot FILE', got 'screenshot'");
  EXPECT_EQ(errorOf("state # the file went missing"), "s.txt:1: expected 'state FILE', got 'state'");
}

TEST(ScriptErrors, ExtraWordsAreTrailingJunk) {
  EXPECT_EQ(errorOf("key p q"), "s.txt:1: expected 'key K', got 'key p q'");
  EXPECT_EQ(errorOf("click left 1 2 3"), "s.txt:1: expected 'click BUTTON X Y', got 'click left 1 2 3'");
  EXPECT_EQ(errorOf("drag left 1 2 3 4 5 6"),
            "s.txt:1: expected 'drag BUTTON X0 Y0 X1 Y1 [STEPS]', got 'drag left 1 2 3 4 5 6'");
  EXPECT_EQ(errorOf("screenshot a b.png"), "s.txt:1: expected 'screenshot FILE', got 'screenshot a b.png'");
}

TEST(ScriptErrors, UnknownEvent) {
  EXPECT_EQ(errorOf("key p\njump 1 2\n", "x.txt"),
            "x.txt:2: expected an event (key, keydown, keyup, click, click-part, drag, down, move, up, resize, "
            "screenshot, state, expect, set-eye, set-mode, turn, shift), got 'jump 1 2'");
  EXPECT_NE(errorOf("Key p").find("s.txt:1: expected an event"), std::string::npos);  // names are lower case
  EXPECT_NE(errorOf("250 300").find("s.txt:1: expected an event"), std::string::npos);
}

TEST(ScriptErrors, NonNumbers) {
  EXPECT_EQ(errorOf("move 10 abc"),
            "s.txt:1: expected Y to be an integer in -100000..100000, got 'abc' in 'move 10 abc'");
  for (const char* bad : {"1.5", "+5", "0x10", "1e3", "--1", "-", "½"}) {
    const std::string message = errorOf(std::string("click left ") + bad + " 2");
    EXPECT_EQ(message.rfind("s.txt:1: expected X to be an integer in -100000..100000, got '", 0), 0u)
        << bad << ": " << message;
  }
}

TEST(ScriptErrors, TrailingJunkOnANumber) {
  EXPECT_EQ(errorOf("drag left 1 2 3 4x"),
            "s.txt:1: expected Y1 to be an integer in -100000..100000, got '4x' in 'drag left 1 2 3 4x'");
  EXPECT_EQ(errorOf("resize 640x 480"),
            "s.txt:1: expected W to be an integer in 0..16384, got '640x' in 'resize 640x 480'");
}

TEST(ScriptErrors, NegativeOrTooLargeSize) {
  EXPECT_EQ(errorOf("resize -640 480"),
            "s.txt:1: expected W to be an integer in 0..16384, got '-640' in 'resize -640 480'");
  EXPECT_EQ(errorOf("resize 640 -1"), "s.txt:1: expected H to be an integer in 0..16384, got '-1' in 'resize 640 -1'");
  EXPECT_EQ(errorOf("resize 16385 10"),
            "s.txt:1: expected W to be an integer in 0..16384, got '16385' in 'resize 16385 10'");
}

TEST(ScriptErrors, HugeCoordinates) {
  EXPECT_EQ(errorOf("click left 100001 5"),
            "s.txt:1: expected X to be an integer in -100000..100000, got '100001' in 'click left 100001 5'");
  EXPECT_EQ(errorOf("move 1 -100001"),
            "s.txt:1: expected Y to be an integer in -100000..100000, got '-100001' in 'move 1 -100001'");
  // Beyond int: still the same message, never a wrapped-around value.
  EXPECT_EQ(errorOf("drag left 0 0 99999999999999999999 0"),
            "s.txt:1: expected X1 to be an integer in -100000..100000, got '99999999999999999999' in 'drag left 0 0 "
            "99999999999999999999 0'");
  EXPECT_EQ(errorOf("move 4294967296 0").rfind("s.txt:1: expected X to be an integer", 0), 0u);
}

TEST(ScriptErrors, DragSteps) {
  EXPECT_EQ(errorOf("drag left 0 0 10 10 0"),
            "s.txt:1: expected STEPS to be an integer in 1..10000, got '0' in 'drag left 0 0 10 10 0'");
  EXPECT_EQ(errorOf("drag left 0 0 10 10 10001").rfind("s.txt:1: expected STEPS to be an integer in 1..10000", 0), 0u);
  EXPECT_EQ(errorOf("drag left 0 0 10 10 -3").rfind("s.txt:1: expected STEPS", 0), 0u);
}

TEST(ScriptErrors, BadButton) {
  EXPECT_EQ(errorOf("click lft 1 2"),
            "s.txt:1: expected BUTTON to be left, middle or right, got 'lft' in 'click lft 1 2'");
  EXPECT_EQ(errorOf("drag Left 1 2 3 4").rfind("s.txt:1: expected BUTTON to be left, middle or right, got 'Left'", 0),
            0u);
  EXPECT_EQ(errorOf("down 1 2 3").rfind("s.txt:1: expected BUTTON", 0), 0u);
}

TEST(ScriptErrors, BadKey) {
  EXPECT_EQ(errorOf("key ctrl"),
            "s.txt:1: expected K to be one printable character or a key name (Esc, space, tab, enter, backspace, "
            "delete, hash, Ctrl-A .. Ctrl-Z), got 'ctrl' in 'key ctrl'");
  EXPECT_EQ(errorOf("keydown pp").rfind("s.txt:1: expected K to be", 0), 0u);
  EXPECT_EQ(errorOf("keyup \x01").rfind("s.txt:1: expected K to be", 0), 0u);  // not printable
}

TEST(ScriptErrors, TheFirstBadLineIsReported) {
  EXPECT_EQ(errorOf("key p\n# fine\nclick left 1\nmove x y\n").rfind("s.txt:3: ", 0), 0u);
}

TEST(ScriptKeyName, NamesReadBack) {
  for (unsigned char key :
       {static_cast<unsigned char>(27), static_cast<unsigned char>(' '), static_cast<unsigned char>('\t'),
        static_cast<unsigned char>('\r'), static_cast<unsigned char>(8), static_cast<unsigned char>(127),
        static_cast<unsigned char>('#'), static_cast<unsigned char>('p')}) {
    EXPECT_EQ(only("key " + keyName(key)).key, key) << keyName(key);
  }
  for (unsigned char key = 1; key <= 26; ++key) EXPECT_EQ(only("key " + keyName(key)).key, key) << keyName(key);
  EXPECT_EQ(keyName(27), "Esc");
  EXPECT_EQ(keyName('s'), "s");
  EXPECT_EQ(keyName(26), "Ctrl-Z");
  EXPECT_EQ(keyName(1), "Ctrl-A");     // unbound: named by the rule
  EXPECT_EQ(keyName(8), "backspace");  // Ctrl-H is the same code: the key's own name wins
}

// ---------------------------------------------------------------- set-up events

TEST(ScriptSetUp, SetEyeNamesTheEye) {
  const ScriptEvent e = only("set-eye robot2  # not v: the student's cycleEye is not run");
  EXPECT_EQ(e.type, ScriptEventType::SetEye);
  EXPECT_EQ(e.name, "robot2");
}

TEST(ScriptSetUp, SetModeIsWorldSkyOrSkySky) {
  EXPECT_EQ(only("set-mode sky-sky").type, ScriptEventType::SetMode);
  EXPECT_FALSE(only("set-mode sky-sky").worldSky);
  EXPECT_TRUE(only("set-mode world-sky").worldSky);
}

TEST(ScriptSetUp, TurnNamesANodeAnAxisAndDegrees) {
  const ScriptEvent e = only("turn robot1/right-shoulder z 60");
  EXPECT_EQ(e.type, ScriptEventType::Turn);
  EXPECT_EQ(e.name, "robot1/right-shoulder");
  EXPECT_EQ(e.axis, 2);
  EXPECT_EQ(e.degrees, 60);
  EXPECT_EQ(only("turn robot2 x -12.5").axis, 0);
  EXPECT_EQ(only("turn robot2 x -12.5").degrees, -12.5);
  EXPECT_EQ(only("turn sky y 360").axis, 1);
  EXPECT_EQ(only("turn sky y -360").degrees, -360);
}

TEST(ScriptSetUp, ShiftNamesANodeAndAnOffset) {
  const ScriptEvent e = only("shift sky 1 -2.5 1e-3");
  EXPECT_EQ(e.type, ScriptEventType::Shift);
  EXPECT_EQ(e.name, "sky");
  EXPECT_EQ(e.shift[0], 1);
  EXPECT_EQ(e.shift[1], -2.5);
  EXPECT_EQ(e.shift[2], 0.001);
  EXPECT_EQ(only("shift robot1 -1000 0 1000").shift[2], 1000);
}

TEST(ScriptSetUpErrors, MissingOrExtraWordsNameTheForm) {
  EXPECT_EQ(errorOf("set-eye"), "s.txt:1: expected 'set-eye NAME', got 'set-eye'");
  EXPECT_EQ(errorOf("set-eye robot1 robot2"), "s.txt:1: expected 'set-eye NAME', got 'set-eye robot1 robot2'");
  EXPECT_EQ(errorOf("set-mode"), "s.txt:1: expected 'set-mode world-sky|sky-sky', got 'set-mode'");
  EXPECT_EQ(errorOf("turn robot1 z"), "s.txt:1: expected 'turn NODE x|y|z DEGREES', got 'turn robot1 z'");
  EXPECT_EQ(errorOf("turn robot1 z 60 1"), "s.txt:1: expected 'turn NODE x|y|z DEGREES', got 'turn robot1 z 60 1'");
  EXPECT_EQ(errorOf("shift sky 1 2"), "s.txt:1: expected 'shift NODE X Y Z', got 'shift sky 1 2'");
  EXPECT_EQ(errorOf("key p\nshift sky 1 2 3 4\n"), "s.txt:2: expected 'shift NODE X Y Z', got 'shift sky 1 2 3 4'");
}

TEST(ScriptSetUpErrors, ModeAxisAndNumbers) {
  EXPECT_EQ(errorOf("set-mode orbit"),
            "s.txt:1: expected the mode to be world-sky or sky-sky, got 'orbit' in 'set-mode orbit'");
  EXPECT_EQ(errorOf("turn robot1 w 60"), "s.txt:1: expected AXIS to be x, y or z, got 'w' in 'turn robot1 w 60'");
  EXPECT_EQ(errorOf("turn robot1 X 60").rfind("s.txt:1: expected AXIS to be x, y or z, got 'X'", 0), 0u);  // lower case
  EXPECT_EQ(errorOf("turn robot1 x 361"),
            "s.txt:1: expected DEGREES to be a number in -360..360, got '361' in 'turn robot1 x 361'");
  EXPECT_EQ(errorOf("shift sky 0 1001 0"),
            "s.txt:1: expected Y to be a number in -1000..1000, got '1001' in 'shift sky 0 1001 0'");
  for (const char* bad : {"nan", "inf", "+1", "1,5", "1e999", "60deg", "0x10"}) {
    EXPECT_EQ(errorOf(std::string("turn robot1 y ") + bad).rfind("s.txt:1: expected DEGREES to be a number", 0), 0u)
        << bad;
    EXPECT_EQ(errorOf(std::string("shift robot1 0 0 ") + bad).rfind("s.txt:1: expected Z to be a number", 0), 0u)
        << bad;
  }
}

// ---------------------------------------------------------------- expectations

TEST(ScriptExpect, PickedNameOrNone) {
  const ScriptEvent part = only("expect picked robot1/left-elbow");
  EXPECT_EQ(part.type, ScriptEventType::Expect);
  EXPECT_EQ(part.expect, ExpectKind::Picked);
  EXPECT_EQ(part.name, "robot1/left-elbow");
  const ScriptEvent none = only("  expect picked none   # nothing");
  EXPECT_EQ(none.expect, ExpectKind::Picked);
  EXPECT_EQ(none.name, "");
  EXPECT_EQ(expectationText(none), "expect picked none");
}

TEST(ScriptExpect, EyeAndMode) {
  EXPECT_EQ(only("expect eye robot2").expect, ExpectKind::Eye);
  EXPECT_EQ(only("expect eye robot2").name, "robot2");
  EXPECT_EQ(only("expect mode world-sky").expect, ExpectKind::Mode);
  EXPECT_TRUE(only("expect mode world-sky").worldSky);
  EXPECT_FALSE(only("expect mode sky-sky").worldSky);
}

TEST(ScriptExpect, StateWithAndWithoutTolerances) {
  const ScriptEvent plain = only("expect state ref.json");
  EXPECT_EQ(plain.expect, ExpectKind::State);
  EXPECT_EQ(plain.path, "ref.json");
  EXPECT_FALSE(plain.translationTolerance);
  EXPECT_FALSE(plain.angleTolerance);
  const ScriptEvent one = only("expect state ref.json 0.001");
  EXPECT_EQ(one.translationTolerance, 0.001);
  EXPECT_FALSE(one.angleTolerance);
  const ScriptEvent both = only("expect state out/ref.json 1e-6 2.5");
  EXPECT_EQ(both.translationTolerance, 1e-6);
  EXPECT_EQ(both.angleTolerance, 2.5);
  EXPECT_EQ(expectationText(both), "expect state out/ref.json 1e-06 2.5");
  EXPECT_EQ(only("expect state a.json 0 180").angleTolerance, 180);
}

TEST(ScriptExpect, ImageWithAndWithoutAFraction) {
  const ScriptEvent plain = only("expect image ref.png");
  EXPECT_EQ(plain.expect, ExpectKind::Image);
  EXPECT_EQ(plain.path, "ref.png");
  EXPECT_FALSE(plain.maxFraction);
  EXPECT_EQ(only("expect image ref.png 0.25").maxFraction, 0.25);
  EXPECT_EQ(only("expect image ref.png 1").maxFraction, 1.0);
  EXPECT_EQ(only("expect image ref.png 0").maxFraction, 0.0);
}

TEST(ScriptExpect, LinesAreNumberedLikeEvents) {
  const auto events = parseScript("key p\n\n# comment\nexpect eye sky\n", "e.txt");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].where(), "e.txt:4");
}

TEST(ScriptExpectErrors, UnknownKindAndMissingWords) {
  EXPECT_EQ(
      errorOf("expect color red"),
      "s.txt:1: expected what to expect: picked, eye, mode, state, image or robot, got 'color' in 'expect color red'");
  EXPECT_EQ(errorOf("expect"), "s.txt:1: expected 'expect picked|eye|mode|state|image|robot ...', got 'expect'");
  EXPECT_EQ(errorOf("expect picked"), "s.txt:1: expected 'expect picked NAME|none', got 'expect picked'");
  EXPECT_EQ(errorOf("expect eye sky robot1"), "s.txt:1: expected 'expect eye NAME', got 'expect eye sky robot1'");
  EXPECT_EQ(errorOf("expect state"),
            "s.txt:1: expected 'expect state FILE [TRANSLATION_TOL [ANGLE_TOL_DEGREES]]', got 'expect state'");
  EXPECT_EQ(errorOf("expect state a.json 1 2 3").rfind("s.txt:1: expected 'expect state FILE", 0), 0u);
  EXPECT_EQ(errorOf("expect image a.png 0.1 0.2"),
            "s.txt:1: expected 'expect image FILE [MAX_FRACTION]', got 'expect image a.png 0.1 0.2'");
  EXPECT_EQ(errorOf("Expect eye sky").rfind("s.txt:1: expected an event", 0), 0u);  // names are lower case
}

TEST(ScriptExpectErrors, Mode) {
  EXPECT_EQ(errorOf("expect mode orbit"),
            "s.txt:1: expected the mode to be world-sky or sky-sky, got 'orbit' in 'expect mode orbit'");
}

TEST(ScriptExpectErrors, TolerancesAreFiniteNumbersInRange) {
  EXPECT_EQ(errorOf("expect state a.json -1"),
            "s.txt:1: expected TRANSLATION_TOL to be a number in 0..1e+06, got '-1' in 'expect state a.json -1'");
  EXPECT_EQ(errorOf("expect state a.json 0.1 181"),
            "s.txt:1: expected ANGLE_TOL_DEGREES to be a number in 0..180, got '181' in 'expect state a.json 0.1 181'");
  EXPECT_EQ(errorOf("expect image a.png 1.5"),
            "s.txt:1: expected MAX_FRACTION to be a number in 0..1, got '1.5' in 'expect image a.png 1.5'");
  for (const char* bad : {"nan", "inf", "+0.1", "0x1p-3", "1e-3x", "1,5", "1e999", "."}) {
    EXPECT_EQ(errorOf(std::string("expect state a.json ") + bad).rfind("s.txt:1: expected TRANSLATION_TOL", 0), 0u)
        << bad;
    EXPECT_EQ(errorOf(std::string("expect image a.png ") + bad).rfind("s.txt:1: expected MAX_FRACTION", 0), 0u) << bad;
  }
}
