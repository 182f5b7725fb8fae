// The assignment's scene (Task 1 and Task 4): world, sky camera, ground and robots, with the
// course's constants. Builds the graph only; no GL is needed until it is drawn.
#pragma once

#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "geometry.h"
#include "scenegraph.h"

struct Scene {
  std::shared_ptr<SgRootNode> world;               // g_world
  std::shared_ptr<SgRbtNode> sky;                  // g_skyNode
  std::shared_ptr<SgRbtNode> ground;               // g_groundNode
  std::vector<std::shared_ptr<SgRbtNode>> robots;  // g_robot1Node, g_robot2Node, ...
  std::shared_ptr<Geometry> cube, sphere, groundGeometry;
};

// Scene constants (docs/course.md): lights in world space, the sky camera's start.
const Cvec3 kLight1(2.0, 3.0, 14.0), kLight2(-2.0, -3.0, -5.0);
const Cvec3 kSkyStart(0.0, 0.25, 4.0);
constexpr double kNearZ = -0.1, kFarZ = -50.0;  // the frustum's planes: the eye looks down -z
const Cvec3 kClearColor(128 / 255.0, 200 / 255.0, 255 / 255.0);
const Cvec3 kGroundColor(0.1, 0.95, 0.1);
const Cvec3 kRobot1Color(1.0, 0.0, 0.0), kRobot2Color(0.0, 0.0, 1.0);
constexpr double kGroundY = -2.0, kGroundHalfSize = 10.0;

// Which parts constructRobot builds: the complete robot (Task 4's rows too), or only the course's
// torso and right arm (`--course-robot`: the checks of Tasks 1 to 3 run on it, so that their
// verdicts do not depend on the robot a student designs in Task 4).
enum class RobotParts { Complete, CourseOnly };

// The assignment's initScene: world, sky camera, ground, the red robot1 at (-2,1,0) and the blue
// robot2 at (2,1,0). (The benchmarks' crowds of robots: app/crowd.h.)
Scene makeScene(RobotParts parts = RobotParts::Complete);

// A row of constructRobot's tables (asst4.cpp): a joint, or a shape on a joint.
struct JointDesc {
  const char* name;    // appended to the robot's name: "robot1/right-elbow"
  const char* parent;  // an earlier joint's name; "" = the robot node itself (the torso's frame)
  Cvec3 offset;        // the joint's origin in its parent's frame
};

struct ShapeDesc {
  const char* joint;  // the joint it hangs from; "" = the robot node (the torso)
  Cvec3 center;       // in the joint's frame
  Cvec3 scale;        // of the unit cube / unit sphere
  bool sphere;
};

// Adds a robot under parent: the robot node (named `name`, at rbt) with the torso shape directly
// under it, the course's joints name/right-shoulder and name/right-elbow, and Task 4's joints (the
// checks look for name/neck, name/left-shoulder, name/left-elbow, name/left-hip, name/left-knee,
// name/right-hip, name/right-knee).
std::shared_ptr<SgRbtNode> constructRobot(const Scene& scene, const std::shared_ptr<SgTransformNode>& parent,
                                          const std::string& name, const RigTForm& rbt, const Cvec3& color,
                                          RobotParts parts = RobotParts::Complete);

// Given code: the robot node under parent, then the rows of each joint table in order (an
// SgRbtNode each, named `name`/row name, under its parent row's joint), then the rows of each shape
// table (a MyShapeNode of the unit cube or sphere, translated to center and scaled, under its
// joint). A null table is skipped. Throws std::logic_error for a parent or joint not defined by an
// earlier row. constructRobot calls it with its tables.
std::shared_ptr<SgRbtNode> robotFromTables(const Scene& scene, const std::shared_ptr<SgTransformNode>& parent,
                                           const std::string& name, const RigTForm& rbt, const Cvec3& color,
                                           std::initializer_list<const std::vector<JointDesc>*> jointTables,
                                           std::initializer_list<const std::vector<ShapeDesc>*> shapeTables);
