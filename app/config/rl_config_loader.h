// YAML -> the learning sections: policy (ActorCriticConfig), ppo (PpoConfig), runner.
#pragma once

#include "app/config/config_reader.h"
#include "policy/actor_critic.h"
#include "rl/ppo.h"
#include "rl/symmetry.h"

namespace hmloco::app {

// The training loop around PPO: checkpoints and the run's name.
struct RunnerConfig {
  std::string name = "train";  // run directory prefix
  int save_interval = 50;      // iterations between checkpoints
  int seed = 1;                // network init, action noise, minibatch shuffles
  double max_wall_clock_s = 0.0;  // stop (and save) after this much training time; 0 = no limit
};

void ReadPolicyConfig(ConfigReader reader, ActorCriticConfig* config);
void ReadPpoConfig(ConfigReader reader, rl::PpoConfig* config);
void ReadRunnerConfig(ConfigReader reader, RunnerConfig* config);
void ReadSymmetryConfig(ConfigReader reader, rl::SymmetryConfig* config);

}  // namespace hmloco::app
