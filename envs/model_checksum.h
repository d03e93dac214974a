// A checksum of the robot as MuJoCo compiled it, so a policy file can say which model it was
// trained on and a deployer (or hmloco itself) can tell when a loaded MJCF differs: any change of
// a body's mass, inertia or pose, a joint's axis or range, a dof's damping or armature, an
// actuator's range or gear, or a collision geom changes it. The world body and its geoms (the
// terrain, which varies between runs on purpose) and non-physical elements (cameras, sites,
// visual-only geoms, names) are left out.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace hmloco {

// "fnv1a64:<16 hex digits>" over the robot's physical arrays, in model order.
std::string RobotModelChecksum(const mjModel* model);

}  // namespace hmloco
