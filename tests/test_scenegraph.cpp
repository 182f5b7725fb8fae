// Scene graph without GL: visit/postVisit order on a tree and a DAG, early termination, and
// getPathAccumRbt on the assignment's own examples; the default scene's structure; robotFromTables
// builds the course loop's tree, its nodes in traversal order.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/crowd.h"
#include "app/graph/paths.h"
#include "app/oracle/pathproduct.h"
#include "app/scene.h"
#include "scenegraph.h"

namespace {

// Records "visit NAME" / "post NAME" for transform nodes and "shape@PARENT" for shapes.
class Recorder : public SgNodeVisitor {
public:
  explicit Recorder(std::string stopAt = "") : stopAt_(std::move(stopAt)) {}
  bool visit(SgTransformNode& node) override {
    log.push_back("visit " + node.getName());
    return node.getName() != stopAt_;
  }
  bool postVisit(SgTransformNode& node) override {
    log.push_back("post " + node.getName());
    return true;
  }
  bool visit(SgShapeNode&) override {
    log.push_back("shape@" + path().back()->getName());  // the base's path ends at the shape's parent
    return true;
  }
  std::vector<std::string> log;

private:
  std::string stopAt_;
};

// Records the names on the base's path at every visit and postVisit.
class PathRecorder : public SgNodeVisitor {
public:
  bool visit(SgTransformNode& node) override { return record("visit", node); }
  bool postVisit(SgTransformNode& node) override { return record("post", node); }
  bool visit(SgShapeNode&) override {
    log.push_back("shape " + names());
    return true;
  }
  std::vector<std::string> log;
  bool endsAtNode = true;

private:
  bool record(const char* what, SgTransformNode& node) {
    endsAtNode = endsAtNode && !path().empty() && *path().back() == node;
    log.push_back(std::string(what) + " " + names());
    return true;
  }
  std::string names() const {
    std::string s;
    for (const auto& n : path()) s += (s.empty() ? "" : "/") + n->getName();
    return s;
  }
};

class NullShape : public SgShapeNode {
public:
  Matrix4 getAffineMatrix() const override { return Matrix4(); }
  void draw(const ShaderState&) const override {}
};

bool near(const RigTForm& a, const RigTForm& b, double eps = 1e-12) {
  const Matrix4 ma = rigTFormToMatrix(a), mb = rigTFormToMatrix(b);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (std::abs(ma(i, j) - mb(i, j)) > eps) return false;
  return true;
}

// robotFromTables as the course's loop wrote it (before it put the nodes in chunks, in traversal
// order): the joint rows in order under their parents, then the shape rows under their joints.
std::shared_ptr<SgRbtNode> courseRobotFromTables(const Scene& scene, const std::string& name, const RigTForm& rbt,
                                                 const Cvec3& color, const std::vector<JointDesc>& jointTable,
                                                 const std::vector<ShapeDesc>& shapeTable) {
  auto robot = std::make_shared<SgRbtNode>(name, rbt);
  std::map<std::string, std::shared_ptr<SgRbtNode>> joints{{"", robot}};
  for (const JointDesc& j : jointTable) {
    auto joint = std::make_shared<SgRbtNode>(name + "/" + j.name, RigTForm(j.offset));
    joints.at(j.parent)->addChild(joint);
    joints[j.name] = joint;
  }
  for (const ShapeDesc& s : shapeTable) {
    const Matrix4 affine = Matrix4::makeTranslation(s.center) * Matrix4::makeScale(s.scale);
    joints.at(s.joint)->addChild(std::make_shared<MyShapeNode>(s.sphere ? scene.sphere : scene.cube, color, affine));
  }
  return robot;
}

bool sameMatrix(const Matrix4& a, const Matrix4& b) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (a(i, j) != b(i, j)) return false;
  return true;
}

