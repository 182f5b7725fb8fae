// The teaching views (keys c and t): the ID view shows the IDs the picker reads at every pixel
// (checked against the ray-cast oracle), raw and brightened, and changes no pick; the title names
// the ID and the part under the cursor, also from a script's passive `move` and as
// docs/id-view-demo.txt says; triads of C(l), C(s), A and C(e) sit at those frames' projected
// origins with x red, y green, z blue along the projected axes; switching the views off gives the
// normal frame back exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "app/graph/paths.h"
#include "arcball.h"
#include "app/files/fileio.h"
#include "app/files/image.h"
#include "session/replay/replay.h"
#include "session/replay/script.h"
#include "picker.h"
#include "app/scene.h"
#include "support/test_support.h"
#include "support/window_pixel.h"
#include "support/scene_rbts.h"

namespace {

using Rgb = std::array<int, 3>;
const Rgb kRed{255, 0, 0}, kGreen{0, 255, 0}, kBlue{0, 0, 255};
const Rgb kAxisColors[3] = {kRed, kGreen, kBlue};

// The ID the picker wrote at window pixel (x, y) of an ID-view frame.
long shownId(const Image& img, int x, int y, ColorBits bits) {
  const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x)) * 3;
  return decodeIdColor(PackedPixel{img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]}, bits);
}

bool samePick(const PickResult& a, const PickResult& b) { return a.node == b.node && a.path == b.path && a.id == b.id; }

std::string describe(const PickResult& r) {
  return (r ? r.node->getName() : "none") + " (ID " + std::to_string(r.id) + ")";
}

using ViewParam = std::tuple<ShaderVariant, ColorFormat>;
class IdViewTest : public ::testing::TestWithParam<ViewParam> {};

}  // namespace

TEST_P(IdViewTest, EveryPixelShowsTheIdThePickerReadsThereAndTheRayCastAgrees) {
  TestApp t(std::get<0>(GetParam()), std::get<1>(GetParam()));
  t.app->keyboard('c');
  ASSERT_EQ(t.app->idView(), IdView::Raw);
  const Image view = t.frame();
  const ColorBits bits = queryColorBits();
  const int n = 64, step = 512 / n;
  std::set<long> seen;
  int agreedOnParts = 0, silhouettes = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int x = i * step + step / 2, y = j * step + step / 2;
      const long shown = shownId(view, x, y, bits);
      const PickResult picked = t.app->pick(PickMethod::IdPass, x, y);  // a click's own (scissored) pass
      EXPECT_EQ(shown, picked.id) << "pixel (" << x << ", " << y << ")";
      const PickResult ray = t.app->pick(PickMethod::Ray, x, y);
      if (shown == ray.id) {
        EXPECT_EQ(picked.path, ray.path) << "pixel (" << x << ", " << y << ")";
        if (shown) {
          ++agreedOnParts;
          seen.insert(shown);
        }
        continue;
      }
      // As for picking itself: a disagreement only where the oracle changes among the neighbours.
      bool nearSilhouette = false;
      for (int dy = -1; dy <= 1 && !nearSilhouette; ++dy)
        for (int dx = -1; dx <= 1 && !nearSilhouette; ++dx)
          nearSilhouette = t.app->pick(PickMethod::Ray, x + dx, y + dy).id != ray.id;
      EXPECT_TRUE(nearSilhouette) << "pixel (" << x << ", " << y << "): view shows ID " << shown << ", ray "
                                  << describe(ray);
      ++silhouettes;
    }
  }
  EXPECT_GT(agreedOnParts, 300);
  EXPECT_GE(seen.size(), 15u);  // the visible parts of both robots, each with its own ID
  EXPECT_LT(silhouettes, n * n / 50);
}

