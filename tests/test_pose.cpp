// Pose files: a state written by --state-out reads back into the same pose; malformed files are
// clear errors that name the file and leave the scene untouched.
#include <gtest/gtest.h>

#include <sstream>

#include "app/graph/paths.h"
#include "app/app.h"
#include "session/posefile.h"
#include "session/statejson.h"
#include "support/scene_rbts.h"

namespace {

void expectSamePose(const std::vector<RigTForm>& a, const std::vector<RigTForm>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(norm(a[i].getTranslation() - b[i].getTranslation()), 0, 1e-15) << i;
    EXPECT_NEAR(std::abs(dot(a[i].getRotation(), b[i].getRotation())), 1, 1e-15) << i;
  }
}

struct Apps {
  std::ostringstream out;
  AppOptions options;
  App posed{options, out}, fresh{options, out};
};

}  // namespace

TEST(PoseFile, AStateFileRestoresEveryNodeAndTheEye) {
  Apps a;
  auto elbow = std::dynamic_pointer_cast<SgRbtNode>(findNodeByName(a.posed.scene().world, "robot2/right-elbow"));
  elbow->setRbt(elbow->getRbt() * RigTForm(Quat::makeAxisAngle(Cvec3(1, 2, 3), 37)));
  a.posed.scene().robots[0]->setRbt(RigTForm(Cvec3(-1.25, 0.5, 0.3), Quat::makeYRotation(-20)));
  a.posed.cycleEye();
  a.posed.cycleEye();  // robot2
  applyPose(a.fresh, stateToJson(a.posed), "pose.json");
  expectSamePose(allRbts(a.fresh), allRbts(a.posed));
  EXPECT_EQ(a.fresh.eyeNode()->getName(), "robot2");
}

TEST(PoseFile, MalformedFilesAreErrorsThatChangeNothing) {
  Apps a;
  const std::string good = stateToJson(a.posed);
  const auto replace = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  };
  const std::vector<std::pair<std::string, std::string>> cases{
      {"{ not json", "not valid JSON"},
      {"[1, 2, 3]", "\"format\": 1"},
      {replace("\"format\": 1", "\"format\": 2"), "\"format\": 1"},
      {replace("\"name\": \"robot1/left-knee\"", "\"name\": \"robot1/left-tentacle\""),
       "no node called 'robot1/left-tentacle'"},
      {replace("\"t\": [-2.0,1.0,0.0]", "\"t\": [-2.0,1.0]"), "array of 3 numbers"},
      {replace("\"t\": [-2.0,1.0,0.0]", "\"t\": [-2.0,\"nan\",0.0]"), "not a finite number"},
      // nlohmann-json refuses a number beyond a double's range as a parse error
      {replace("\"t\": [-2.0,1.0,0.0]", "\"t\": [-2.0,1e999,0.0]"), "not valid JSON"},
      {replace("\"t\": [0.0,0.25,4.0],\n    \"q\": [1.0,0.0,0.0,0.0]",
               "\"t\": [0.0,0.25,4.0],\n    \"q\": [0.0,0.0,0.0,0.0]"),
       "is zero"},
      {replace("\"eye\": \"sky\"", "\"eye\": \"robot1/neck\""), "not the sky or a robot"},
  };
  // Pose robot1 first, so that "unchanged" is not just "still the default".
  a.fresh.scene().robots[0]->setRbt(RigTForm(Cvec3(5, 5, 5)));
  const auto before = allRbts(a.fresh);
  for (const auto& [text, message] : cases) {
    try {
      applyPose(a.fresh, text, "bad.json");
      ADD_FAILURE() << "accepted a file that should give: " << message;
    } catch (const PoseError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("bad.json", 0), 0u) << what;
      ASSERT_FALSE(message.empty());  // an empty message would match every error
      EXPECT_NE(what.find(message), std::string::npos) << what;
    }
    expectSamePose(allRbts(a.fresh), before);
  }
  try {
    loadPoseFile(a.fresh, "/nonexistent/pose.json");
    ADD_FAILURE() << "loaded a file that does not exist";
  } catch (const PoseError& e) {
    EXPECT_STREQ(e.what(), "cannot read pose file '/nonexistent/pose.json': No such file or directory");
  }
}
