// Given code of the assignment's scene (scene.h): its initScene (makeScene), and the builder that
// turns constructRobot's tables (asst4.cpp, where Task 4's rows go) into the robot's nodes.
#include "scene.h"

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

Scene makeScene(RobotParts parts) {
  Scene scene;
  scene.cube = std::make_shared<Geometry>(makeCubeMesh());
  scene.sphere = std::make_shared<Geometry>(makeSphereMesh(20, 10));
  scene.groundGeometry = std::make_shared<Geometry>(makeGroundMesh(kGroundHalfSize, kGroundY));

  scene.world = std::make_shared<SgRootNode>("world");
  scene.sky = std::make_shared<SgRbtNode>("sky", RigTForm(kSkyStart));
  scene.ground = std::make_shared<SgRbtNode>("ground");
  scene.ground->addChild(std::make_shared<MyShapeNode>(scene.groundGeometry, kGroundColor, Matrix4()));
  scene.world->addChild(scene.sky);
  scene.world->addChild(scene.ground);
  scene.robots.push_back(constructRobot(scene, scene.world, "robot1", RigTForm(Cvec3(-2, 1, 0)), kRobot1Color, parts));
  scene.robots.push_back(constructRobot(scene, scene.world, "robot2", RigTForm(Cvec3(2, 1, 0)), kRobot2Color, parts));
  return scene;
}

std::shared_ptr<SgRbtNode> robotFromTables(const Scene& scene, const std::shared_ptr<SgTransformNode>& parent,
                                           const std::string& name, const RigTForm& rbt, const Cvec3& color,
                                           std::initializer_list<const std::vector<JointDesc>*> jointTables,
                                           std::initializer_list<const std::vector<ShapeDesc>*> shapeTables) {
  auto robot = std::make_shared<SgRbtNode>(name, rbt);
  std::map<std::string, std::shared_ptr<SgRbtNode>> joints{{"", robot}};
  const auto jointNamed = [&](const std::string& joint) {
    const auto found = joints.find(joint);
    if (found == joints.end()) throw std::logic_error("constructRobot: no joint '" + joint + "' defined before its use");
    return found->second;
  };
  for (const auto* table : jointTables) {
    for (size_t i = 0; table && i < table->size(); ++i) {
      const JointDesc& j = (*table)[i];
      auto joint = std::make_shared<SgRbtNode>(name + "/" + j.name, RigTForm(j.offset));
      jointNamed(j.parent)->addChild(joint);
      joints[j.name] = joint;
    }
  }
  for (const auto* table : shapeTables) {
    for (size_t i = 0; table && i < table->size(); ++i) {
      const ShapeDesc& s = (*table)[i];
      const Matrix4 affine = Matrix4::makeTranslation(s.center) * Matrix4::makeScale(s.scale);
      auto shape = std::make_shared<MyShapeNode>(s.sphere ? scene.sphere : scene.cube, color, affine);
      jointNamed(s.joint)->addChild(shape);
    }
  }
  parent->addChild(robot);
  return robot;
}