TEST_P(IdViewTest, BrightenedShowsEachIdOfTheRawFrameInABrightColourOfItsOwn) {
  TestApp t(std::get<0>(GetParam()), std::get<1>(GetParam()));
  t.app->keyboard('c');
  const Image raw = t.frame();
  t.app->keyboard('c');
  ASSERT_EQ(t.app->idView(), IdView::Brightened);
  const Image bright = t.frame();
  const ColorBits bits = queryColorBits();
  std::map<long, Rgb> colorOf;
  long mismatches = 0;
  for (int y = 0; y < 512; ++y) {
    for (int x = 0; x < 512; ++x) {
      const long id = shownId(raw, x, y, bits);
      const Rgb c = pixelAt(bright, x, y);
      bool ok = true;
      if (id == 0) {
        ok = c == Rgb{0, 0, 0};  // nothing stays black
      } else {
        ok = std::max({c[0], c[1], c[2]}) >= 180;
        const auto [it, inserted] = colorOf.emplace(id, c);
        ok = ok && (inserted || it->second == c);  // one colour per ID
      }
      if (!ok && ++mismatches < 5) ADD_FAILURE() << "pixel (" << x << ", " << y << "), ID " << id;
    }
  }
  EXPECT_EQ(mismatches, 0);
  std::set<Rgb> distinct;
  for (const auto& [id, c] : colorOf) distinct.insert(c);
  EXPECT_EQ(distinct.size(), colorOf.size());  // no two IDs look alike
  EXPECT_GE(colorOf.size(), 15u);
  t.app->keyboard('c');
  EXPECT_EQ(t.app->idView(), IdView::Off);
}

INSTANTIATE_TEST_SUITE_P(ShadersAndFramebuffers, IdViewTest,
                         ::testing::Combine(::testing::Values(ShaderVariant::Gl2, ShaderVariant::Gl3),
                                            ::testing::Values(ColorFormat::RGBA8, ColorFormat::RGB565)),
                         [](const auto& param) {
                           return std::string(shaderSuffix(std::get<0>(param.param))) +
                                  (std::get<1>(param.param) == ColorFormat::RGBA8 ? "_rgba8" : "_rgb565");
                         });

// (One TestApp at a time: OSMesa contexts share GLEW's entry points, one is current per process.)
TEST(IdView, DoesNotChangeWhatPickingReturnsOrWhatADragDoes) {
  std::vector<RigTForm> posedWithout;
  for (const IdView view : {IdView::Off, IdView::Raw, IdView::Brightened}) {
    TestApp t;
    std::vector<PickResult> without;
    for (int y = 4; y < 512; y += 16)
      for (int x = 4; x < 512; x += 16) without.push_back(t.app->pick(PickMethod::IdPass, x, y));
    while (t.app->idView() != view) t.app->keyboard('c');
    size_t i = 0;
    for (int y = 4; y < 512; y += 16) {
      t.app->display();  // the view's frame in the buffer that the picks then draw over
      for (int x = 4; x < 512; x += 16) {
        const PickResult with = t.app->pick(PickMethod::IdPass, x, y);
        EXPECT_TRUE(samePick(with, without[i++])) << x << ", " << y << ": " << describe(with);
      }
    }
    // A click picks the same part, and the drag after it moves it exactly as without the view.
    const auto elbow = windowPixelOf(*t.app, shapeCenter(*t.app, "robot1/right-elbow"));
    EXPECT_EQ(t.clickPick(elbow.x, elbow.y), "picked: robot1/right-elbow\n");
    t.app->mouse(MouseButton::Left, true, elbow.x, elbow.y);
    for (int k = 1; k <= 8; ++k) t.app->motion(elbow.x + 5 * k, elbow.y - 4 * k);
    t.app->mouse(MouseButton::Left, false, elbow.x + 40, elbow.y - 32);
    if (view == IdView::Off)
      posedWithout = allRbts(*t.app);
    else
      EXPECT_TRUE(identicalRbts(allRbts(*t.app), posedWithout));
  }
}

