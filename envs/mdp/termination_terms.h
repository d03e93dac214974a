// Why an episode ends, as named terms checked in order after every control step (Isaac Lab's
// termination manager): the first term that fires names the end ("end/<name>" in the episode
// statistics and metrics.csv). A truncation (a time limit, a robot leaving the map) is not a
// failure: PPO bootstraps the value there, and the curriculum and fall rates do not count it as
// a fall. Parameters come from TerminationConfig (YAML `terminations:`); adding a term is one
// entry in TerminationTerms() plus its parameter, if any.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "envs/env_config.h"
#include "envs/robot_state.h"
#include "envs/terrain/terrain_map.h"

namespace hmloco {

// What a term reads for one env after its step.
struct TerminationInput {
  const RobotState* state = nullptr;
  const TerrainMap* terrain = nullptr;
  bool unstable = false;  // MuJoCo warned or the state is not finite
  int max_episode_steps = 0;
};

struct TerminationTerm {
  std::string name;
  bool truncation = false;
  std::function<bool(const TerminationInput&)> fires;
};

// Every term in check order: failures first (an unstable simulation, then the falls), then the
// truncations, so a robot that falls on the episode's last step counts as a fall.
std::vector<TerminationTerm> TerminationTerms(const TerminationConfig& config);

}  // namespace hmloco
