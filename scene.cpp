// constructRobot and initScene from the assignment (see scene.h).
#include "scene.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// Robot proportions: the course's starter values for torso and arms, plus head and legs.
const double kTorsoLen = 1.5, kTorsoWidth = 1.0, kTorsoThick = 0.25;
const double kArmLen = 0.7, kArmThick = 0.25;
const double kLegLen = 0.9, kLegThick = 0.3;
const double kHeadRadius = 0.3;
const double kArmGap = 0.05;  // between arm and torso, so the arm reads as its own part

struct JointDesc {
  const char* name;    // appended to the robot's name: "robot1/left-elbow"
  const char* parent;  // an earlier joint's name; "" = the robot node itself
  Cvec3 offset;        // joint origin in the parent joint's frame
};

struct ShapeDesc {
  const char* joint;   // the joint it hangs from; "" = the robot node (the torso)
  Cvec3 center;        // in the joint's frame
  Cvec3 scale;         // of the unit cube / unit sphere
  bool sphere;
};

// Arms hang down from the shoulders, legs from the hips; right is +x, as in the course's starter.
const std::vector<JointDesc> kJoints = {
    // TASK 4 BEGIN: the complete robot's joints: neck and left shoulder, left elbow
    {"neck", "", Cvec3(0, kTorsoLen / 2, 0)},
    {"left-shoulder", "", Cvec3(-kTorsoWidth / 2, kTorsoLen / 2, 0)},
    {"left-elbow", "left-shoulder", Cvec3(0, -kArmLen, 0)},
    // TASK 4 STARTER
//|     // TODO(Task 4): "add more joints and shapes to model a complete robot with at least the
//|     // following parts: head, left/right upper arm, left/right lower arm, left/right upper leg,
//|     // left/right lower leg": joints neck, left-shoulder, left-elbow here, the hips and knees below.
    // TASK 4 END
    // TASK 1 BEGIN: the first robot parts' joints: right shoulder and right elbow
    {"right-shoulder", "", Cvec3(kTorsoWidth / 2, kTorsoLen / 2, 0)},
    {"right-elbow", "right-shoulder", Cvec3(0, -kArmLen, 0)},
    // TASK 1 STARTER
//|     // TODO(Task 1): the joints of the course's first robot: right-shoulder at (width/2, length/2, 0)
//|     // of the torso, right-elbow at the end of the upper arm, (0, -kArmLen, 0) from the shoulder.
    // TASK 1 END
    // TASK 4 BEGIN: the complete robot's joints: hips and knees
    {"left-hip", "", Cvec3(-kTorsoWidth / 4, -kTorsoLen / 2, 0)},
    {"left-knee", "left-hip", Cvec3(0, -kLegLen, 0)},
    {"right-hip", "", Cvec3(kTorsoWidth / 4, -kTorsoLen / 2, 0)},
    {"right-knee", "right-hip", Cvec3(0, -kLegLen, 0)},
    // TASK 4 STARTER
//|     // TODO(Task 4): left-hip, left-knee, right-hip, right-knee.
    // TASK 4 END
};

const std::vector<ShapeDesc> kShapes = {
    // TASK 1 BEGIN: the first robot parts: torso
    {"", Cvec3(0, 0, 0), Cvec3(kTorsoWidth, kTorsoLen, kTorsoThick), false},
    // TASK 1 STARTER
//|     // TODO(Task 1): the torso, kTorsoWidth x kTorsoLen x kTorsoThick, centred on the robot node.
    // TASK 1 END
    // TASK 4 BEGIN: the complete robot's shapes: head and left arm
    {"neck", Cvec3(0, kHeadRadius + 0.05, 0), Cvec3(kHeadRadius, kHeadRadius, kHeadRadius), true},
    {"left-shoulder", Cvec3(-kArmThick / 2 - kArmGap, -kArmLen / 2, 0), Cvec3(kArmThick, kArmLen, kArmThick), false},
    {"left-elbow", Cvec3(-kArmThick / 2 - kArmGap, -kArmLen / 2, 0), Cvec3(kArmThick, kArmLen, kArmThick), false},
    // TASK 4 STARTER
//|     // TODO(Task 4): the head (a sphere on the neck) and the left upper and lower arm.
    // TASK 4 END
    // TASK 1 BEGIN: the first robot parts: right upper and lower arm
    {"right-shoulder", Cvec3(kArmThick / 2 + kArmGap, -kArmLen / 2, 0), Cvec3(kArmThick, kArmLen, kArmThick), false},
    {"right-elbow", Cvec3(kArmThick / 2 + kArmGap, -kArmLen / 2, 0), Cvec3(kArmThick, kArmLen, kArmThick), false},
    // TASK 1 STARTER
//|     // TODO(Task 1): the right upper arm under right-shoulder and the right lower arm under
//|     // right-elbow: kArmThick x kArmLen x kArmThick cubes hanging down (centre (x, -kArmLen/2, 0)).
    // TASK 1 END
    // TASK 4 BEGIN: the complete robot's shapes: legs
    {"left-hip", Cvec3(0, -kLegLen / 2, 0), Cvec3(kLegThick, kLegLen, kLegThick), false},
    {"left-knee", Cvec3(0, -kLegLen / 2, 0), Cvec3(kLegThick, kLegLen, kLegThick), false},
    {"right-hip", Cvec3(0, -kLegLen / 2, 0), Cvec3(kLegThick, kLegLen, kLegThick), false},
    {"right-knee", Cvec3(0, -kLegLen / 2, 0), Cvec3(kLegThick, kLegLen, kLegThick), false},
    // TASK 4 STARTER
//|     // TODO(Task 4): the upper and lower legs under the hips and knees.
    // TASK 4 END
};

}  // namespace

std::shared_ptr<SgRbtNode> constructRobot(const Scene& scene, const std::shared_ptr<SgTransformNode>& parent,
                                          const std::string& name, const RigTForm& rbt, const Cvec3& color) {
  auto robot = std::make_shared<SgRbtNode>(name, rbt);
  std::map<std::string, std::shared_ptr<SgRbtNode>> joints{{"", robot}};
  const auto jointNamed = [&](const std::string& joint) {
    const auto found = joints.find(joint);
    if (found == joints.end()) throw std::logic_error("constructRobot: no joint '" + joint + "' defined before its use");
    return found->second;
  };
  for (const JointDesc& j : kJoints) {
    auto joint = std::make_shared<SgRbtNode>(name + "/" + j.name, RigTForm(j.offset));
    jointNamed(j.parent)->addChild(joint);
    joints[j.name] = joint;
  }
  for (const ShapeDesc& s : kShapes) {
    const Matrix4 affine = Matrix4::makeTranslation(s.center) * Matrix4::makeScale(s.scale);
    auto shape = std::make_shared<SgGeometryShapeNode<Geometry>>(s.sphere ? scene.sphere : scene.cube, color, affine);
    jointNamed(s.joint)->addChild(shape);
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