TEST(IdView, TheTitleNamesTheIdAndThePartUnderTheCursor) {
  TestApp t;
  EXPECT_EQ(t.app->title().find("ID view"), std::string::npos);  // off: the title is as before
  t.app->keyboard('c');
  EXPECT_NE(t.app->title().find("ID view: move the mouse over the frame"), std::string::npos) << t.app->title();
  const std::vector<RigTForm> pose = allRbts(*t.app);
  for (const std::string joint : {"robot1", "robot1/neck", "robot1/right-elbow", "robot1/left-knee", "robot2",
                                  "robot2/left-shoulder", "robot2/right-hip"}) {
    const auto pixel = windowPixelOf(*t.app, shapeCenter(*t.app, joint));
    const PickResult ray = t.app->pick(PickMethod::Ray, pixel.x, pixel.y);  // the oracle
    ASSERT_TRUE(ray) << joint;
    ASSERT_EQ(ray.node->getName(), joint);
    ASSERT_GT(ray.id, 0);
    ASSERT_LT(ray.id, 256);  // so on 8/8/8 the ID is all red: (id, 0, 0)
    t.app->passiveMotion(pixel.x, pixel.y);
    const std::string expected =
        "ID view: ID " + std::to_string(ray.id) + " = RGB (" + std::to_string(ray.id) + ", 0, 0)/255 -> " + joint;
    EXPECT_NE(t.app->title().find(expected), std::string::npos) << t.app->title();
    EXPECT_EQ(t.app->underCursor().node, ray.node);
  }
  t.app->passiveMotion(256, 5);  // the sky
  EXPECT_NE(t.app->title().find("ID view: ID 0: nothing (the background)"), std::string::npos) << t.app->title();
  // The ground has an ID (the Picker numbers every shape) but activates no node: it is no robot's.
  const auto ground = windowPixelOf(*t.app, Cvec3(0, kGroundY, -2));
  t.app->passiveMotion(ground.x, ground.y);
  EXPECT_NE(t.app->title().find("-> nothing (no robot's part: the eye)"), std::string::npos) << t.app->title();
  t.app->passiveMotion(-3, 40);
  EXPECT_NE(t.app->title().find("ID view: the mouse is outside the window"), std::string::npos);
  EXPECT_TRUE(identicalRbts(allRbts(*t.app), pose));  // hovering moves nothing
  EXPECT_EQ(t.app->pickedNode(), nullptr);
  t.app->keyboard('c');
  t.app->keyboard('c');
  EXPECT_EQ(t.app->title().find("ID view"), std::string::npos);
}

TEST(IdView, TheTitleFollowsTheSceneUnderAStillCursor) {
  TestApp t;
  t.app->keyboard('c');
  const auto torso = windowPixelOf(*t.app, shapeCenter(*t.app, "robot1"));
  t.app->passiveMotion(torso.x, torso.y);
  const std::string title = t.app->title();
  EXPECT_EQ(title.substr(title.size() - 9), "-> robot1") << title;
  EXPECT_EQ(t.app->underCursor().node, t.app->scene().robots[0]);
  t.app->keyboard('v');  // the eye is robot1 now: the cursor is over the sky
  EXPECT_EQ(t.app->underCursor().node, nullptr);
  EXPECT_EQ(t.app->underCursor().id, t.app->pick(PickMethod::Ray, torso.x, torso.y).id);
}

TEST(IdView, AScriptMoveWithNoButtonDownIsAPassiveMotion) {
  TestApp t;
  const auto elbow = windowPixelOf(*t.app, shapeCenter(*t.app, "robot1/right-elbow"));
  const std::vector<RigTForm> pose = allRbts(*t.app);
  const std::string at = std::to_string(elbow.x) + " " + std::to_string(elbow.y);
  std::ostringstream log;
  runScript(*t.app, *t.context, parseScript("key c\nmove " + at + "\n", "hover.txt"), log);
  EXPECT_NE(t.app->title().find("-> robot1/right-elbow"), std::string::npos) << t.app->title();
  EXPECT_TRUE(identicalRbts(allRbts(*t.app), pose));
  // With a button down, the same event is still a drag's motion: the sky camera orbits.
  runScript(*t.app, *t.context, parseScript("down left " + at + "\nmove 300 200\nup left 300 200\n", "drag.txt"), log);
  EXPECT_FALSE(identicalRbts(allRbts(*t.app), pose));
}

