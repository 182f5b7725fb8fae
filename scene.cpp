// constructRobot and initScene from the assignment (see scene.h).
#include "scene.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace {

// Robot proportions: the course's starter values for torso and arms, plus head and legs.
const double kTorsoLen = 1.5, kTorsoWidth = 1.0, kTorsoThick = 0.25;
const double kArmLen = 0.7, kArmThick = 0.25;
const double kLegLen = 0.9, kLegThick = 0.3;
const double kHeadRadius = 0.3;
const double kArmGap = 0.05;  // between arm and torso, so the arm reads as its own part

struct JointDesc {
  const char* name;  // appended to the robot's name: "robot1/left-elbow"
  int parent;        // index into the joint table; -1 = the robot node itself
  Cvec3 offset;      // joint origin in the parent joint's frame
};

struct ShapeDesc {
  int joint;         // -1 = the robot node (the torso)
  Cvec3 center;      // in the joint's frame
  Cvec3 scale;       // of the unit cube / unit sphere
  bool sphere;
};

// Arms hang down from the shoulders, legs from the hips; right is +x, as in the course's starter.
const JointDesc kJoints[] = {
    {"neck", -1, Cvec3(0, kTorsoLen / 2, 0)},                          // 0
    {"left-shoulder", -1, Cvec3(-kTorsoWidth / 2, kTorsoLen / 2, 0)},  // 1
    {"left-elbow", 1, Cvec3(0, -kArmLen, 0)},                          // 2
    {"right-shoulder", -1, Cvec3(kTorsoWidth / 2, kTorsoLen / 2, 0)},  // 3
    {"right-elbow", 3, Cvec3(0, -kArmLen, 0)},                         // 4
    {"left-hip", -1, Cvec3(-kTorsoWidth / 4, -kTorsoLen / 2, 0)},     // 5
    {"left-knee", 5, Cvec3(0, -kLegLen, 0)},                           // 6
    {"right-hip", -1, Cvec3(kTorsoWidth / 4, -kTorsoLen / 2, 0)},     // 7
    {"right-knee", 7, Cvec3(0, -kLegLen, 0)},                          // 8
};

const ShapeDesc kShapes[] = {
    {-1, Cvec3(0, 0, 0), Cvec3(kTorsoWidth, kTorsoLen, kTorsoThick), false},                  // torso
    {0, Cvec3(0, kHeadRadius + 0.05, 0), Cvec3(kHeadRadius, kHeadRadius, kHeadRadius), true},  // head
    {1, Cvec3(-kArmThick / 2 - kArmGap, -kArmLen / 2, 0), Cvec3(kArmThick, kArmLen, kArmThick), false},  // left upper arm
    {2, Cvec3(-kArmThick / 2 - kArmGap, -kArmLen / 2, 0), Cvec3(kArmThick, kArmLen, kArmThick), false},  // left lower arm
    {3, Cvec3(kArmThick / 2 + kArmGap, -kArmLen / 2, 0), Cvec3(kArmThick, kArmLen, kArmThick), false},   // right upper arm
    {4, Cvec3(kArmThick / 2 + kArmGap, -kArmLen / 2, 0), Cvec3(kArmThick, kArmLen, kArmThick), false},   // right lower arm
    {5, Cvec3(0, -kLegLen / 2, 0), Cvec3(kLegThick, kLegLen, kLegThick), false},               // left upper leg
    {6, Cvec3(0, -kLegLen / 2, 0), Cvec3(kLegThick, kLegLen, kLegThick), false},               // left lower leg
    {7, Cvec3(0, -kLegLen / 2, 0), Cvec3(kLegThick, kLegLen, kLegThick), false},               // right upper leg
    {8, Cvec3(0, -kLegLen / 2, 0), Cvec3(kLegThick, kLegLen, kLegThick), false},               // right lower leg
};

}  // namespace

std::shared_ptr<SgRbtNode> constructRobot(const Scene& scene, const std::shared_ptr<SgTransformNode>& parent,
                                          const std::string& name, const RigTForm& rbt, const Cvec3& color) {
  auto robot = std::make_shared<SgRbtNode>(name, rbt);
  std::vector<std::shared_ptr<SgRbtNode>> joints;
  for (const JointDesc& j : kJoints) {
    auto joint = std::make_shared<SgRbtNode>(name + "/" + j.name, RigTForm(j.offset));
    (j.parent < 0 ? robot : joints[static_cast<size_t>(j.parent)])->addChild(joint);
    joints.push_back(joint);
  }
  for (const ShapeDesc& s : kShapes) {
    const Matrix4 affine = Matrix4::makeTranslation(s.center) * Matrix4::makeScale(s.scale);
    auto shape = std::make_shared<SgGeometryShapeNode<Geometry>>(s.sphere ? scene.sphere : scene.cube, color, affine);
    (s.joint < 0 ? robot : joints[static_cast<size_t>(s.joint)])->addChild(shape);
  }
  parent->addChild(robot);
  return robot;
}

Scene makeScene(int numRobots) {
  if (numRobots < 1) throw std::invalid_argument("makeScene: need at least one robot, got " + std::to_string(numRobots));
  Scene scene;
  scene.cube = std::make_shared<Geometry>(makeCubeMesh());
  scene.sphere = std::make_shared<Geometry>(makeSphereMesh(20, 10));
  scene.groundGeometry = std::make_shared<Geometry>(makeGroundMesh(kGroundHalfSize, kGroundY));

  scene.world = std::make_shared<SgRootNode>("world");
  scene.sky = std::make_shared<SgRbtNode>("sky", RigTForm(kSkyStart));
  scene.ground = std::make_shared<SgRbtNode>("ground");
  scene.ground->addChild(std::make_shared<SgGeometryShapeNode<Geometry>>(scene.groundGeometry, kGroundColor,
                                                                         Matrix4(), /*pickable=*/false));
  scene.world->addChild(scene.sky);
  scene.world->addChild(scene.ground);

  if (numRobots == 2) {
    scene.robots.push_back(constructRobot(scene, scene.world, "robot1", RigTForm(Cvec3(-2, 1, 0)), kRobot1Color));
    scene.robots.push_back(constructRobot(scene, scene.world, "robot2", RigTForm(Cvec3(2, 1, 0)), kRobot2Color));
    return scene;
  }
  // A crowd: columns 2.5 apart in x, rows 2.5 apart going away from the sky camera (-z).
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(numRobots))));
  for (int i = 0; i < numRobots; ++i) {
    const int row = i / columns, column = i % columns;
    const Cvec3 position(2.5 * (column - (columns - 1) / 2.0), 1.0, -2.5 * row);
    const Cvec3& color = (i % 2 == 0) ? kRobot1Color : kRobot2Color;
    scene.robots.push_back(
        constructRobot(scene, scene.world, "robot" + std::to_string(i + 1), RigTForm(position), color));
  }
  return scene;
}
