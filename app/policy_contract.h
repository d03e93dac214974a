// The policy's contract, stored in every checkpoint so the policy runs elsewhere with nothing but
// the file: joint order, default pose, action scale, PD gains and torque limits, control rate,
// observation terms with their slices, scales, noise and clips, and the heightmap grid.
#pragma once

#include "envs/vec_env.h"
#include "rl/checkpoint.h"

namespace hmloco::app {

rl::CheckpointContract MakePolicyContract(const VecEnv& env);

}  // namespace hmloco::app