TEST(IdView, TheDocumentedDemoShowsTheTitleItPromises) {
  const std::string script = readWholeFile(std::string(ASST4_DOCS) + "/id-view-demo.txt");
  const size_t from = script.find("\"... | "), to = script.find('"', from + 1);
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  const std::string promised = script.substr(from + 6, to - from - 6);  // "ID view: ID ..."
  TestApp t;
  std::ostringstream log;
  runScript(*t.app, *t.context, parseScript(script, "id-view-demo.txt"), log);
  EXPECT_EQ(t.app->idView(), IdView::Brightened);
  const std::string title = t.app->title();
  ASSERT_GE(title.size(), promised.size());
  EXPECT_EQ(title.substr(title.size() - promised.size()), promised);
  const PickResult ray = t.app->pick(PickMethod::Ray, 206, 89);  // where the script moves the mouse
  EXPECT_NE(promised.find("ID " + std::to_string(ray.id) + " = "), std::string::npos) << promised;
}

// ---------------------------------------------------------------- triads

namespace {

// Window position (origin top-left, not rounded) of a world point; precondition: in front of the eye.
std::array<double, 2> windowPoint(const TestApp& t, const Cvec3& world) {
  const Cvec2 gl = glPixelOf(*t.app, world);
  return {gl[0], t.app->windowHeight() - 1 - gl[1]};
}

// How many of the pixels from `from` along unit window direction `dir`, at distances lo..hi, are
// exactly `color`.
int countAlong(const Image& img, const std::array<double, 2>& from, const std::array<double, 2>& dir, int lo, int hi,
               const Rgb& color) {
  int count = 0;
  for (int k = lo; k <= hi; ++k) {
    const int x = static_cast<int>(std::lround(from[0] + dir[0] * k));
    const int y = static_cast<int>(std::lround(from[1] + dir[1] * k));
    if (x >= 0 && y >= 0 && x < img.width && y < img.height && pixelAt(img, x, y) == color) ++count;
  }
  return count;
}

// Checks the triad of world frame `frame` drawn with `look` in `on` (and absent from `off`): from
// its projected origin, each axis that is not seen end-on runs in its colour along its projection.
void expectTriad(const TestApp& t, const Image& on, const Image& off, const RigTForm& frame, const TriadLook& look,
                 const std::string& name) {
  const Cvec3 origin = frame.getTranslation();
  const std::array<double, 2> o = windowPoint(t, origin);
  const double depth = -(t.app->invEyeRbt() * Cvec4(origin, 1.0))[2];
  const double pixel = getScreenToEyeScale(-depth, t.app->fovY(), t.app->framebufferHeight());
  const bool dashed = look.dashes > 1;
  int tested = 0;
  for (int axis = 0; axis < 3; ++axis) {
    Cvec3 unit;
    unit[axis] = 1;
    const Cvec3 direction = Cvec3(frame.getRotation() * Cvec4(unit, 0.0));
    const std::array<double, 2> tip = windowPoint(t, origin + direction * (4 * pixel));  // 4 pixels if face-on
    const double dx = tip[0] - o[0], dy = tip[1] - o[1], projected = std::hypot(dx, dy) / 4;
    if (projected < 0.6) continue;  // seen nearly end-on
    ++tested;
    const std::array<double, 2> dir{dx / std::hypot(dx, dy), dy / std::hypot(dx, dy)};
    const int lo = 10, hi = static_cast<int>(0.9 * projected * look.lengthPixels);
    const int samples = hi - lo + 1;
    const int along = countAlong(on, o, dir, lo, hi, kAxisColors[axis]);
    EXPECT_GE(along, (dashed ? 0.4 : 0.8) * samples) << name << " axis " << axis << ": " << along << " of " << samples;
    EXPECT_LE(countAlong(off, o, dir, lo, hi, kAxisColors[axis]), samples / 10) << name << " axis " << axis;
    const std::array<double, 2> back{-dir[0], -dir[1]};  // the axes run one way only
    EXPECT_LE(countAlong(on, o, back, lo, hi, kAxisColors[axis]), samples / 4) << name << " axis " << axis;
  }
  EXPECT_GE(tested, 2) << name;
}

class TriadTest : public ::testing::TestWithParam<ShaderVariant> {};

}  // namespace