// "" when the two subtrees have the same nodes in the same order, else where they first differ.
std::string firstDifference(const SgNode& a, const SgNode& b) {
  const auto* shapeA = dynamic_cast<const MyShapeNode*>(&a);
  const auto* shapeB = dynamic_cast<const MyShapeNode*>(&b);
  if (shapeA || shapeB) {
    if (!shapeA || !shapeB) return "a shape and a transform";
    if (!sameMatrix(shapeA->getAffineMatrix(), shapeB->getAffineMatrix())) return "affine matrices";
    if (shapeA->getGeometry() != shapeB->getGeometry()) return "geometries";
    const Cvec3 ca = shapeA->getColor(), cb = shapeB->getColor();
    return ca[0] == cb[0] && ca[1] == cb[1] && ca[2] == cb[2] ? "" : "colours";
  }
  const auto& ta = dynamic_cast<const SgRbtNode&>(a);
  const auto& tb = dynamic_cast<const SgRbtNode&>(b);
  if (ta.getName() != tb.getName()) return "names " + ta.getName() + ", " + tb.getName();
  if (!sameMatrix(rigTFormToMatrix(ta.getRbt()), rigTFormToMatrix(tb.getRbt()))) return "RBTs of " + ta.getName();
  if (ta.getNumChildren() != tb.getNumChildren()) return "children of " + ta.getName();
  for (int i = 0; i < ta.getNumChildren(); ++i) {
    const std::string difference = firstDifference(*ta.getChild(i), *tb.getChild(i));
    if (!difference.empty()) return difference + " (child " + std::to_string(i) + " of " + ta.getName() + ")";
  }
  return "";
}

// The assignment's notation: w (world), o (object), s (shoulder), l (elbow).
struct Chain {
  std::shared_ptr<SgRootNode> w = std::make_shared<SgRootNode>("w");
  RigTForm O{Cvec3(1, 2, 3), Quat::makeYRotation(30)};
  RigTForm S{Cvec3(0.5, 0.75, 0), Quat::makeZRotation(-40)};
  RigTForm L{Cvec3(0.7, 0, 0), Quat::makeXRotation(75)};
  std::shared_ptr<SgRbtNode> o = std::make_shared<SgRbtNode>("o", O);
  std::shared_ptr<SgRbtNode> s = std::make_shared<SgRbtNode>("s", S);
  std::shared_ptr<SgRbtNode> l = std::make_shared<SgRbtNode>("l", L);
  Chain() {
    w->addChild(o);
    o->addChild(s);
    s->addChild(l);
  }
};

}  // namespace

TEST(Visitor, VisitsDepthFirstWithPostVisitAfterChildren) {
  auto root = std::make_shared<SgRootNode>("root");
  auto a = std::make_shared<SgRbtNode>("a"), b = std::make_shared<SgRbtNode>("b"), c = std::make_shared<SgRbtNode>("c");
  root->addChild(a);
  root->addChild(b);
  a->addChild(c);
  a->addChild(std::make_shared<NullShape>());
  c->addChild(std::make_shared<NullShape>());
  Recorder r;
  EXPECT_TRUE(root->accept(r));
  const std::vector<std::string> expected{"visit root", "visit a", "visit c", "shape@c", "post c",
                                          "shape@a",    "post a",  "visit b", "post b",  "post root"};
  EXPECT_EQ(r.log, expected);
}

TEST(Visitor, SharedSubtreeInADagIsVisitedOncePerPath) {
  auto root = std::make_shared<SgRootNode>("root");
  auto left = std::make_shared<SgRbtNode>("left"), right = std::make_shared<SgRbtNode>("right");
  auto arm = std::make_shared<SgRbtNode>("arm");
  arm->addChild(std::make_shared<NullShape>());
  root->addChild(left);
  root->addChild(right);
  left->addChild(arm);
  right->addChild(arm);
  Recorder r;
  root->accept(r);
  const std::vector<std::string> expected{"visit root", "visit left", "visit arm",   "shape@arm",
                                          "post arm",   "post left",  "visit right", "visit arm",
                                          "shape@arm",  "post arm",   "post right",  "post root"};
  EXPECT_EQ(r.log, expected);
  const auto paths = listPaths(root);
  int armPaths = 0;
  for (const auto& p : paths)
    if (!p.shape && p.path.back() == arm) ++armPaths;
  EXPECT_EQ(armPaths, 2);
}

