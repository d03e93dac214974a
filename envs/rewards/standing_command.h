// When a velocity command counts as "stand still" for the gait terms.
#pragma once

#include <cmath>

#include "envs/robot_state.h"

namespace hmloco {

// A command asks the robot to stand when it says so, or when both its linear speed and its
// yaw rate are below `threshold` (turning in place still needs steps, so it is not standing).
inline bool IsStandingCommand(const VelocityCommand& c, double threshold) {
  return c.standing ||
         (c.vx * c.vx + c.vy * c.vy < threshold * threshold && std::abs(c.wz) < threshold);
}

}  // namespace hmloco