TEST_P(TriadTest, PartParentAndAuxiliaryFramesOfAPickedPart) {
  TestApp t(GetParam());
  const auto elbowPixel = windowPixelOf(*t.app, shapeCenter(*t.app, "robot1/right-elbow"));
  ASSERT_EQ(t.clickPick(elbowPixel.x, elbowPixel.y), "picked: robot1/right-elbow\n");
  // Turn the elbow so that C(l)'s axes differ from A's (which are the eye's), and the shoulder so
  // that no axis of A runs through C(s).
  const auto elbow = t.app->pickedNode();
  elbow->setRbt(RigTForm(elbow->getRbt().getTranslation(), Quat::makeZRotation(-50) * Quat::makeXRotation(40)));
  const auto shoulder =
      std::dynamic_pointer_cast<SgRbtNode>(findNodeByName(t.app->scene().world, "robot1/right-shoulder"));
  shoulder->setRbt(RigTForm(shoulder->getRbt().getTranslation(), Quat::makeZRotation(-35)));
  const Image off = t.frame();
  t.app->keyboard('t');
  ASSERT_TRUE(t.app->triadsVisible());
  const Image on = t.frame();

  // The oracle: the assignment's frames from getPathAccumRbt, not from the app.
  const auto& world = t.app->scene().world;
  const RigTForm cl = getPathAccumRbt(world, elbow), cs = getPathAccumRbt(world, elbow, 1);
  const RigTForm ce = getPathAccumRbt(world, t.app->scene().sky);
  const RigTForm a = transFact(cl) * linFact(ce);
  expectTriad(t, on, off, cl, kPartTriad, "C(l)");
  expectTriad(t, on, off, cs, kParentTriad, "C(s)");
  expectTriad(t, on, off, a, kAuxiliaryTriad, "A");

  // C(e): the eye's axes in the lower-left corner, x to the right and y up on screen.
  const std::array<double, 2> corner{kEyeTriadInset, 511 - kEyeTriadInset};
  const int hi = static_cast<int>(0.9 * kEyeTriad.lengthPixels);
  EXPECT_GE(countAlong(on, corner, {1, 0}, 8, hi, kRed), 0.8 * (hi - 7));
  EXPECT_GE(countAlong(on, corner, {0, -1}, 8, hi, kGreen), 0.8 * (hi - 7));
  EXPECT_LE(countAlong(on, corner, {-1, 0}, 8, hi, kRed), 2);
  // z points at the viewer, seen from one unit away: a short blue stub, pointing away from the centre.
  const std::array<double, 2> outward{-std::sqrt(0.5), std::sqrt(0.5)};
  EXPECT_GE(countAlong(on, corner, outward, 6, 10, kBlue), 3);
}

TEST_P(TriadTest, WithNothingPickedTheWorldSkyOrbitsFramesSitAtTheWorldOrigin) {
  TestApp t(GetParam());
  ASSERT_TRUE(t.app->worldSkyMode());
  const Image off = t.frame();
  t.app->keyboard('t');
  const Image on = t.frame();
  // l is the sky camera itself (the eye: not drawn); s is the world; A has the world's origin and
  // the eye's axes. The sky camera starts unrotated, so both are the world's axes at its origin.
  const RigTForm ce = getPathAccumRbt(t.app->scene().world, t.app->scene().sky);
  expectTriad(t, on, off, linFact(ce), kAuxiliaryTriad, "A");
  expectTriad(t, on, off, RigTForm(), kParentTriad, "C(s) = world");
}