TEST(Visitor, FalseFromVisitEndsTheWholeTraversalAtOnce) {
  auto root = std::make_shared<SgRootNode>("root");
  auto a = std::make_shared<SgRbtNode>("a"), b = std::make_shared<SgRbtNode>("b");
  root->addChild(a);
  root->addChild(b);
  a->addChild(std::make_shared<NullShape>());
  Recorder r("a");
  EXPECT_FALSE(root->accept(r));
  // No shape under a, no b, and no postVisit of a or root.
  const std::vector<std::string> expected{"visit root", "visit a"};
  EXPECT_EQ(r.log, expected);
}

TEST(SgNode, EqualityIsIdentity) {
  auto a = std::make_shared<SgRbtNode>("same"), b = std::make_shared<SgRbtNode>("same");
  EXPECT_TRUE(*a == *a);
  EXPECT_TRUE(*a != *b);
}

TEST(SgTransformNode, AddRemoveAndGetChildren) {
  auto root = std::make_shared<SgRootNode>();
  auto a = std::make_shared<SgRbtNode>("a"), b = std::make_shared<SgRbtNode>("b");
  root->addChild(a);
  root->addChild(b);
  ASSERT_EQ(root->getNumChildren(), 2);
  EXPECT_EQ(root->getChild(1), b);
  root->removeChild(a);
  ASSERT_EQ(root->getNumChildren(), 1);
  EXPECT_EQ(root->getChild(0), b);
  EXPECT_THROW(root->addChild(nullptr), std::invalid_argument);
  EXPECT_THROW(root->getChild(5), std::out_of_range);
}

TEST(Visitor, TheBaseKeepsThePathFromTheTraversalsStart) {
  auto root = std::make_shared<SgRootNode>("w");
  auto a = std::make_shared<SgRbtNode>("a"), b = std::make_shared<SgRbtNode>("b");
  root->addChild(a);
  a->addChild(std::make_shared<NullShape>());
  root->addChild(b);
  PathRecorder recorder;
  ASSERT_TRUE(root->accept(recorder));
  const std::vector<std::string> expected{"visit w",   "visit w/a", "shape w/a", "post w/a",
                                          "visit w/b", "post w/b",  "post w"};
  EXPECT_EQ(recorder.log, expected);
  EXPECT_TRUE(recorder.endsAtNode);
  EXPECT_TRUE(recorder.path().empty());  // a traversal that ran to the end leaves no path
  PathRecorder fromA;
  a->accept(fromA);
  EXPECT_EQ(fromA.log.front(), "visit a");  // the path starts where the traversal does
}

TEST(Visitor, AfterAnEarlyStopThePathEndsWhereItStopped) {
  auto root = std::make_shared<SgRootNode>("w");
  auto a = std::make_shared<SgRbtNode>("a"), b = std::make_shared<SgRbtNode>("b");
  root->addChild(a);
  a->addChild(b);
  Recorder recorder("b");
  EXPECT_FALSE(root->accept(recorder));
  const SgPath expected{root, a, b};
  EXPECT_EQ(recorder.path(), expected);
}

TEST(GetPathAccumRbt, WorldToElbowIsOSL) {
  Chain c;
  EXPECT_TRUE(near(getPathAccumRbt(c.w, c.l), c.O * c.S * c.L));
}

TEST(GetPathAccumRbt, ObjectToElbowIsSL) {
  Chain c;
  EXPECT_TRUE(near(getPathAccumRbt(c.o, c.l), c.S * c.L));
}

TEST(GetPathAccumRbt, ShoulderToElbowIsL) {
  Chain c;
  EXPECT_TRUE(near(getPathAccumRbt(c.s, c.l), c.L));
}

TEST(GetPathAccumRbt, ElbowToItselfIsIdentity) {
  Chain c;
  EXPECT_TRUE(near(getPathAccumRbt(c.l, c.l), RigTForm()));
}

TEST(GetPathAccumRbt, OffsetOneFromElbowIsCOfShoulder) {
  Chain c;
  EXPECT_TRUE(near(getPathAccumRbt(c.w, c.l, 1), c.O * c.S));
  EXPECT_TRUE(near(getPathAccumRbt(c.w, c.l, 3), RigTForm()));  // backed up to the world itself
}

