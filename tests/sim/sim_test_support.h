// Helpers shared by the simulator tests: small scenarios built in code.
#pragma once

#include "sim/scenario.h"

namespace rc::sim::testing {

// The default 1.5 m arena with no lights and no obstacles; the robot in the centre facing +x.
inline Scenario emptyScenario() {
  Scenario scenario = defaultScenario();
  scenario.arena.lights.clear();
  return scenario;
}

inline Obstacle box(double centreX, double centreY, double width, double height) {
  Obstacle obstacle;
  obstacle.shape = Obstacle::Shape::rectangle;
  obstacle.centre = {centreX, centreY};
  obstacle.width = width;
  obstacle.height = height;
  return obstacle;
}

}  // namespace rc::sim::testing
