// Left-right mirror maps: the reflection of the robot and its world across the robot's sagittal
// (x-z) plane, written as signed permutations of observation and action vectors, for symmetry
// augmentation (rsl_rl's symmetry config; "Leveraging Symmetry in RL-based Legged Locomotion
// Control", IROS 2024).
//
// Under the reflection M = diag(1, -1, 1) a (polar) vector v becomes M v and an angular velocity
// (an axial vector) becomes -M w. A hinge joint with world axis a maps to its partner (the joint
// whose name swaps "left_" and "right_"; itself for a centre joint) with axis b and angle
// q' = s q, s = -(M a) . b = +-1: pitch joints keep their sign, roll and yaw joints flip it. Both
// the axes and the default pose are checked to be mirror images, so a robot that is not
// left-right symmetric is an error at start-up, not a silently wrong augmentation.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "envs/heightmap/grid_shape.h"
#include "envs/observations/signed_permutation.h"
#include "envs/pd_controller.h"

namespace hmloco {

// How an observation term mirrors (declared next to each term in ObservationTermCatalog).
enum class MirrorRule {
  kNone,        // no rule: symmetry augmentation refuses a group holding this term
  kVector,      // a polar 3-vector in the base frame: (x, -y, z)
  kAxial,       // an angular velocity in the base frame: (-x, y, -z)
  kCommand,     // (vx, vy, wz) -> (vx, -vy, -wz)
  kJoints,      // one value per joint, through the joint mirror
  kHalfPeriod,  // (sin, cos) of the gait clock: the mirrored gait is half a period later
  kGridRows,    // a heightmap grid (index iy * nx + ix): rows iy -> ny - 1 - iy
  kFeet,        // one value per foot, left then right: the two swap
  kInvariant,   // values the reflection leaves alone (a height above the terrain)
};

// What the rules need: the joint mirror and the heightmap grid.
struct MirrorContext {
  SignedPermutation joints;
  GridShape grid;
};

// The joint mirror of the PD controller's joints (action order), from their names and world axes
// at the model's reference pose. Throws ConfigError("robot.joints", ...) naming the joint that has
// no partner, whose axis is not the mirror of its partner's, or whose default pose is not.
SignedPermutation JointMirror(const mjModel* model, const PdController& pd);

// The mirror of one term of `size` values. Throws std::invalid_argument for kNone.
SignedPermutation TermMirror(MirrorRule rule, int size, const MirrorContext& context);

}  // namespace hmloco