TEST(GetPathAccumRbt, RejectsNodesNotBelowTheSourceAndOffsetsPastIt) {
  Chain c;
  EXPECT_THROW(getPathAccumRbt(c.l, c.o), std::invalid_argument);
  EXPECT_THROW(getPathAccumRbt(c.w, c.l, 4), std::invalid_argument);
}

TEST(AccumRbt, FollowsTheGivenPathInADag) {
  Chain c;
  auto other = std::make_shared<SgRbtNode>("other", RigTForm(Cvec3(-5, 0, 0)));
  c.w->addChild(other);
  other->addChild(c.s);  // s is now reachable through o and through other
  const SgPath viaOther{c.w, other, c.s, c.l};
  EXPECT_TRUE(near(pathProductRbt(viaOther), other->getRbt() * c.S * c.L));
  EXPECT_TRUE(near(pathProductRbt(findPath(c.w, c.l)), c.O * c.S * c.L));  // the first path found
}

TEST(GetPathAccumRbt, InADagFollowsTheFirstPathDepthFirst) {
  Chain c;
  auto other = std::make_shared<SgRbtNode>("other", RigTForm(Cvec3(-5, 0, 0), Quat::makeYRotation(40)));
  c.w->addChild(other);
  other->addChild(c.s);  // s (and l below it) is now reachable through o and through other
  EXPECT_TRUE(near(getPathAccumRbt(c.w, c.l), c.O * c.S * c.L));
  EXPECT_TRUE(near(getPathAccumRbt(c.w, c.l, 1), c.O * c.S));
  EXPECT_TRUE(near(getPathAccumRbt(other, c.l), c.S * c.L));
}

// The course's given robot (its constructRobot): the torso, and the right arm held out along +x;
// this reference's left arm (Task 4) mirrors it, as the course's solutions do.
TEST(DefaultScene, BothArmsAreHeldOutAlongXAsTheCoursesRightArmIs) {
  const Scene scene = makeScene();
  for (const auto& robot : scene.robots) {
    for (const auto& [side, sign] : {std::pair<std::string, double>{"right", 1.0}, {"left", -1.0}}) {
      const std::string name = robot->getName() + "/" + side;
      auto shoulder = std::dynamic_pointer_cast<SgRbtNode>(findNodeByName(scene.world, name + "-shoulder"));
      auto elbow = std::dynamic_pointer_cast<SgRbtNode>(findNodeByName(scene.world, name + "-elbow"));
      ASSERT_TRUE(shoulder && elbow) << name;
      EXPECT_TRUE(near(shoulder->getRbt(), RigTForm(Cvec3(sign * 0.5, 0.75, 0))))
          << name;  // (±TORSO_WIDTH/2, TORSO_LEN/2, 0)
      EXPECT_TRUE(near(elbow->getRbt(), RigTForm(Cvec3(sign * 0.7, 0, 0)))) << name;  // (±ARM_LEN, 0, 0)
      for (const auto& joint : {shoulder, elbow}) {
        std::shared_ptr<SgShapeNode> arm;
        for (int i = 0; i < joint->getNumChildren() && !arm; ++i)
          arm = std::dynamic_pointer_cast<SgShapeNode>(joint->getChild(i));
        ASSERT_NE(arm, nullptr) << joint->getName();
        // Centred half an arm out, ARM_LEN x ARM_THICK x ARM_THICK: where the unit cube's corners land.
        const Matrix4 m = arm->getAffineMatrix();
        const Cvec4 a = m * Cvec4(-0.5, -0.5, -0.5, 1), b = m * Cvec4(0.5, 0.5, 0.5, 1);
        EXPECT_NEAR(std::min(a[0], b[0]), sign > 0 ? 0.0 : -0.7, 1e-12) << joint->getName();
        EXPECT_NEAR(std::max(a[0], b[0]), sign > 0 ? 0.7 : 0.0, 1e-12) << joint->getName();
        EXPECT_NEAR(b[1] - a[1], 0.25, 1e-12) << joint->getName();
        EXPECT_NEAR(b[2] - a[2], 0.25, 1e-12) << joint->getName();
      }
    }
  }
}

