// Crowds of robots for the benchmarks and `--crowd N`: the assignment's scene with its two robots
// replaced by N, each built by constructRobot (app/scene.h).
#pragma once

#include "app/scene.h"

// numRobots == 2: makeScene() itself. Otherwise robot1..robotN on a grid centred on the origin,
// columns 2.5 apart in x and rows 2.5 apart going away from the sky camera (-z). Throws
// std::invalid_argument if numRobots < 1.
Scene makeCrowdScene(int numRobots, RobotParts parts = RobotParts::Complete);
