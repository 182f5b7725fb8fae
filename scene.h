// The assignment's scene (Task 1 and Task 4): world, sky camera, ground and robots, with the
// course's constants. Builds the graph only; no GL is needed until it is drawn.
#pragma once

#include <memory>
#include <vector>

#include "geometry.h"
#include "scenegraph.h"

struct Scene {
  std::shared_ptr<SgRootNode> world;                 // g_world
  std::shared_ptr<SgRbtNode> sky;                    // g_skyNode
  std::shared_ptr<SgRbtNode> ground;                 // g_groundNode
  std::vector<std::shared_ptr<SgRbtNode>> robots;    // g_robot1Node, g_robot2Node, ...
  std::shared_ptr<Geometry> cube, sphere, groundGeometry;
};

// Scene constants (docs/course.md): lights in world space, the sky camera's start.
const Cvec3 kLight1(2.0, 3.0, 14.0), kLight2(-2.0, -3.0, -5.0);
const Cvec3 kSkyStart(0.0, 0.25, 4.0);
const Cvec3 kClearColor(128 / 255.0, 200 / 255.0, 255 / 255.0);
const Cvec3 kGroundColor(0.1, 0.95, 0.1);
const Cvec3 kRobot1Color(1.0, 0.0, 0.0), kRobot2Color(0.0, 0.0, 1.0);
constexpr double kGroundY = -2.0, kGroundHalfSize = 10.0;

// numRobots == 2: the assignment's red robot1 at (-2,1,0) and blue robot2 at (2,1,0). Any other
// count (the benchmarks' crowds): robot1..robotN on a grid centred on the origin. Precondition:
// numRobots >= 1.
Scene makeScene(int numRobots = 2);

// Adds a complete robot under parent: the robot node (named `name`, at rbt) with the torso shape
// directly under it and joints name/neck, name/left-shoulder, name/left-elbow, name/right-shoulder,
// name/right-elbow, name/left-hip, name/left-knee, name/right-hip, name/right-knee.
std::shared_ptr<SgRbtNode> constructRobot(const Scene& scene, const std::shared_ptr<SgTransformNode>& parent,
                                          const std::string& name, const RigTForm& rbt, const Cvec3& color);
