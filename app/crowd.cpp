// Crowds of robots (see app/crowd.h).
#include "app/crowd.h"

#include <cmath>
#include <stdexcept>
#include <string>

Scene makeCrowdScene(int numRobots, RobotParts parts) {
  if (numRobots < 1) throw std::invalid_argument("need at least one robot, got " + std::to_string(numRobots));
  Scene scene = makeScene(parts);
  if (numRobots == 2) return scene;
  for (const auto& robot : scene.robots) scene.world->removeChild(robot);
  scene.robots.clear();
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(numRobots))));
  for (int i = 0; i < numRobots; ++i) {
    const int row = i / columns, column = i % columns;
    const Cvec3 position(2.5 * (column - (columns - 1) / 2.0), 1.0, -2.5 * row);
    const Cvec3& color = (i % 2 == 0) ? kRobot1Color : kRobot2Color;
    scene.robots.push_back(
        constructRobot(scene, scene.world, "robot" + std::to_string(i + 1), RigTForm(position), color, parts));
  }
  return scene;
}