TEST(DefaultScene, HasTheNamedNodesAndTwoCompleteRobots) {
  const Scene scene = makeScene();
  for (const char* name : {"world", "sky", "ground", "robot1", "robot2"})
    EXPECT_NE(findNodeByName(scene.world, name), nullptr) << name;
  for (const char* robot : {"robot1", "robot2"})
    for (const char* joint : {"neck", "left-shoulder", "left-elbow", "right-shoulder", "right-elbow", "left-hip",
                              "left-knee", "right-hip", "right-knee"})
      EXPECT_NE(findNodeByName(scene.world, std::string(robot) + "/" + joint), nullptr) << robot << "/" << joint;
  EXPECT_EQ(getPathAccumRbt(scene.world, scene.robots[0]).getTranslation(), Cvec3(-2, 1, 0));
  EXPECT_EQ(getPathAccumRbt(scene.world, scene.robots[1]).getTranslation(), Cvec3(2, 1, 0));
  EXPECT_EQ(getPathAccumRbt(scene.world, scene.sky).getTranslation(), Cvec3(0, 0.25, 4));
}

TEST(DefaultScene, TorsoHangsDirectlyUnderTheRobotNodeAndEachJointCarriesOneShape) {
  const Scene scene = makeScene();
  for (const auto& robot : scene.robots) {
    int shapes = 0;
    for (int i = 0; i < robot->getNumChildren(); ++i)
      if (std::dynamic_pointer_cast<SgShapeNode>(robot->getChild(i))) ++shapes;
    EXPECT_EQ(shapes, 1) << robot->getName();  // the torso
  }
  int robotShapes = 0;
  for (const auto& visit : listPaths(scene.world))
    if (visit.shape && visit.path.back()->getName().rfind("robot1", 0) == 0) ++robotShapes;
  EXPECT_EQ(robotShapes, 10);  // torso, head, 2 upper + 2 lower arms, 2 upper + 2 lower legs
}

TEST(DefaultScene, RotatingAJointTurnsItsPartAboutTheJoint) {
  const Scene scene = makeScene();
  auto elbow = std::dynamic_pointer_cast<SgRbtNode>(findNodeByName(scene.world, "robot1/right-elbow"));
  ASSERT_NE(elbow, nullptr);
  const Cvec3 before = getPathAccumRbt(scene.world, elbow).getTranslation();
  elbow->setRbt(elbow->getRbt() * RigTForm(Quat::makeZRotation(-90)));
  const RigTForm after = getPathAccumRbt(scene.world, elbow);
  EXPECT_NEAR(norm(after.getTranslation() - before), 0, 1e-12);  // the joint stays put
  // The lower arm, held out along +x before, now hangs down (about +z by -90°: +x -> -y).
  const Cvec3 along = Cvec3(after * Cvec4(1, 0, 0, 0));
  EXPECT_NEAR(along[1], -1, 1e-12);
}

TEST(CrowdScene, NamesRobotsOneToN) {
  const Scene scene = makeCrowdScene(7);
  ASSERT_EQ(scene.robots.size(), 7u);
  EXPECT_EQ(scene.robots[6]->getName(), "robot7");
  EXPECT_NE(findNodeByName(scene.world, "robot7/right-knee"), nullptr);
  EXPECT_THROW(makeCrowdScene(0), std::invalid_argument);
}

