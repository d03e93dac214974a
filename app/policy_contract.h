// The policy's contract, stored in every checkpoint so the policy runs elsewhere with nothing but
// the file and the robot's MJCF: joint order, default pose, action scale, the control law with PD
// gains and torque limits, timing, each observation term's definition with its slice, scale,
// noise and clip, the heightmap grid, the scene's solver and terrain contact settings, command
// ranges, the reset state, terminations, and a checksum of the robot model; written from what the
// env built (EnvSpec and its mjModel). docs/policy-format.md lists every key.
#pragma once

#include <string>
#include <vector>

#include "envs/vec_env.h"
#include "policy/actor_critic.h"
#include "rl/checkpoint.h"

namespace hmloco::app {

rl::CheckpointContract MakePolicyContract(const VecEnv& env);

// The contract fields that give the policy's inputs and outputs their meaning: joint order and
// default pose, action scale, PD gains, physics dt and decimation, gait period, the actor's
// observation terms in order with their sizes, scales and clips, the heightmap grid, the torque
// limits and the robot model's checksum.
// (Not compared: the heightmap source and the observation noise, which evaluations vary on
// purpose.) A field missing on either side (an older file) is not compared.
std::vector<std::string> ContractMismatches(const rl::CheckpointContract& policy,
                                            const rl::CheckpointContract& env);

// The part of ContractMismatches that gives the actions their meaning (joints, default pose,
// action scale, timing, gait period, robot model), which a warm start (--init-from) must keep:
// its observations may differ (that is what the warm start maps), its actions may not.
std::vector<std::string> ActionMismatches(const rl::CheckpointContract& policy,
                                          const rl::CheckpointContract& env);

// Throws std::runtime_error naming `file` when the policy does not fit `env`: another
// observation or action size, or any ContractMismatches (all of them listed), so a policy never
// runs on observations of another layout (two swapped terms of equal size, a transposed grid)
// or with another action scale or control rate.
void RequirePolicyFitsEnv(const ActorCritic& policy, const rl::CheckpointContract& contract,
                          const std::string& file, const VecEnv& env);

}  // namespace hmloco::app
