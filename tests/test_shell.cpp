// The front ends' one shell (session/shell.h), on an OSMesa context as the window's and the page's
// GLUT would give it: an event that fails is one "error:" line and the session goes on (or, for a
// replay, throws); a release of a button never pressed is not the app's; a drag is on while a
// button is down; Esc ends the session, after which events do nothing; the shader cache loads once
// per context.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>

#include "session/shell.h"
#include "front/headless/offscreen.h"

namespace {

struct ShellOnContext {
  std::ostringstream out, err;
  OffscreenContext context{256, 256, GlProfile::Core, ColorFormat::RGBA8};
  Shell shell{out, err};

  explicit ShellOnContext(const AppOptions& given = AppOptions()) {
    AppOptions options = given;
    options.width = options.height = 256;
    shell.start(std::make_unique<App>(options, out));
    shell.initGl(options.shaders);
    shell.reshape(256, 256);
  }
  ~ShellOnContext() { shell.end(); }  // GL objects before the context
};

TEST(Shell, AFailedEventIsOneErrorLineAndTheSessionGoesOn) {
  AppOptions options;
  options.screenshotDir = "/nonexistent-folder-for-the-shell-test/";
  ShellOnContext s(options);
  EXPECT_TRUE(s.shell.key('s'));  // the screenshot cannot be written
  const std::string err = s.err.str();
  EXPECT_EQ(err.rfind("error: ", 0), 0u) << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
  EXPECT_TRUE(s.shell.running());
  s.out.str("");
  EXPECT_TRUE(s.shell.key('v'));  // the next event is the app's as before
  EXPECT_NE(s.out.str().find("eye: robot1"), std::string::npos) << s.out.str();
}

TEST(Shell, AReleaseOfAButtonNeverPressedIsNotTheApps) {
  ShellOnContext s;
  EXPECT_FALSE(s.shell.mouse(MouseButton::Left, false, 10, 10));
  EXPECT_FALSE(s.shell.dragging());
  EXPECT_TRUE(s.shell.mouse(MouseButton::Left, true, 10, 10));
  EXPECT_TRUE(s.shell.dragging());
  EXPECT_FALSE(s.shell.mouse(MouseButton::Right, false, 10, 10));  // another button's release
  EXPECT_TRUE(s.shell.dragging());
  EXPECT_TRUE(s.shell.mouse(MouseButton::Left, false, 10, 10));
  EXPECT_FALSE(s.shell.dragging());
}

TEST(Shell, ADragMovesTheEyeThroughTheShell) {
  ShellOnContext s;
  const RigTForm before = s.shell.app().eyeRbt();
  s.shell.mouse(MouseButton::Left, true, 128, 128);
  s.shell.motion(160, 128);
  s.shell.mouse(MouseButton::Left, false, 160, 128);
  const RigTForm after = s.shell.app().eyeRbt();
  double moved = norm2(before.getTranslation() - after.getTranslation());
  for (int i = 0; i < 4; ++i) moved += std::pow(before.getRotation()[i] - after.getRotation()[i], 2);
  EXPECT_GT(moved, 1e-6) << "a 32-pixel orbit of the sky camera";
}

TEST(Shell, EscEndsTheSessionAndLaterEventsDoNothing) {
  ShellOnContext s;
  EXPECT_FALSE(s.shell.key(27));
  EXPECT_TRUE(s.shell.running()) << "the front end ends it (it may write the state first)";
  s.shell.end();
  EXPECT_FALSE(s.shell.running());
  EXPECT_EQ(s.shell.title(), "");
  s.shell.display();
  s.shell.motion(1, 1);
  EXPECT_FALSE(s.shell.mouse(MouseButton::Left, true, 1, 1));
  EXPECT_TRUE(s.shell.key('v'));
  EXPECT_EQ(s.err.str(), "");
}

TEST(Shell, TheShaderCacheLoadsOncePerContext) {
  OffscreenContext context{64, 64, GlProfile::Core, ColorFormat::RGBA8};
  ShaderCache cache;
  AppOptions options;
  const auto first = cache.get(options);
  ASSERT_TRUE(first && first->diffuse && first->solid && first->pick);
  EXPECT_EQ(cache.get(options), first);
  cache.release();
  const auto second = cache.get(options);  // loaded again: first still holds the old set
  EXPECT_NE(second, first);
}

}  // namespace

namespace {

// The replay's use of the shell: on an App it does not own, an event that throws stops there, and
// a move is a drag's motion only while a button is down.
TEST(Shell, ForAReplayAFailedEventThrowsAndTheAppStaysTheCallers) {
  std::ostringstream out, err;
  OffscreenContext context{256, 256, GlProfile::Core, ColorFormat::RGBA8};
  AppOptions options;
  options.width = options.height = 256;
  options.screenshotDir = "/nonexistent-folder-for-the-shell-test/";
  App app(options, out);
  app.initGL();
  {
    Shell shell(out, err, Shell::Failures::Throw);
    shell.attach(app);
    EXPECT_THROW(shell.key('s'), std::exception);
    EXPECT_EQ(err.str(), "") << "thrown, not reported";
    const RigTForm start = app.eyeRbt();
    shell.move(160, 128);  // no button down: a passive motion moves nothing
    EXPECT_TRUE(norm2(start.getTranslation() - app.eyeRbt().getTranslation()) < 1e-18);
    shell.mouse(MouseButton::Left, true, 128, 128);
    shell.move(160, 128);  // the drag's motion
    shell.mouse(MouseButton::Left, false, 160, 128);
    double moved = norm2(start.getTranslation() - app.eyeRbt().getTranslation());
    for (int i = 0; i < 4; ++i) moved += std::pow(start.getRotation()[i] - app.eyeRbt().getRotation()[i], 2);
    EXPECT_GT(moved, 1e-6);
  }
  EXPECT_NE(app.title(), "") << "the shell's end left the app alone";
}

}  // namespace