// robotFromTables builds the rows as the course's loop does, whatever their order: joints nested
// several deep, a shape on the robot node listed first, a joint name used twice (the later row is
// the one later rows hang from), a joint with only joints below it.
TEST(RobotFromTables, BuildsTheSameTreeAsTheCoursesLoop) {
  const Scene scene = makeScene();
  const std::vector<JointDesc> joints = {
      {"a", "", Cvec3(1, 0, 0)},  {"b", "a", Cvec3(0, 1, 0)}, {"c", "", Cvec3(0, 0, 1)}, {"d", "b", Cvec3(2, 0, 0)},
      {"a", "c", Cvec3(0, 2, 0)}, {"e", "a", Cvec3(0, 0, 2)}, {"f", "d", Cvec3(3, 0, 0)}};
  const std::vector<ShapeDesc> shapes = {
      {"", Cvec3(0, 0, 0), Cvec3(1, 2, 3), false},    {"e", Cvec3(0.5, 0, 0), Cvec3(1, 1, 1), true},
      {"b", Cvec3(0, 0.5, 0), Cvec3(2, 1, 1), false}, {"", Cvec3(0, 1, 0), Cvec3(1, 1, 1), true},
      {"f", Cvec3(0, 0, 0.5), Cvec3(1, 1, 2), false}, {"a", Cvec3(1, 1, 1), Cvec3(0.5, 0.5, 0.5), true}};
  const RigTForm rbt(Cvec3(4, 5, 6), Quat::makeYRotation(20));
  auto parent = std::make_shared<SgRootNode>();
  const auto built = robotFromTables(scene, parent, "r", rbt, Cvec3(0.1, 0.2, 0.3), {&joints}, {&shapes});
  ASSERT_EQ(parent->getNumChildren(), 1);
  EXPECT_EQ(parent->getChild(0), built);
  const auto course = courseRobotFromTables(scene, "r", rbt, Cvec3(0.1, 0.2, 0.3), joints, shapes);
  EXPECT_EQ(firstDifference(*built, *course), "");
}

TEST(RobotFromTables, AJointUsedBeforeItsRowIsAnError) {
  const Scene scene = makeScene();
  auto parent = std::make_shared<SgRootNode>();
  const std::vector<JointDesc> early = {{"b", "a", Cvec3()}, {"a", "", Cvec3()}};
  EXPECT_THROW(robotFromTables(scene, parent, "r", RigTForm(), Cvec3(), {&early}, {}), std::logic_error);
  const std::vector<JointDesc> joints = {{"a", "", Cvec3()}};
  const std::vector<ShapeDesc> shapes = {{"nowhere", Cvec3(), Cvec3(1, 1, 1), false}};
  EXPECT_THROW(robotFromTables(scene, parent, "r", RigTForm(), Cvec3(), {&joints}, {&shapes}), std::logic_error);
  EXPECT_EQ(parent->getNumChildren(), 0);
}

// The nodes of a crowd lie one after another in the order a traversal visits them, and each is a
// shared_ptr's like any other: a node kept after its scene is gone is still whole.
TEST(RobotFromTables, ACrowdsNodesLieInTraversalOrderAndOutliveTheirScene) {
  std::shared_ptr<SgRbtNode> knee;
  std::shared_ptr<SgShapeNode> shin;
  Matrix4 kneeRbt, shinAffine;
  {
    const Scene scene = makeCrowdScene(40);
    class Addresses : public SgNodeVisitor {
    public:
      bool visit(SgTransformNode& node) override { return add(&node); }
      bool visit(SgShapeNode& node) override { return add(&node); }
      std::vector<const char*> addresses;

    private:
      bool add(const SgNode* node) {
        addresses.push_back(reinterpret_cast<const char*>(node));
        return true;
      }
    };
    size_t ascending = 0, steps = 0;
    for (const auto& robot : scene.robots) {
      Addresses a;
      robot->accept(a);
      ASSERT_EQ(a.addresses.size(), 20u);
      for (size_t i = 1; i < a.addresses.size(); ++i) ascending += a.addresses[i] > a.addresses[i - 1];
      steps += a.addresses.size() - 1;
      EXPECT_LT(a.addresses.back() - a.addresses.front(), 8192) << robot->getName();  // ~200 bytes a node
    }
    EXPECT_EQ(ascending, steps);
    knee = std::dynamic_pointer_cast<SgRbtNode>(findNodeByName(scene.world, "robot40/left-knee"));
    ASSERT_NE(knee, nullptr);
    ASSERT_GT(knee->getNumChildren(), 0);
    shin = std::dynamic_pointer_cast<SgShapeNode>(knee->getChild(knee->getNumChildren() - 1));
    ASSERT_NE(shin, nullptr);
    kneeRbt = rigTFormToMatrix(knee->getRbt());
    shinAffine = shin->getAffineMatrix();
  }
  EXPECT_EQ(knee->getName(), "robot40/left-knee");
  EXPECT_TRUE(sameMatrix(rigTFormToMatrix(knee->getRbt()), kneeRbt));
  EXPECT_TRUE(sameMatrix(shin->getAffineMatrix(), shinAffine));
}