TEST_P(TriadTest, ManipulationFramesAreTheAssignmentsFromAnyEye) {
  TestApp t(GetParam());
  const auto elbowPixel = windowPixelOf(*t.app, shapeCenter(*t.app, "robot2/left-elbow"));
  t.clickPick(elbowPixel.x, elbowPixel.y);
  t.app->keyboard('v');  // eye: robot1, turned so that its axes are not the world's
  t.app->scene().robots[0]->setRbt(RigTForm(Cvec3(-2, 1, 0), Quat::makeYRotation(-80) * Quat::makeXRotation(8)));
  const auto& world = t.app->scene().world;
  const auto elbow = t.app->pickedNode();
  ASSERT_EQ(elbow->getName(), "robot2/left-elbow");
  elbow->setRbt(RigTForm(elbow->getRbt().getTranslation(), Quat::makeZRotation(-40) * Quat::makeYRotation(30)));
  const App::ManipulationFrames f = t.app->manipulationFrames();
  const RigTForm cl = getPathAccumRbt(world, elbow), cs = getPathAccumRbt(world, elbow, 1);
  const RigTForm a = transFact(cl) * linFact(getPathAccumRbt(world, t.app->scene().robots[0]));
  const Matrix4 expected[3] = {rigTFormToMatrix(cl), rigTFormToMatrix(cs), rigTFormToMatrix(a)};
  const Matrix4 actual[3] = {rigTFormToMatrix(f.l), rigTFormToMatrix(f.s), rigTFormToMatrix(f.a)};
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) EXPECT_NEAR(actual[k](i, j), expected[k](i, j), 1e-12) << k;
  // From robot1 the part is in view: its triads are drawn where the frames project.
  const Image off = t.frame();
  t.app->keyboard('t');
  const Image on = t.frame();
  expectTriad(t, on, off, cl, kPartTriad, "C(l) from robot1");
  expectTriad(t, on, off, a, kAuxiliaryTriad, "A from robot1");
}

INSTANTIATE_TEST_SUITE_P(Shaders, TriadTest, ::testing::Values(ShaderVariant::Gl2, ShaderVariant::Gl3),
                         [](const auto& param) { return std::string(shaderSuffix(param.param)); });

// ---------------------------------------------------------------- both views

class ViewsOffTest : public ::testing::TestWithParam<ShaderVariant> {};

namespace {
// A fresh app with robot2's head picked: highlighted, with its arcball.
std::unique_ptr<TestApp> appWithAPick(ShaderVariant variant) {
  auto t = std::make_unique<TestApp>(variant);
  const auto head = windowPixelOf(*t->app, shapeCenter(*t->app, "robot2/neck"));
  t->clickPick(head.x, head.y);
  return t;
}
}  // namespace

TEST_P(ViewsOffTest, SwitchingTheViewsOffGivesTheNormalFrameExactly) {
  Image fresh;
  {
    auto t = appWithAPick(GetParam());
    fresh = t->frame();
  }
  auto t = appWithAPick(GetParam());
  t->app->keyboard('t');
  const Image withTriads = t->frame();
  t->app->keyboard('c');
  t->app->passiveMotion(100, 100);
  const Image raw = t->frame();
  t->app->keyboard('t');
  EXPECT_EQ(t->frame().rgb, raw.rgb);  // the ID view shows the picker's frame only, no triads
  t->app->keyboard('c');
  t->frame();
  t->app->keyboard('c');  // off
  EXPECT_NE(withTriads.rgb, fresh.rgb);
  EXPECT_NE(raw.rgb, fresh.rgb);
  EXPECT_EQ(t->frame().rgb, fresh.rgb);
}

INSTANTIATE_TEST_SUITE_P(Shaders, ViewsOffTest, ::testing::Values(ShaderVariant::Gl2, ShaderVariant::Gl3),
                         [](const auto& param) { return std::string(shaderSuffix(param.param)); });

TEST(Views, HelpListsTheKeysAndNamesEveryTriad) {
  const std::string help = App::helpText();
  EXPECT_NE(help.find("\n  c "), std::string::npos) << help;
  EXPECT_NE(help.find(" ID view: the picker's ID frame"), std::string::npos) << help;
  EXPECT_NE(help.find(" axis triads, x red, y green, z blue"), std::string::npos) << help;
  for (const char* frame : {"C(l)", "C(s)", "A = (C(l))_T (C(e))_R", "C(e)"})
    EXPECT_NE(help.find(frame), std::string::npos) << frame;
}
