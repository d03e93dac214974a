// A checksum of the robot as MuJoCo compiled it, so a policy file can say which model it was
// trained on and a deployer (or hmloco itself) can tell when a loaded MJCF differs. Covered: the
// bodies' tree, pose, mass and inertia; the joints' type, axis, position, range, stiffness and
// reference position; the dofs' damping, armature and friction loss; the actuators' joint, range,
// gear, dynamics / gain / bias types and parameters; the collision geoms' type, size, pose,
// friction, condim, contact filter, priority, solref, solimp, margin and gap. Left out: the world
// body and its geoms (the terrain, which varies between runs on purpose), global options (in the
// contract's scene.* keys), and non-physical elements (cameras, sites, visual-only geoms, names).
// Values are rounded to float32 first, so the last bits of the XML parser's arithmetic do not
// count.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace hmloco {

// The scheme names what is hashed and how; it changes whenever the covered arrays do, so two
// checksums are comparable only when their schemes are equal.
inline constexpr char kRobotModelChecksumScheme[] = "robot-v2-fnv1a64";

// "<scheme>:<16 hex digits>" over the robot's physical arrays, in model order.
std::string RobotModelChecksum(const mjModel* model);

}  // namespace hmloco
